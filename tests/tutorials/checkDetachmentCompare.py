#!/usr/bin/env python3
"""Check of both methods on the detachment case (Allrun.compare -quick),
run in the tutorial folder. Reads results/compare/case/comparison/summary.json.

- Both methods ran every free particle and the report has their cost.
- The methods agree: the relative L2 difference of each free particle's
  displacement history and of its hydrodynamic force is below 0.3. Measured
  at 1e-4 s: 0.11 and 0.16-0.20; the lattice Boltzmann reference runs the
  paper's tau = 1, where its immersed-boundary drag is about 11% low, and the
  OpenFOAM solver's particles move about 12% further. A factor-of-two or a
  sign error in either method's coupling fails.
- Both move the particles downstream.
- The report takes each method's error from the convergence study's
  reference history (convergence/results/reference_attractive.csv): every
  free particle has a finite error for both methods, below 0.8 in relative
  L2 over the first 1e-4 s, and the report says that the methods' agreement
  is a consistency check. Measured: 0.40-0.42 (lbmDem) and 0.57-0.58
  (resolvedDemFoam), both at 8 cells per diameter with the paper's eq (23),
  against fines that creep 3.5 nm in that time; a factor two (1.0) fails.
"""
import json
import math
import sys

s = json.load(open("results/compare/case/comparison/summary.json"))
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


check(len(s["particles"]) == 2, "two free particles compared")
for pid, d in s["particles"].items():
    check(math.isfinite(d["displacementL2"]) and d["displacementL2"] < 0.3,
          "particle %s: displacement histories differ by %.3g (relative L2)"
          % (pid, d["displacementL2"]))
    check(math.isfinite(d["forceL2"]) and d["forceL2"] < 0.3,
          "particle %s: hydrodynamic forces differ by %.3g (relative L2)" % (pid, d["forceL2"]))
    check(d["finalDisplacementLbm_m"][0] > 0 and d["finalDisplacementFoam_m"][0] > 0,
          "particle %s: both methods move it downstream" % pid)
for method in ("lbmDem", "resolvedDemFoam"):
    c = s["cost"][method]
    check(c["steps"] > 0 and c["wallTime_s"] > 0, "%s: %d steps in %.1f s" %
          (method, c["steps"], c["wallTime_s"]))
converged = s.get("againstConvergedReference", {})
check(set(converged) == {"lbmDem", "resolvedDemFoam"},
      "both methods against the converged reference (%s)" % sorted(converged))
for method, by_pid in converged.items():
    check(len(by_pid) == 2, "%s: both free particles against the reference" % method)
    for pid, d in by_pid.items():
        check(math.isfinite(d["displacementL2"]) and d["displacementL2"] < 0.8,
              "%s, particle %s: x history %.3g (relative L2) from the converged reference"
              % (method, pid, d["displacementL2"]))
report = open("results/compare/case/comparison/report.md").read()
check("consistency check" in report and "## Against the converged reference" in report,
      "the report calls the agreement a consistency check and gives the reference's errors")
if failures:
    sys.exit("checkDetachmentCompare: %d check(s) failed" % len(failures))
print("checkDetachmentCompare: all checks passed")
