"""Runs the Python module's pytest suite for CTest. A run that collects no test (pytest's exit code 5)
or passes none fails, so a broken collection can never look like success."""
import sys

import pytest


class PassCounter:
    def __init__(self):
        self.passed = 0

    def pytest_runtest_logreport(self, report):
        if report.when == "call" and report.passed:
            self.passed += 1


def main(argv):
    counter = PassCounter()
    code = pytest.main(["-q", "-p", "no:cacheprovider", *argv], plugins=[counter])
    if code == pytest.ExitCode.NO_TESTS_COLLECTED:
        print("run_pytest: no tests were collected", file=sys.stderr)
        return 1
    if code == 0 and counter.passed == 0:
        print("run_pytest: no test passed (all skipped?)", file=sys.stderr)
        return 1
    return int(code)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
