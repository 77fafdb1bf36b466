#!/usr/bin/env python3
"""Counts the tests a CTest run skipped, from its log, and says what each needs.

    /usr/bin/python3 scripts/skip_summary.py build/Testing/Temporary/LastTest.log

A test may skip only because the third-party PLUTO outputs of ../shared/fixtures/ are absent
(a user's clone): GoogleTest cases (GTEST_SKIP), unittest and pytest cases alike. The script
prints one summary line and each skipped case with its reason, and exits 1 if a case skipped
for any other reason."""
import re
import sys

ALLOWED = "needs ../shared/fixtures/"
BLOCK = re.compile(r"^\d+/\d+ Testing: (\S+)\n(.*?)<end of output>", re.S | re.M)
GTEST_SKIP = re.compile(r"^\S+:\d+: Skipped\n(.*)$", re.M)
UNITTEST_SKIP = re.compile(r"^(\S+) \((\S+)\)\S* \.\.\. skipped '(.*)'$", re.M)
PYTEST_SKIP = re.compile(r"^SKIPPED \[(\d+)\] (\S+): (.*)$", re.M)


def skipped_cases(log):
    """(test, case, reason) of every skipped case in a CTest log."""
    cases = []
    for test, output in BLOCK.findall(log):
        for reason in GTEST_SKIP.findall(output):
            cases.append((test, test, reason.strip()))
        for name, where, reason in UNITTEST_SKIP.findall(output):
            case = where if where.endswith("." + name) else "%s.%s" % (where, name)
            cases.append((test, case, reason.strip()))
        for count, where, reason in PYTEST_SKIP.findall(output):
            cases.extend([(test, where, reason.strip())] * int(count))
    return cases


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    with open(argv[1], errors="replace") as f:
        cases = skipped_cases(f.read())
    bad = [c for c in cases if ALLOWED not in c[2]]
    print("skipped: %d test cases, %d of them for the PLUTO fixtures of ../shared/fixtures/"
          % (len(cases), len(cases) - len(bad)))
    for test, case, reason in cases:
        print("  %s%s: %s" % (case, "" if case == test else " (in %s)" % test, reason))
    for test, case, reason in bad:
        print("skip_summary: %s skipped for another reason: %s" % (case, reason), file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
