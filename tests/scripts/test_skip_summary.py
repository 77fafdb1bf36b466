"""scripts/skip_summary.py on CTest logs written here: it counts GoogleTest, unittest and pytest
skips, accepts those that need ../shared/fixtures/ and fails on any other reason."""
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "skip_summary.py")

GTEST = """1/3 Testing: PlutoReader.Grid
Output:
----------------------------------------------------------
[ RUN      ] PlutoReader.Grid
/src/tests/io/pluto_reader_test.cpp:46: Skipped
needs ../shared/fixtures/pluto/cylindrical-2d-dbl (/x is absent)
[  SKIPPED ] PlutoReader.Grid (0 ms)
<end of output>
"""
UNITTEST = """2/3 Testing: plot_reader
Output:
----------------------------------------------------------
test_pluto (test_reader.ReaderTest.test_pluto) ... skipped 'needs ../shared/fixtures/pluto/polar-2d-flt (/y is absent)'
test_other (test_reader.ReaderTest.test_other) ... ok
<end of output>
"""
PYTEST = """3/3 Testing: python_dustflow
Output:
----------------------------------------------------------
SKIPPED [2] tests/python/test_x.py:12: %s
<end of output>
"""


def summary(log):
    with tempfile.NamedTemporaryFile("w", suffix=".log", delete=False) as f:
        f.write(log)
    try:
        return subprocess.run([sys.executable, SCRIPT, f.name], capture_output=True, text=True)
    finally:
        os.unlink(f.name)


class SkipSummary(unittest.TestCase):
    def test_fixture_skips_are_counted_and_accepted(self):
        r = summary(GTEST + UNITTEST + PYTEST % "needs ../shared/fixtures/pluto/a (/z is absent)")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("skipped: 4 test cases, 4 of them for the PLUTO fixtures", r.stdout)
        self.assertIn("test_reader.ReaderTest.test_pluto (in plot_reader)", r.stdout)

    def test_a_skip_for_another_reason_fails(self):
        r = summary(GTEST + PYTEST % "mount is not allowed")
        self.assertEqual(r.returncode, 1)
        self.assertIn("skipped: 3 test cases, 1 of them", r.stdout)
        self.assertIn("mount is not allowed", r.stderr)

    def test_a_run_without_skips(self):
        r = summary("1/1 Testing: A.B\nOutput:\n[ RUN      ] A.B\n[       OK ] A.B\n<end of output>\n")
        self.assertEqual(r.returncode, 0)
        self.assertIn("skipped: 0 test cases", r.stdout)


if __name__ == "__main__":
    unittest.main()
