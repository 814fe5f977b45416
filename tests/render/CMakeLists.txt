# The tests read the written PNG back with cairo, so they link it directly.
wmrnav_module_tests(render LIBS wmrnav_render PkgConfig::CAIRO)
