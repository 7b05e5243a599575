#!/usr/bin/env python3
"""Physics check of tutorials/detachment (any length), run in its folder
after Allrun. Reads results/summary.json.

For every method that ran:
- both free particles move downstream (positive horizontal displacement)
  and out of their pockets (positive vertical displacement): the 500 m/s^2
  drive (drag ~2e-10 N) overwhelms the DLVO attraction (~1e-12 N per
  contact) and the buoyant weight (5e-13 N);
- lubrication shortens the migration (the paper's Fig 14): the
  distance without it is larger than with it;
- the repulsive brine lets the particles migrate further than the attractive
  one (less attraction to the bed and to each other).
"""
import json
import sys

summary = json.load(open("results/summary.json"))
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


methods = sorted({m for by in summary["runs"].values() for m in by})
check(bool(methods), "some method ran")
for method in methods:
    for run in ("attractive", "noLubrication", "repulsive"):
        r = summary["runs"].get(run, {}).get(method)
        check(r is not None, "%s: %s ran" % (method, run))
        if r is None:
            continue
        for which in ("upstream", "downstream"):
            dx, dy = r[which + "Displacement_m"]
            check(dx > 0.0 and dy > 0.0,
                  "%s %s: %s particle moved downstream (%.3g m) and up (%.3g m)"
                  % (method, run, which, dx, dy))
    e = summary["effects"].get(method, {})
    check(e.get("lubricationShortensMigration") is True,
          "%s: lubrication shortens the migration (without / with = %s)"
          % (method, e.get("noLubricationOverLubrication")))
    check(e.get("repulsiveOverAttractive", 0.0) > 1.0,
          "%s: the repulsive brine migrates further (repulsive / attractive = %s)"
          % (method, e.get("repulsiveOverAttractive")))
if failures:
    sys.exit("checkDetachment: %d check(s) failed" % len(failures))
print("checkDetachment: all checks passed")
