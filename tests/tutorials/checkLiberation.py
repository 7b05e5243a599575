#!/usr/bin/env python3
"""Physics check of tutorials/liberation, run in its folder after Allrun
(any length; ./Alltest runs -quick: 75 Pa, both brines, 1e-4 s).
Reads results/summary.json.

For every run and method:
- the free particles moved downstream on average (at 75 Pa the flow, 1.5 cm/s
  at its fastest, drags the bed's free layers along it);
- the eroded mass is not negative (nothing is above the plane at the start:
  the top of the sparse layer is at 9.66 um, the plane at 9.75 um) and the
  rate is finite.
On a set with both ends of the pressure range, both brines and the random
bed (the default and -full), the expected physics: the erosion rate
grows with the pressure difference, the repulsive brine erodes more than the
attractive one in total, the random-radius bed less than the uniform one.
"""
import json
import math
import sys

summary = json.load(open("results/summary.json"))
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


check(bool(summary["runs"]), "some run finished")
for run, by in summary["runs"].items():
    for method, e in by.items():
        check(e["meanFreeDisplacement_m"] > 0.0,
              "%s %s: free particles moved downstream by %.3g m on average"
              % (run, method, e["meanFreeDisplacement_m"]))
        check(e["erodedMass_kg"] >= 0.0 and math.isfinite(e["erosionRate_kg_m2_s"]),
              "%s %s: eroded mass %.3g kg, rate %.3g kg/m^2 s"
              % (run, method, e["erodedMass_kg"], e["erosionRate_kg_m2_s"]))
full = {"attractive_1.5", "attractive_75", "repulsive_75", "random_15", "attractive_15"}
if full <= set(summary["runs"]):
    for method, p in summary["physics"].items():
        check(p.get("rateGrowsWithPressure") is True,
              "%s: the erosion rate grows with the pressure difference" % method)
        check(p.get("repulsiveErodesMore") is True,
              "%s: the repulsive brine erodes more (repulsive / attractive total rate %s)"
              % (method, p.get("repulsiveOverAttractiveTotal")))
        ratio = p.get("randomOverUniform15Pa")
        check(ratio is not None and ratio < 1.0,
              "%s: the random-radius bed erodes less (%s)"
              % (method, p.get("randomOverUniform15Pa")))
if failures:
    sys.exit("checkLiberation: %d check(s) failed" % len(failures))
print("checkLiberation: all checks passed")
