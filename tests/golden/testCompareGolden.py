#!/usr/bin/python3
"""The Python comparer of the golden references (compareGolden.py) against the
files the C++ writer (golden.cpp) made: each reads back equal to itself, its
text rewritten by format_json parses to the same doubles, and a value moved
beyond its tolerance, a NaN, another scene or a missing quantity gives the
message the C++ comparer gives (file, quantity, particle, component, value,
reference, tolerance). Usage: testCompareGolden.py REFERENCE_DIR"""
import copy
import glob
import json
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compareGolden  # noqa: E402

failures = []


def check(what, ok):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


def main(reference_dir):
    os.environ.pop("FINES_REGENERATE_GOLDEN", None)
    files = sorted(glob.glob(os.path.join(reference_dir, "*.json")))
    check("reference files found in " + reference_dir, len(files) > 0)
    for path in files:
        with open(path) as f:
            ref = json.load(f)
        name = os.path.basename(path)
        check(name + " reads back equal to itself", compareGolden.compare(path, ref, ref) == [])
        check(name + " rewritten by format_json parses to the same values",
              json.loads(compareGolden.format_json(ref)) == ref)

    path = os.path.join(reference_dir, "colloidLaw.contact.json")
    with open(path) as f:
        ref = json.load(f)
    moved = copy.deepcopy(ref)
    q = moved["quantities"][0]
    # the particle with the largest y component
    p = max(range(len(q["values"])), key=lambda i: abs(q["values"][i][1]))
    r = q["values"][p][1]
    q["values"][p][1] = r * (1 + 1e-6)
    messages = compareGolden.compare(path, ref, moved)
    expected = "%s: quantity %s at %s, particle %d, component y: %s %s against the reference %s" % (
        path, q["name"], q["at"], p, "%.13g" % (r * (1 + 1e-6)), q["unit"], "%.13g" % r)
    check("a value moved by 1e-6 is named: " + (messages[0] if messages else "no message"),
          len(messages) == 1 and messages[0].startswith(expected) and "above the tolerance" in messages[0])

    q["values"][p][1] = math.nan
    messages = compareGolden.compare(path, ref, moved)
    check("NaN fails", len(messages) == 1 and "component y: nan" in messages[0])

    other = copy.deepcopy(ref)
    other["scene"]["laws"]["contact"]["friction_"] = 0.4
    other["scene"]["laws"]["contact"].pop("friction")
    messages = compareGolden.compare(path, ref, other)
    check("another scene is named",
          any("scene/laws/contact/friction: \"(absent)\" against the reference 0.3" in m for m in messages))

    fewer = copy.deepcopy(ref)
    dropped = fewer["quantities"].pop()
    messages = compareGolden.compare(path, ref, fewer)
    check("a quantity the test no longer computes is named",
          messages == ["%s: quantity %s at %s: in the reference, not computed by the test"
                       % (path, dropped["name"], dropped["at"])])

    with tempfile.TemporaryDirectory() as tmp:
        target = os.path.join(tmp, "written.json")
        check("a missing file is named",
              compareGolden.compare_or_write(target, ref) == [target + ": cannot be read; write it "
                                                                        "with FINES_REGENERATE_GOLDEN=1"])
        os.environ["FINES_REGENERATE_GOLDEN"] = "1"
        compareGolden.compare_or_write(target, ref)
        del os.environ["FINES_REGENERATE_GOLDEN"]
        check("FINES_REGENERATE_GOLDEN=1 writes a file that then compares equal",
              compareGolden.compare_or_write(target, ref) == [])
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
