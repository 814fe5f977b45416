# Navigation tests: the module plus planning's GridAStar as the independent full search.
wmrnav_module_tests(navigation LIBS wmrnav_navigation wmrnav_planning)
