#!/usr/bin/env python3
"""Physics check of tutorials/dislodgement, run in its folder after Allrun
(-quick or the full set). Reads results/summary.json and results/forces.csv.

- Creeping flow (particle Reynolds number ~1e-3): the drag on the fixed top
  particle is linear in the flow velocity (fitted exponent 1 +- 0.02), and
  the Hele-Shaw coefficient omega fitted to it lies within 25% of the 60 the
  paper takes from Bedrikovetsky et al. (2011): we measure 57-60 (a factor two
  or a sign error in the drag or in the driving force fails);
- the lift on the fixed particle in its mirror-symmetric pocket is inertial:
  positive (away from the bed) and ~ v^2 (exponent 2 +- 0.2; Stokes flow gives
  none by reversibility, a spurious discretisation lift would be ~ v);
- the free particle moves downstream, slower than the fastest fluid, and the
  drag on it is below that on the fixed particle at the same pressure
  difference;
- the recommended lattice (Allrun -lattice recommended): every scene runs TRT
  with the tau-1 cells, and only the free runs carry the corrected
  lubrication;
- the full set only: the fixed runs are steady (drag change over the last
  fifth below 1e-3) and the drag at 8 cells per diameter is within 5% of that
  at 16.
"""
import csv
import json
import sys

summary = json.load(open("results/summary.json"))
rows = list(csv.DictReader(open("results/forces.csv")))
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


runs = json.load(open("results/runs/runs.json"))["runs"]
for run in runs:
    if run.get("lattice", "paper") != "recommended":
        continue
    scene = json.load(open("results/runs/%s/scene.json" % run["name"]))
    lubrication = scene["forces"].get("lubrication", {}).get("model")
    check(scene["fluid"].get("collision") == "trt"
          and scene["fluid"].get("solidWeighting") == "nobleTorczynskiTau1"
          and lubrication == (None if run["topFixed"] else "corrected"),
          "%s: TRT with the tau-1 cells, lubrication %s" % (run["name"], lubrication))

tau = summary["defaultTau"]
fit = summary["fits"]["fixed_tau%g" % tau]
check(abs(fit["dragExponent"] - 1.0) < 0.02,
      "fixed drag ~ v^%.4f (creeping flow: 1)" % fit["dragExponent"])
check(45.0 < fit["omega"] < 75.0, "fixed omega = %.2f (Hele-Shaw: 60)" % fit["omega"])
check(abs(fit["liftExponent"] - 2.0) < 0.2,
      "fixed lift ~ v^%.3f (inertial: 2)" % fit["liftExponent"])
for entry in summary["perPressureDifference"]:
    dp = entry["pressureDifference_Pa"]
    check(entry["fixed"]["lift_N"] > 0.0,
          "dP = %g Pa: fixed lift %.3g N points away from the bed" % (dp, entry["fixed"]["lift_N"]))
    free = entry["free"]
    check(0.0 < free["particleVelocity_m_s"] < entry["maxVelocity_m_s"],
          "dP = %g Pa: free particle moves downstream at %.3g m/s (fluid max %.3g)"
          % (dp, free["particleVelocity_m_s"], entry["maxVelocity_m_s"]))
    check(abs(free["drag_N"]) < entry["fixed"]["drag_N"],
          "dP = %g Pa: drag on the free particle %.3g N below the fixed one's %.3g N"
          % (dp, free["drag_N"], entry["fixed"]["drag_N"]))
if "gridCheck" in summary:
    g = summary["gridCheck"]
    check(abs(g["dragRelativeDifference"]) < 0.05,
          "drag at 8 cells per diameter %+.2f%% from 16" % (100 * g["dragRelativeDifference"]))
    for entry in summary["perPressureDifference"]:
        check(entry["fixed"]["dragChangeLastFifth"] < 1e-3,
              "dP = %g Pa: fixed run steady (drag change %.2g)"
              % (entry["pressureDifference_Pa"], entry["fixed"]["dragChangeLastFifth"]))
if failures:
    sys.exit("checkDislodgement: %d check(s) failed" % len(failures))
print("checkDislodgement: all checks passed")
