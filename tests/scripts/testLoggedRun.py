#!/usr/bin/python3
"""bin/loggedRun.py: the log gets all output, the terminal the progress lines
(ctest scripts.loggedRun)."""
import io
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bin"))
import loggedRun  # noqa: E402

# A solver's output: progress lines of src/dem/progress.h among others, one on
# stderr, and an exit status
SOLVER = r"""
import sys
print("Time = 1e-05")
print("t = 1e-05 s ( 10.0%), 0.1 s elapsed, 0.9 s left, 12.3 MLUPS", flush=True)
print("Courant Number mean: 0.1 max: 0.2")
print("t = 0.0001 s (100.0%), 1.0 s elapsed, 0.0 s left, 12.3 MLUPS", flush=True)
print("warning on stderr", file=sys.stderr)
sys.exit(3)
"""


class FakeTerminal(io.StringIO):
    def isatty(self):
        return True


class Run(unittest.TestCase):
    def setUp(self):
        fd, self.log = tempfile.mkstemp(suffix=".log")
        os.close(fd)
        self.stdout = sys.stdout

    def tearDown(self):
        sys.stdout = self.stdout
        os.remove(self.log)

    def run_solver(self, stream):
        sys.stdout = stream
        rc = loggedRun.run([sys.executable, "-c", SOLVER], self.log, "solver")
        sys.stdout = self.stdout
        return rc

    def test_log_has_everything_and_the_status_passes_through(self):
        rc = self.run_solver(io.StringIO())
        self.assertEqual(rc, 3)
        with open(self.log) as f:
            log = f.read().splitlines()
        self.assertEqual(len(log), 5)
        self.assertIn("Courant Number mean: 0.1 max: 0.2", log)
        self.assertIn("warning on stderr", log)

    def test_pipe_gets_each_progress_line(self):
        out = io.StringIO()
        self.run_solver(out)
        self.assertEqual(out.getvalue(),
                         "solver: t = 1e-05 s ( 10.0%), 0.1 s elapsed, 0.9 s left, 12.3 MLUPS\n"
                         "solver: t = 0.0001 s (100.0%), 1.0 s elapsed, 0.0 s left, 12.3 MLUPS\n")

    def test_terminal_shows_the_latest_in_place(self):
        out = FakeTerminal()
        self.run_solver(out)
        text = out.getvalue()
        self.assertTrue(text.startswith("\rsolver: t = 1e-05 s"))
        self.assertIn("\rsolver: t = 0.0001 s (100.0%)", text)
        self.assertEqual(text.count("\n"), 1)
        self.assertTrue(text.endswith("\n"))
        self.assertNotIn("Courant", text)


if __name__ == "__main__":
    unittest.main()
