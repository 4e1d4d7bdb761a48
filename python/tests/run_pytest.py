"""Runs the pytest suite of the Python package for ctest: run_pytest.py TEST_DIR [PYTEST_ARGS...].

pytest exits with 5 when it collected no test; that is a failure here (a suite that collects
nothing has lost its tests), reported as such rather than as an unexplained exit code.
"""
import sys

import pytest

if __name__ == "__main__":
    code = pytest.main(["-q", "-p", "no:cacheprovider", *sys.argv[1:]])
    if code == pytest.ExitCode.NO_TESTS_COLLECTED:
        print(f"run_pytest: no tests collected in {sys.argv[1:]}", file=sys.stderr)
        sys.exit(1)
    sys.exit(int(code))
