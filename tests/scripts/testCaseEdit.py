#!/usr/bin/python3
"""bin/caseEdit.py: set_entry on a dictionary file (ctest scripts.caseEdit)."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bin"))
import caseEdit  # noqa: E402

DICT = """FoamFile
{
    object      controlDict;
}
// the end time, then its copy in a comment: endTime 5;
nCorrectors     4;
n               8;
endTime         2e-3;   // [s]
axb             3;
a.b             1;
gravity          { acceleration (0 0 -9.81); }
functions
{
    probe
    {
        endTime     7;
    }
}
"""


class SetEntry(unittest.TestCase):
    def setUp(self):
        fd, self.path = tempfile.mkstemp(suffix="Dict")
        with os.fdopen(fd, "w") as f:
            f.write(DICT)

    def tearDown(self):
        os.remove(self.path)

    def text(self):
        with open(self.path) as f:
            return f.read()

    def test_first_entry_only_keeping_the_rest(self):
        caseEdit.set_entry(self.path, "endTime", "1e-4")
        self.assertEqual(self.text(), DICT.replace("endTime         2e-3;",
                                                   "endTime         1e-4;"))

    def test_whole_names_only(self):
        caseEdit.set_entry(self.path, "n", "16")
        self.assertIn("nCorrectors     4;", self.text())
        self.assertIn("n               16;", self.text())

    def test_entry_is_text_not_a_pattern(self):
        caseEdit.set_entry(self.path, "a.b", "2")
        self.assertIn("axb             3;", self.text())
        self.assertIn("a.b             2;", self.text())
        caseEdit.set_entry(self.path, "gravity          { acceleration", "(0 0 0)")
        self.assertIn("gravity          { acceleration (0 0 0); }", self.text())

    def test_value_is_text_not_a_template(self):
        caseEdit.set_entry(self.path, "a.b", r"\g<1>\n")
        self.assertIn(r"a.b             \g<1>\n;", self.text())

    def test_missing_entry_names_file_and_entry(self):
        with self.assertRaisesRegex(RuntimeError, "%s: no entry 'deltaT'" % self.path):
            caseEdit.set_entry(self.path, "deltaT", "1")
        self.assertEqual(self.text(), DICT)


if __name__ == "__main__":
    unittest.main()
