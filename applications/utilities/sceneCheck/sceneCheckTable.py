#!/usr/bin/env python3
"""One Markdown table of several scene checks: a row per sceneCheck.json.

Usage: sceneCheckTable.py NAME=path/to/sceneCheck.json [NAME=...]

Columns: the main numbers (Pe eq (25), Bo eq (24), dislodgement eq (27),
Re_p, St, lattice Mach, cells per diameter, the DEM step bounds and sub-steps),
the advice for each physics (keep / can be switched off / missing / off), the
cells per diameter and the largest inertia scale for the accuracy,
so that a tutorial's runs can be compared at a glance; the full report of one
run says what each number means.
"""
import json
import math
import sys


def fmt(x):
    if x is None:
        return "n/a"
    if isinstance(x, str):
        return x
    if x == 0 or (1e-3 <= abs(x) < 1e4):
        return f"{x:.3g}"
    return f"{x:.2e}"


def main(args):
    if not args:
        print(__doc__)
        return 1
    cols = [("Pe", "peclet"), ("Bo", "bond"), ("eps (27)", "dislodgement"), ("Re_p", "reynolds"),
            ("St", "stokes"), ("Mach", "mach"), ("cpd", "cellsPerDiameterFine"),
            ("eq (14) [s]", "contactBound_s"), ("lub. bound [s]", "lubricationBound_s"),
            ("DEM sub-steps", "subSteps")]
    physics = ["Brownian motion", "gravity", "DLVO", "lubrication"]
    head = ["run"] + [c[0] for c in cols] + physics + ["cpd for the accuracy",
                                                       "inertia scale up to"]
    print("| " + " | ".join(head) + " |")
    print("|" + " --- |" * len(head))
    for arg in args:
        name, _, path = arg.partition("=")
        with open(path) as f:
            j = json.load(f)
        n = j["numbers"]
        row = [name] + [fmt(n.get(key)) for _, key in cols]
        row += [j["physics"][p]["advice"] for p in physics]
        res = "; ".join(f"{r['method']} {fmt(r['cellsPerDiameterNeeded'])}"
                        for r in j.get("resolution", []))
        row.append(res or "n/a")
        inertia = j.get("inertia")
        row.append(f"{fmt(inertia['largest'])} ({inertia['limit']})" if inertia else "n/a")
        print("| " + " | ".join(row) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
