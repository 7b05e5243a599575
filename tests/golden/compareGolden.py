#!/usr/bin/python3
"""Golden references in Python: the comparer and writer of the reference files
of tests/reference/ (format in tests/reference/README.md; the C++ side is
tests/golden/golden.h), for the outputs of the executables.

As a module: build a reference with reference() and quantity(), then
compare_or_write(path, ref) returns the mismatch messages (none when every
value passes); with FINES_REGENERATE_GOLDEN=1 in the environment it writes the
file instead. As a script: compareGolden.py REFERENCE CANDIDATE compares a
candidate file of the same format against a reference (exit 1 on a mismatch).
"""
import json
import os
import sys

REGENERATE = "FINES_REGENERATE_GOLDEN=1 ctest --test-dir build -R golden"


def regenerating():
    """Whether the environment asks for the references to be rewritten."""
    return os.environ.get("FINES_REGENERATE_GOLDEN") == "1"


def largest_magnitude(values):
    return max((abs(v) for row in values for v in row), default=0.0)


def quantity(name, at, unit, values, relative, floor_factor, minimum_floor=0.0):
    """One per-particle quantity: values[p] the components of particle p; the
    absolute floor floor_factor times the largest component magnitude (at
    least minimum_floor)."""
    values = [[float(v) for v in row] for row in values]
    absolute = max(minimum_floor, floor_factor * largest_magnitude(values))
    return {"name": name, "at": at, "unit": unit,
            "tolerance": {"relative": relative, "absolute": absolute},
            "values": values}


def reference(what, generator, scene, quantities):
    return {"what": what, "generator": generator, "regenerate": REGENERATE,
            "scene": scene, "quantities": quantities}


def format_json(value, indent=0):
    """JSON text with arrays of numbers on one line (one particle a line)."""
    pad, close = "  " * (indent + 1), "  " * indent

    def number_array(a):
        return all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in a)

    if isinstance(value, dict) and value:
        items = [pad + json.dumps(k) + ": " + format_json(v, indent + 1) for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + close + "}"
    if isinstance(value, list) and value and not number_array(value):
        items = [pad + format_json(v, indent + 1) for v in value]
        return "[\n" + ",\n".join(items) + "\n" + close + "]"
    if isinstance(value, list):
        return "[" + ", ".join(json.dumps(v) for v in value) + "]"
    return json.dumps(value)


def number(x):
    return "%.13g" % x


def label(q):
    return "quantity %s at %s" % (q["name"], q["at"])


def scene_differences(path, theirs, ours, where=""):
    """One message per differing leaf of the two scenes (JSON pointer paths)."""
    if isinstance(theirs, dict) and isinstance(ours, dict):
        out = []
        for key in sorted(set(theirs) | set(ours)):
            out += scene_differences(path, theirs.get(key, "(absent)"), ours.get(key, "(absent)"),
                                     where + "/" + key)
        return out
    if isinstance(theirs, list) and isinstance(ours, list) and len(theirs) == len(ours):
        out = []
        for i, (t, o) in enumerate(zip(theirs, ours)):
            out += scene_differences(path, t, o, where + "/" + str(i))
        return out
    if theirs == ours:
        return []
    return ["%s: scene%s: %s against the reference %s (the test's scene is not the reference's)"
            % (path, where, json.dumps(ours), json.dumps(theirs))]


def compare_values(path, ours, ref, max_messages):
    """Messages for the values of ours against the reference entry ref, with the
    reference's tolerance."""
    rel = ref["tolerance"]["relative"]
    floor = ref["tolerance"]["absolute"]
    theirs = ref["values"]
    if len(theirs) != len(ours["values"]):
        return ["%s: %s: %d particles against the reference's %d"
                % (path, label(ours), len(ours["values"]), len(theirs))]
    messages, found = [], 0
    for p, (row, ref_row) in enumerate(zip(ours["values"], theirs)):
        if len(row) != len(ref_row):
            return messages + ["%s: %s, particle %d: %d components against the reference's %d"
                               % (path, label(ours), p, len(row), len(ref_row))]
        for c, (v, r) in enumerate(zip(row, ref_row)):
            allowed = rel * abs(r) + floor
            if abs(v - r) <= allowed:  # a NaN fails
                continue
            found += 1
            if found > max_messages:
                continue
            axis = "xyz"[c] if len(row) == 3 else str(c)
            messages.append(
                "%s: %s, particle %d, component %s: %s %s against the reference %s, |difference| %s "
                "above the tolerance %s (relative %s, absolute %s)"
                % (path, label(ours), p, axis, number(v), ours["unit"], number(r),
                   number(abs(v - r)), number(allowed), number(rel), number(floor)))
    if found > max_messages:
        messages.append("%s: %s: %d more mismatches" % (path, label(ours), found - max_messages))
    return messages


def compare(path, ref, ours, max_messages=10):
    """Mismatch messages of the candidate ours against the reference ref."""
    messages = scene_differences(path, ref["scene"], ours["scene"])
    theirs = {(q["name"], q["at"]): q for q in ref["quantities"]}
    mine = {(q["name"], q["at"]): q for q in ours["quantities"]}
    for key, q in mine.items():
        if key not in theirs:
            messages.append("%s: %s: not in the reference" % (path, label(q)))
        else:
            messages += compare_values(path, q, theirs[key], max_messages)
    for key, q in theirs.items():
        if key not in mine:
            messages.append("%s: %s: in the reference, not computed by the test" % (path, label(q)))
    return messages


def write(path, ref):
    with open(path, "w") as out:
        out.write(format_json(ref) + "\n")


def compare_or_write(path, ours, max_messages=10):
    """With regenerating(): write the file, return []. Otherwise the mismatch
    messages of ours against the file (empty when all values pass)."""
    if regenerating():
        write(path, ours)
        print("golden: wrote " + path)
        return []
    try:
        with open(path) as f:
            ref = json.load(f)
    except OSError:
        return [path + ": cannot be read; write it with FINES_REGENERATE_GOLDEN=1"]
    except ValueError as e:
        return [path + ": not a reference file: " + str(e)]
    try:
        return compare(path, ref, ours, max_messages)
    except (KeyError, TypeError) as e:
        return [path + ": not a reference file: missing " + str(e)]


def report(messages):
    """Print the messages; the exit status of a check (0 when none)."""
    for m in messages:
        print("FAILED: " + m)
    if not messages and not regenerating():
        print("golden: every value within its tolerance")
    return 1 if messages else 0


def main(argv):
    if len(argv) != 3:
        print("usage: compareGolden.py REFERENCE.json CANDIDATE.json", file=sys.stderr)
        return 2
    with open(argv[1]) as f:
        ref = json.load(f)
    with open(argv[2]) as f:
        ours = json.load(f)
    return report(compare(argv[1], ref, ours))


if __name__ == "__main__":
    sys.exit(main(sys.argv))
