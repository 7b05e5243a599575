#!/usr/bin/env python3
"""The detachment convergence study's analysis
(tutorials/detachment/convergence/detachmentConvergence.py): the observed
order and the Richardson value on series of known order over the study's
resolutions 8, 12 and 16, the grid convergence index, a non-monotone set, and
the relative L2 of a history, and the pocket-force study's held scene and
phase statistics. Then, when the study's results are committed, that its
tables hold what the README reports: every goal with its measured value, the
Richardson rows with finite values and steady held-fine forces."""
import json
import math
import os
import sys

PROJECT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
STUDY = os.path.join(PROJECT, "tutorials", "detachment", "convergence")
sys.path.insert(0, STUDY)
import detachmentConvergence as dc  # noqa: E402

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


for order in (1.0, 2.0, 3.5):
    values = [2.0 - 7.0 / n ** order for n in (8, 12, 16)]
    p, extrapolated, uncertainty = dc.richardson(*values)
    check(p is not None and abs(p - order) < 1e-6, f"order {order}: measured {p}")
    check(abs(extrapolated - 2.0) < 1e-9, f"order {order}: extrapolated {extrapolated}, not 2")
    # GCI = 1.25 |f16 - f12| / (r^p - 1): 1.25 times the exact error of f16
    check(abs(uncertainty - 1.25 * (2.0 - values[2])) < 1e-9,
          f"order {order}: GCI {uncertainty}, not 1.25 |error of f16|")
p, extrapolated, uncertainty = dc.richardson(1.0, 1.2, 1.1)
check(p is None and extrapolated == 1.1 and abs(uncertainty - 0.2) < 1e-12,
      f"non-monotone: {p}, {extrapolated}, {uncertainty}")

history = {"time": [0.0, 1.0, 2.0], "upstream": [0.0, 1.0, 2.0], "downstream": [0.0, 2.0, 4.0]}
double = {"time": [0.0, 2.0], "upstream": [0.0, 4.0], "downstream": [0.0, 8.0]}
check(abs(dc.relative_l2(double, history, "upstream") - 1.0) < 1e-12,
      "a history twice the reference is 1 (100%) from it in relative L2")
check(dc.at(history, "downstream", 1.5) == 3.0, "linear interpolation")
check(dc.at(history, "downstream", 2.5) is None, "no value past the end")

# The grid-phase mean: two phases of a set, the mean and the sample standard
# deviation at each of the unshifted set's samples
shifted = {"time": [0.0, 1.0, 2.0], "upstream": [0.0, 3.0, 6.0], "downstream": [0.0, 2.0, 4.0]}
base = "lbm-trt-corrected-8"
mean = dc.phase_mean({(base, "r"): history, (base + "-phase1", "r"): shifted}, base, "r")
check(mean["count"] == 2 and mean["upstream"] == [0.0, 2.0, 4.0],
      f"phase mean of 1, 3 and 2, 6: {mean['upstream']}")
check(abs(mean["std_upstream"][2] - math.sqrt(8.0)) < 1e-12 and mean["std_downstream"][2] == 0,
      f"phase standard deviation of 2 and 6 is sqrt(8): {mean['std_upstream']}")
check(dc.phase_mean({}, base, "r") is None, "no phase mean without the unshifted set")

# The detachment time: the first crossing of the level, linear between samples
check(abs(dc.crossing_time(history, "upstream", 1.5) - 1.5) < 1e-12, "crossing at 1.5")
check(dc.crossing_time(history, "upstream", 5.0) is None, "no crossing past the largest value")

goals = os.path.join(STUDY, "results", "goals.json")
if os.path.exists(goals):
    with open(goals) as f:
        g = json.load(f)
    for key, v in g.items():
        check(math.isfinite(v["measured"]) and v["met"] == (v["measured"] <= v["goal"]),
              f"goals.json: {key}: {v}")
        if "demonstrated" in v:
            check(v["demonstrated"] == (v["met"] and v["phaseNoise"] <= v["goal"]),
                  f"goals.json: {key}: a goal is shown only above the grid-phase noise: {v}")

# The pocket-force study: the held scene locks the free fines only, the
# summary's phase statistics, and the committed table's runs are steady
import csv  # noqa: E402
import pocketForce as pf  # noqa: E402
scene = {"particles": [{"id": 1, "fixed": True}, {"id": 21}], "time": {"end": 1.0},
         "output": {"directory": "lbmDem", "interval": 0.1}}
with open(os.path.join(os.environ.get("TMPDIR", "/tmp"), "pocketForceScene.json"), "w") as f:
    json.dump(scene, f)
held = pf.held_scene(f.name, 3e-4)
check(held["particles"][1].get("lockTranslation") is True
      and "lockTranslation" not in held["particles"][0] and held["time"]["end"] == 3e-4,
      f"held scene: {held}")
rows = [{"cells": n, "phase": ph, "fine": "upstream", "fhx_N": v, "fhy_N": 1.0}
        for n, ph, v in ((8, "phase0", 1.0), (8, "phase1", 3.0), (12, "phase0", 2.0))]
summary = {(r["fine"], r["component"], r["cells"]): r for r in pf.summary_rows(rows, [8, 12])}
check(summary[("upstream", "fhx_N", 8)]["mean_N"] == 2.0
      and abs(summary[("upstream", "fhx_N", 8)]["relStd"] - math.sqrt(2.0) / 2.0) < 1e-12
      and summary[("upstream", "fhx_N", 12)]["phases"] == 1,
      f"pocket-force summary: {summary}")
table = os.path.join(STUDY, "results", "pocketForce.csv")
if os.path.exists(table):
    with open(table) as f:
        for r in csv.DictReader(f):
            check(float(r["lastChange"]) < 1e-3 and float(r["fhx_N"]) > 0,
                  f"pocketForce.csv: a run not steady or a fine pushed upstream: {r}")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("detachment convergence analysis: all checks passed")
