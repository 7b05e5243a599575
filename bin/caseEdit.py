"""Editing OpenFOAM case files from Python: one place for the scripts that
copy a case and change a few of its entries (tutorials, tests, benchmarks).

    import caseEdit                            (bin/ is on sys.path, see below)
    caseEdit.set_entry(path, "endTime", "1e-3")

set_entry rewrites the text, so the file keeps its comments, layout and
$variables, which foamDictionary -set would expand.

Scripts outside bin/ import it with
    sys.path.insert(0, os.path.join(PROJECT, "bin"))
(PROJECT the project folder, etc/bashrc's FINES_DIR).
"""
import re


def set_entry(path, entry, value):
    """Replace the value of the first 'entry value;' line of a dictionary
    file (the entry at the start of a line, after any indentation; entry is
    plain text, not a pattern). RuntimeError when there is none."""
    with open(path) as f:
        text = f.read()
    text, count = re.subn(rf"^(\s*{re.escape(entry)}\s+)[^;]*;",
                          lambda m: f"{m.group(1)}{value};", text, count=1, flags=re.M)
    if count != 1:
        raise RuntimeError(f"{path}: no entry '{entry}' to set")
    with open(path, "w") as f:
        f.write(text)
