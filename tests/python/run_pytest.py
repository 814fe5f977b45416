"""ctest entry point for a pytest file: pytest's exit code 5 (no test collected, e.g. a module
that failed to build or a wrong path) is a failure with a clear message, not a silent pass."""
import sys

import pytest

rc = pytest.main(["-q", "-p", "no:cacheprovider", *sys.argv[1:]])
if rc == 5:
    print(f"run_pytest: no tests collected from {sys.argv[1:]}", file=sys.stderr)
    sys.exit(1)
sys.exit(int(rc))
