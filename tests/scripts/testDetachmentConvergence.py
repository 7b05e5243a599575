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
import re

from studyChecks import STUDY, check, finish
import detachmentConvergence as dc  # noqa: E402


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

# The Richardson value of a family with four levels comes from its three
# finest (12, 16 and 20 cells per diameter)
levels = [{"cells": n, "phases": 2, "tangentialCutoff": 0.15, "dx_2ms_um": 2.0 - 7.0 / n,
           "std_2ms_um": 0.0} for n in (8, 12, 16, 20)]
levels[0]["dx_2ms_um"] = 5.0  # an 8-cell level off the first-order line
converged = dc.family_converged(levels)[0]
check(abs(converged["dx_2ms_um"] - 2.0) < 1e-4 and abs(converged["order_dx_2ms_um"] - 1.0) < 1e-3,
      f"a family's Richardson value from its three finest levels: {converged}")

# A level with fewer grid phases than the reference family's is carried to
# them by the reference's ratio of its all-phase mean to its mean at the
# same phases: a family at a fixed share of the reference at every phase
# gets that share of the reference's all-phase mean
reference = {"": 1.0, "-phase1": 1.2, "-phase6": 1.6, "-phase7": 1.4}
carriedRows = ([{"set": "ref" + s, "run": "attractive", "fine": "upstream", "dx_2ms_um": str(x)}
                for s, x in reference.items()]
               + [{"set": "ref" + dc.MEAN, "run": "attractive", "fine": "upstream",
                   "dx_2ms_um": "9.0"}]
               + [{"set": "pocket" + s, "run": "attractive", "fine": "upstream",
                   "dx_2ms_um": str(0.5 * reference[s])} for s in ("", "-phase6")])
ran = [r for r in carriedRows if r["set"].startswith("pocket")]
factor = dc.phase_carried(carriedRows, ran, "pocket", "ref", "dx_2ms_um")
check(abs(0.5 * (1.0 + 1.6) / 2 * factor - 0.5 * sum(reference.values()) / 4) < 1e-12,
      f"a level carried to the reference's phases: factor {factor}")
check(dc.phase_carried(carriedRows, ran, "pocket", "pocket", "dx_2ms_um") == 1.0,
      "a level that ran every phase is not carried")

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
# The reference family's phases a member of the more phases counts in the
# mean too
mean = dc.phase_mean({("lbm-trt-corrected-16-tangential0.15", "r"): history,
                      ("lbm-trt-corrected-16-tangential0.15-phase7", "r"): shifted},
                     "lbm-trt-corrected-16-tangential0.15", "r")
check(mean["count"] == 2, f"a phase of MORE_PHASES counts in the mean: {mean['count']}")

# The eight phases of the reference family: the unshifted lattice, PHASES
# and MORE_PHASES, distinct quarter-cell shifts, each x and each z shift of
# the 4 x 4 sub-cell grid twice, so that the mean weighs every offset alike
shifts = [(0.0, 0.0)] + list(dc.ALL_PHASES.values())
check(len(set(shifts)) == 8, f"eight distinct grid phases: {shifts}")
for axis in (0, 1):
    counts = {q: sum(1 for s in shifts if s[axis] == q) for q in (0.0, 0.25, 0.5, 0.75)}
    check(set(counts.values()) == {2}, f"each shift twice along axis {axis}: {counts}")
for phase in dc.MORE_PHASES:
    for base in dc.CALIBRATED_BASES + (dc.FINER_BASE,):
        name = f"{base}-{phase}"
        check(name in dc.SETS and dc.SETS[name][6] == dc.MORE_PHASES[phase]
              and dc.TANGENTIAL_CUTOFF[name] == 0.15, f"{name}: the family's law at its shift")
    check(f"lbm-trt-corrected-8-{phase}" not in dc.SETS,
          f"{phase}: only the reference family at 8, 12, 16 and 20 cells")

# The z mirror: (1/4, 1/4) is (1/4, 3/4) mirrored about the fines' plane,
# (3/4, 3/4) is (3/4, 1/4); the phases with z shift 0 or 1/2 are their own
# images. Where both of a pair ran (8 and 12 cells per diameter) their
# histories agree to round-off, which is what lets one stand for the other
ref8 = "lbm-trt-corrected-8-tangential0.15"
check(dc.mirror_image(ref8 + "-phase4") == ref8 + "-phase2"
      and dc.mirror_image(ref8 + "-phase3") == ref8 + "-phase5",
      "phase4 mirrors phase2, phase3 mirrors phase5")
check(all(dc.mirror_image(f"{ref8}-{p}") is None for p in ("phase1", "phase6", "phase7"))
      and dc.mirror_image(ref8) is None, "z shifts 0 and 1/2 are their own images")
check(dc.mirror_image("lbm-trt-corrected-8-phase2") is None,
      "no image among a family's sets that lacks the mirrored phase")
for cells in (8, 12):
    for a, b in (("phase4", "phase2"), ("phase5", "phase3")):
        names = [f"lbm-trt-corrected-{cells}-tangential0.15-{p}" for p in (a, b)]
        paths = [dc.set_file(n, "attractive", "displacement_lbm.csv") for n in names]
        if None in paths:
            continue
        ha, hb = (dc.read_history(n, "attractive") for n in names)
        check(ha["mirrorOf"] is None and hb["mirrorOf"] is None, f"{names}: their own runs")
        scale = max(abs(v) for v in hb["upstream"])
        worst = max(abs(x - y) for f in dc.FINES for x, y in zip(ha[f], hb[f])) / scale
        check(len(ha["time"]) == len(hb["time"]) and worst < 1e-6,
              f"{names[0]} is not {names[1]} mirrored: {worst:.2e}")

# The detachment time: the first crossing of the level, linear between samples
check(abs(dc.crossing_time(history, "upstream", 1.5) - 1.5) < 1e-12, "crossing at 1.5")
check(dc.crossing_time(history, "upstream", 5.0) is None, "no crossing past the largest value")

# Committed rows of a set with no history here are kept; a fresh set's replace
# its committed ones; a phase mean needs every committed phase's history
fresh = [{"set": "a", "run": "r", "fine": "upstream", "x": 2}]
committed = [{"set": "a", "run": "r", "fine": "upstream", "x": 1},
             {"set": "b", "run": "r", "fine": "upstream", "x": 3},
             {"set": "b", "run": "other", "fine": "upstream", "x": 4}]
check([(r["set"], r["run"], r["x"]) for r in dc.carried(fresh, committed)]
      == [("a", "r", 2), ("b", "other", 4), ("b", "r", 3)],
      f"carried rows: {dc.carried(fresh, committed)}")
# A rerun's figure that needs an absent family (L2_vs_16) comes from its
# committed row, only where that row is of the same run
same = {"set": "a", "run": "r", "fine": "upstream", "L2_vs_16": None,
        **{f"dx_{t}ms_um": 0.5 for t in ("0.5", "1", "2")}}
committedRow = {**{k: str(v) for k, v in same.items()}, "L2_vs_16": "0.17"}
other = {**same, "dx_2ms_um": 0.6}
dc.keep_uncomputed(same, [committedRow])
dc.keep_uncomputed(other, [committedRow])
check(same["L2_vs_16"] == "0.17" and other["L2_vs_16"] is None,
      f"uncomputed figures kept only for the same run: {same}, {other}")
phases = [{"set": base + "-phase1", "run": "r"}]
check(not dc.complete_phases({(base, "r"): history}, phases, base, "r")
      and dc.complete_phases({(base, "r"): history, (base + "-phase1", "r"): shifted},
                             phases, base, "r"),
      "a phase mean waits for the history of every committed phase")
points = [{"set": s_, "run": "attractive", "fine": "upstream", "dx_0.5ms_um": v,
           "dx_1ms_um": v, "dx_2ms_um": v} for s_, v in ((base, 1.0), (base + "-phase2", 3.0))]
times = [{"set": s_, "run": "attractive", "fine": "upstream", "t_detach_ms": t}
         for s_, t in ((base, 1.0), (base + "-phase2", 2.0))]
stats = dc.family_stats(points, times, [base])[0]
check(stats["phases"] == 2 and stats["dx_2ms_um"] == 2.0
      and abs(stats["std_2ms_um"] - math.sqrt(2.0)) < 1e-5 and stats["t_detach_ms"] == 1.5,
      f"family statistics of 1 and 3 um, 1 and 2 ms: {stats}")

# Each method's own family converges to its own Richardson value, and
# resolvedDemFoam's row says how far it is from the lattice's (2.2 against
# 2.0 um: +10%), with the two uncertainties' sum
series = []
for method, limit in (("lbm", 2.0), ("foam", 2.2)):
    for n, name in zip((8, 12, 16), dc.METHOD_FAMILIES[method]):
        series.append({"set": name, "run": "attractive", "fine": "upstream",
                       **{f"dx_{t}ms_um": limit - 7.0 / n ** 2 for t in ("0.5", "1", "2")}})
familyTimes = [{"set": r["set"], "run": "attractive", "fine": "upstream",
                "t_detach_ms": 1.5 + 4.0 / int(re.search(r"-([0-9]+)-", r["set"]).group(1))}
               for r in series]
converged = {r["method"]: r for r in dc.method_family_rows(series, familyTimes)
             if r["set"] == "converged"}
check(abs(converged["lbm"]["dx_2ms_um"] - 2.0) < 1e-4
      and abs(converged["foam"]["dx_2ms_um"] - 2.2) < 1e-4
      and all(abs(converged["foam"][f"differenceFromLbm_{t}ms"] - 0.1) < 1e-4
              for t in ("0.5", "1", "2"))
      and abs(converged["foam"]["combinedUncertainty_2ms"]
              - (converged["foam"]["uncertainty_2ms_um"]
                 + converged["lbm"]["uncertainty_2ms_um"]) / 2.0) < 1e-3
      and abs(converged["foam"]["differenceFromLbm_tDetach"]) < 1e-4,
      f"each method's own converged value: {converged}")

# The fourth level: on a series of order 2 (limit 2 um, 2 ms) the 8, 12 and
# 16-cell values predict the 20-cell one exactly, and 12, 16 and 20 give the
# same order and limit; a 20-cell value 5% above the series shows as that
# lead, and moves the 12/16/20 limit (two phases at 20: their noise is twice
# their standard error); a 16-to-20 step inside that noise sets no order
fourLevels = dc.CALIBRATED_BASES + (dc.FINER_BASE,)


def level_rows(shift20, spread20=0.001):
    pts, tms = [], []
    for n, name in zip((8, 12, 16, 20), fourLevels):
        x = 2.0 - 7.0 / n ** 2
        x20 = x * (1.0 + shift20) if n == 20 else x
        members = [name, name + "-phase1"] if n == 20 else [name]
        for k, member in enumerate(members):
            spread = spread20 * (1 if k else -1) if n == 20 else 0.0
            pts.append({"set": member, "run": "attractive", "fine": "upstream",
                        **{f"dx_{t}ms_um": x20 + spread for t in ("0.5", "1", "2")}})
            tms.append({"set": member, "run": "attractive", "fine": "upstream",
                        "t_detach_ms": 1.5 + 4.0 / n ** 2})
    return dc.finer_level_rows(dc.family_stats(pts, tms, fourLevels))


exact = {r["quantity"]: r for r in level_rows(0.0)}
# (family_stats rounds to 1e-5 um)
check(abs(exact["2ms"]["predicted20"] - (2.0 - 7.0 / 400.0)) < 1e-4
      and abs(exact["2ms"]["measuredMinusPredicted"]) < 1e-4
      and abs(exact["2ms"]["order_12_16_20"] - 2.0) < 1e-2
      and abs(exact["2ms"]["extrapolated_12_16_20"] - 2.0) < 1e-4
      and exact["2ms"]["phases20"] == 2
      and abs(exact["2ms"]["phaseNoise20"] - 2.0 * math.sqrt(2e-6) / math.sqrt(2.0)) < 3e-5
      and abs(exact["tDetach"]["extrapolated_12_16_20"] - 1.5) < 1e-4,
      f"the fourth level of an order-2 series: {exact}")
lead = {r["quantity"]: r for r in level_rows(0.05)}["2ms"]
check(abs(lead["measuredMinusPredicted"] - 0.05 * (2.0 - 7.0 / 400.0)) < 1e-4
      and abs(lead["relative_16_vs_20"] - (1.0 - (2.0 - 7.0 / 256.0)
                                            / (1.05 * (2.0 - 7.0 / 400.0)))) < 1e-3
      and lead["extrapolated_12_16_20"] > 2.05,
      f"a 20-cell value 5% above the series: {lead}")
fourGoals = dc.finer_goals([exact["2ms"], exact["tDetach"]])
check(len(fourGoals) == 4 and fourGoals["16 vs 20, x at 2 ms"]["met"]
      and abs(fourGoals["20 vs extrapolated (12, 16, 20), x at 2 ms"]["measured"]
              - 7.0 / 400.0 / 2.0) < 1e-4,
      f"the fourth level's goals: {fourGoals}")
# 12, 16 and 20 not monotone (the 20-cell value far below): no order, no
# distance from an extrapolated value, and no goal on it
below = {r["quantity"]: r for r in level_rows(-0.2)}["2ms"]
check(below["order_12_16_20"] is None and below["relative_20_vs_extrapolated"] is None
      and "20 vs extrapolated (12, 16, 20), x at 2 ms" not in dc.finer_goals([below])
      and "16 vs 20, x at 2 ms" in dc.finer_goals([below]),
      f"no order from 12, 16 and 20: {below}")
# The same series with the 20-cell phases 0.04 apart: the 16-to-20 step
# (0.0098 um) is inside their noise (0.04), so no order and no goal on it
noisy = {r["quantity"]: r for r in level_rows(0.0, 0.02)}["2ms"]
check(noisy["order_12_16_20"] is None and noisy["relative_20_vs_extrapolated"] is None
      and abs(noisy["phaseNoise20"] - 0.04) < 1e-4
      and "20 vs extrapolated (12, 16, 20), x at 2 ms" not in dc.finer_goals([noisy]),
      f"a 16-to-20 step inside the phase noise: {noisy}")
# The step's noise is the difference's: the lattice's 8-phase means at 12,
# 16 and 20 cells (0.704, 0.640, 0.595 um; noise 0.045 at 16, 0.030 at 20)
# step by 0.044, above the 20-cell noise but inside the two together
check(dc.resolved_order(0.704, 0.640, 0.595, 0.045, 0.030) is None
      and dc.resolved_order(0.704, 0.640, 0.595, 0.0, 0.030) is not None,
      "a 16-to-20 step inside the noise of the difference of the two means")
check(dc.finer_level_rows(dc.family_stats(series[:3], familyTimes[:3], fourLevels)) == [],
      "no fourth-level rows without the 20-cell level")

# The paired difference: each calibrated set against the 1/2-cell set of the
# same grid phase (+10% and +30% at two phases, whatever their own scatter)
calibrated = base + "-tangential0.15"
pairs = [{"set": s_, "run": "attractive", "fine": "upstream", "dx_2ms_um": v}
         for s_, v in ((base, 1.0), (calibrated, 1.1), (base + "-phase1", 2.0),
                       (calibrated + "-phase1", 2.6), (calibrated + "-phase2", 9.0))]
paired = dc.paired_difference(pairs, calibrated, base)
check(paired["pairs"] == 2 and abs(paired["pairedDifference"] - 0.2) < 1e-9
      and abs(paired["std_pairedDifference"] - math.sqrt(0.02)) < 1e-4,
      f"paired difference of +10% and +30%: {paired}")
check(paired["worstPairedDifference"] == 0.3, f"the worst pair of +10% and +30%: {paired}")
# The tau spread's goal is the worst pair's, per weighting and tau
tauGoals = dc.tau_goals([{"set": "lbm-trtNT1-corrected-8-tau0.6", "pairs": 3,
                          "worst_difference_2ms": -0.06, "worst_difference_tDetach": 0.01},
                         {"set": "lbm-trtNT1-corrected-8-tau1.5", "pairs": 4,
                          "worst_difference_2ms": 0.04, "worst_difference_tDetach": -0.02},
                         {"set": "lbm-bgk-corrected-8", "pairs": 1,
                          "worst_difference_2ms": 0.5, "worst_difference_tDetach": 0.1}])
check(sorted(v["met"] for v in tauGoals.values()) == [False, True, True, True]
      and len(tauGoals) == 4
      and abs(tauGoals["tau 0.6 vs 1 at 8 cells, Noble and Torczynski's tau-1 cells, "
                       "x at 2 ms"]["measured"] - 0.06) < 1e-12
      and tauGoals["tau 1.5 vs 1 at 8 cells, Noble and Torczynski's tau-1 cells, "
                   "detachment time"]["pairs"] == 4,
      f"tau goals from the paired table: {tauGoals}")

# A finished set's history and summary are archived, and read from the
# archive once its run folder is gone (as in a fresh clone)
import shutil  # noqa: E402
import tempfile  # noqa: E402
scratch = tempfile.mkdtemp()
dc.RESULTS, dc.HISTORIES = scratch, os.path.join(scratch, "histories")
runDir = os.path.join(scratch, base, "attractive")
os.makedirs(os.path.join(runDir, "case", "lbmDem"))
with open(os.path.join(runDir, "displacement_lbm.csv"), "w") as f:
    f.write("time_s,upstream_dx_m,downstream_dx_m\n0,0,0\n1e-3,1e-7,2e-7\n")
with open(os.path.join(runDir, "summary.json"), "w") as f:
    json.dump({"runs": {"attractive": {"lbm": {"upstreamId": 21, "downstreamId": 22}}}}, f)
with open(os.path.join(runDir, "case", "lbmDem", "summary.json"), "w") as f:
    json.dump({"wallTime_s": 12.5}, f)
dc.archive(base, "attractive")
shutil.rmtree(os.path.join(scratch, base))
archived = dc.read_history(base, "attractive")
check(archived is not None and archived["downstream"] == [0.0, 2e-7]
      and dc.wall_time(base, "attractive") == 12.5
      and dc.fine_ids(base, "attractive") == {"upstream": 21, "downstream": 22},
      f"archived history: {archived}")
shutil.rmtree(scratch)
dc.RESULTS, dc.HISTORIES = os.path.join(STUDY, "results"), os.path.join(STUDY, "results",
                                                                        "histories")

goals = os.path.join(STUDY, "results", "goals.json")
if os.path.exists(goals):
    with open(goals) as f:
        g = json.load(f)
    for key, v in g.items():
        check(math.isfinite(v["measured"]) and v["met"] == (v["measured"] <= v["goal"]),
              f"goals.json: {key}: {v}")
        # The tau-1 cells keep the tau spread within the goal, pair by pair
        if "tau-1 cells" in key:
            check(v["met"] and v["pairs"] >= 3, f"goals.json: {key}: {v}")
        if "demonstrated" in v:
            check(v["demonstrated"] == (v["met"] and v["phaseNoise"] <= v["goal"]),
                  f"goals.json: {key}: a goal is shown only above the grid-phase noise: {v}")

# A resolution step phase by phase: the mean over the phases both levels
# have, its noise over the distinct ones (a mirror image's row is no sample)
def step_row(name, x, mirror=""):
    return {"set": name, "run": "attractive", "fine": "upstream", "dx_2ms_um": x,
            "mirrorOf": mirror}


coarse, finer = "lbm-trt-corrected-12-tangential0.15", "lbm-trt-corrected-16-tangential0.15"
rows = [step_row(coarse, 1.1), step_row(finer, 1.0),
        step_row(coarse + "-phase2", 1.5), step_row(finer + "-phase2", 1.2),
        step_row(coarse + "-phase4", 1.5, "x"), step_row(finer + "-phase4", 1.2, "x"),
        step_row(coarse + "-phase6", 2.0)]
mean, noise = dc.paired_step(rows, coarse, finer)
check(abs(mean - (0.1 + 0.25 + 0.25) / 3) < 1e-12
      and abs(noise - 2.0 * (0.15 / math.sqrt(2.0)) / math.sqrt(2.0)) < 1e-12,
      f"paired resolution step: {mean} {noise}")
check(dc.paired_step(rows[:2], coarse, finer) is None, "paired step of one phase")
fields = dc.with_paired_steps({"12 vs 16, x at 2 ms": {"measured": 0.2}}, rows)
check(fields["12 vs 16, x at 2 ms"]["pairedResolved"] is True
      and fields["12 vs 16, x at 2 ms"]["measured"] == 0.2, f"paired goal fields: {fields}")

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
# The tau table pairs each run with trt's at tau 1 at the same phase only
rows = [{"collision": c, "tau": t, "cells": 8, "phase": ph, "fine": "upstream", "fhx_N": v,
         "fhy_N": 1.0}
        for c, t, ph, v in (("trt", 1.0, "phase0", 2.0), ("trt", 1.0, "phase1", 4.0),
                            ("trt", 0.6, "phase0", 2.2), ("trt", 0.6, "phase1", 4.8),
                            ("trt", 0.6, "phase2", 9.0), ("trtNT1", 0.6, "phase0", 3.0))]
taus = {(r["collision"], r["tau"], r["component"]): r for r in pf.tau_rows(rows)}
check(taus[("trt", 0.6, "fhx_N")]["phases"] == 2
      and abs(taus[("trt", 0.6, "fhx_N")]["difference"] - 0.15) < 1e-12
      and abs(taus[("trtNT1", 0.6, "fhx_N")]["difference"] - 0.5) < 1e-12
      and taus[("trt", 0.6, "fhy_N")]["difference"] == 0.0,
      f"pocket-force tau table: {taus}")
# A bed sphere touches a fine within 5% of its radius, across the periodic x
# and not across the wall's y
box = {"lo": [0.0, 0.0, 0.0], "hi": [10.0, 10.0, 10.0],
       "boundaries": ["periodic", "wall", "periodic"]}
pocket = {"box": box, "particles": [
    {"id": 21, "position": [0.5, 5.0, 5.0], "radius": 1.0},
    {"id": 1, "fixed": True, "position": [2.52, 5.0, 5.0], "radius": 1.0},
    {"id": 2, "fixed": True, "position": [8.5, 5.0, 5.0], "radius": 1.0},
    {"id": 3, "fixed": True, "position": [0.5, 7.2, 5.0], "radius": 1.0},
    {"id": 4, "fixed": True, "position": [0.5, 5.0, 7.04], "radius": 1.0},
    {"id": 5, "fixed": True, "position": [0.5, 8.99, 5.0], "radius": 1.0}]}
check(pf.touching(pocket, 21) == [1, 2, 4], f"pocket-force touching: {pf.touching(pocket, 21)}")
# A resolution run at eight phases without phase 4 takes phase 2's rows
# mirrored; one with it keeps its own, one at four phases gets none
rows = [{"collision": "trt", "tau": 1.0, "cells": n, "phase": ph, "fine": "upstream",
         "fhx_N": v, "fhy_N": 1.0}
        for n, ph, v in ((20, "phase2", 5.0), (20, "phase6", 6.0), (16, "phase2", 4.0),
                         (16, "phase4", 4.5), (16, "phase6", 5.0), (12, "phase2", 3.0))]
mirrored = pf.with_mirror_images(rows)
check(len(mirrored) == 7 and mirrored[-1]["phase"] == "phase4" and mirrored[-1]["cells"] == 20
      and mirrored[-1]["mirrorOf"] == "phase2" and mirrored[-1]["fhx_N"] == 5.0,
      f"pocket-force mirror images: {mirrored}")
check(pf.mirror_of(8, "phase4") == "phase2" and pf.mirror_of(20, "phase5") == "phase3"
      and pf.mirror_of(8, "phase2") is None and pf.mirror_of(8, "phase0") is None
      and pf.mirror_of(8, "phase4", 0.6) is None, "pocket-force mirror phases")
# A level finer than 16 is set against the value 8, 12 and 16 predict there
rows = [{"cells": n, "phase": "phase0", "fine": "upstream", "fhx_N": v, "fhy_N": 1.0}
        for n, v in ((8, 1.0 - 1.0 / 64), (12, 1.0 - 1.0 / 144), (16, 1.0 - 1.0 / 256),
                     (20, 0.9))]
finer = [r for r in pf.summary_rows(rows, [8, 12, 16, 20])
         if r["component"] == "fhx_N" and r["cells"] == 20][0]
check(abs(finer["predicted_N"] - (1.0 - 1.0 / 400)) < 1e-9,
      f"pocket-force predicted finer level: {finer}")
check(pf.study_set(12, "phase6") == "lbm-trt-corrected-12-tangential0.15-phase6"
      and pf.study_set(12, "phase3") == "lbm-trt-corrected-12-phase3"
      and all(pf.study_set(n, ph) in dc.SETS for n in (8, 12, 16) for ph in pf.PHASES),
      "pocket-force sets of the eight phases")
check(pf.run_folder(8, "phase2", 0.6, "trtNT1").endswith("8-tau0.6-trtNT1-phase2")
      and pf.run_folder(12, "phase0").endswith("12-phase0")
      and pf.study_set(8, "phase0", 0.6, "trtNT1") in dc.SETS,
      "pocket-force run folders and sets")
table = os.path.join(STUDY, "results", "pocketForce.csv")
mirrors = {}
if os.path.exists(table):
    with open(table) as f:
        for r in csv.DictReader(f):
            # Steady to 0.2% over the run's last tenth (tau 1.5 settles slowest:
            # 1.8e-3 at most; tau 0.6 and 1 below 3.4e-4)
            check(float(r["lastChange"]) < 2e-3 and float(r["fhx_N"]) > 0,
                  f"pocketForce.csv: a run not steady or a fine pushed upstream: {r}")
            # Each fine sits on four bed spheres
            check(r.get("touching") in (None, "", "4"), f"pocketForce.csv: touching: {r}")
            if not r.get("mirrorOf"):
                mirrors.setdefault((r["collision"], r["tau"], r["cells"], r["fine"]), {})[
                    r["phase"]] = float(r["fhx_N"])
    # Phases 4 and 5 are the mirror images of 2 and 3 (z about the fines'
    # plane): the same drag
    for key, by_phase in mirrors.items():  # (the rows run, not those copied: mirrorOf)
        for phase, image in (("phase4", "phase2"), ("phase5", "phase3")):
            if phase in by_phase and image in by_phase:
                check(abs(by_phase[phase] / by_phase[image] - 1.0) < 1e-6,
                      f"pocketForce.csv: {key} {phase} is not {image} mirrored")
    # The superposition operator's held drag is the same at every grid phase
    superposition = [v for key, by_phase in mirrors.items()
                     if key[0] == "trtSP" and key[3] == "upstream"
                     for v in by_phase.values()]
    if len(superposition) > 1:
        m = sum(superposition) / len(superposition)
        check(max(abs(v / m - 1.0) for v in superposition) < 5e-3,
              f"pocketForce.csv: trtSP's held drag scatters over the phases: {superposition}")
summary_table = os.path.join(STUDY, "results", "pocketForceSummary.csv")
if os.path.exists(summary_table):
    with open(summary_table) as f:
        by = {(r["fine"], r["component"], r["cells"]): r for r in csv.DictReader(f)}
    # The grid phase moves the fine's drag; the pocket's (the fine and the bed
    # spheres it touches) hardly: the phase redistributes the pocket's drag
    for cells in ("8", "12", "16", "20"):
        fine = by.get(("upstream", "fhx_N", cells))
        pocket = by.get(("upstream", "fhx_pocket_N", cells))
        if fine and pocket:
            spread, fine_spread = float(pocket["relStd"]), float(fine["relStd"])
            check(int(pocket["phases"]) == 8 and spread < fine_spread / 3,
                  f"pocketForceSummary.csv at {cells} cells: {fine} {pocket}")

# The committed tangential cut-off table: each resolution's mean is that of
# its sets' rows in convergence.csv, each error is taken from the study's
# reference (reference.csv, the upstream fine at 2 ms), and the study
# family's converged row is its Richardson value (richardson.csv)
tangential = os.path.join(STUDY, "results", "tangentialCutoff.csv")
if os.path.exists(tangential):
    with open(os.path.join(STUDY, "results", "convergence.csv")) as f:
        sets = list(csv.DictReader(f))
    with open(os.path.join(STUDY, "results", "reference.csv")) as f:
        ref = next(r for r in csv.DictReader(f) if r["fine"] == "upstream"
                   and float(r["time_ms"]) == 2.0)
    with open(os.path.join(STUDY, "results", "richardson.csv")) as f:
        rich = next(r for r in csv.DictReader(f) if r["run"] == "attractive"
                    and r["fine"] == "upstream" and float(r["time_ms"]) == 2.0)
    with open(tangential) as f:
        for r in csv.DictReader(f):
            check(abs(float(r["reference_2ms_um"]) - float(ref["extrapolated_um"])) < 1e-5
                  and abs(float(r["referenceUncertainty_2ms_um"])
                          - float(ref["uncertainty_um"])) < 1e-5,
                  f"tangentialCutoff.csv: {r['set']}'s reference is not reference.csv's")
            if r["set"] == "converged":
                if float(r["tangentialCutoff"]) == dc.TANGENTIAL_CUTOFF[dc.BASES[0]]:
                    check(abs(float(r["dx_2ms_um"]) - float(rich["extrapolated_um"])) < 1e-4
                          and abs(float(r["uncertainty_2ms_um"])
                                  - float(rich["uncertainty_um"])) < 1e-4,
                          f"tangentialCutoff.csv: the study family's converged value {r}"
                          " is not richardson.csv's")
                continue
            members = [float(x["dx_2ms_um"]) for x in sets if x["run"] == "attractive"
                       and x["fine"] == "upstream" and re.fullmatch(
                           re.escape(r["set"]) + r"(-phase[0-9])?", x["set"])]
            check(len(members) == int(r["phases"])
                  and abs(sum(members) / len(members) - float(r["dx_2ms_um"])) < 1e-4,
                  f"tangentialCutoff.csv: {r['set']}: {r['dx_2ms_um']} against {members}")

# The committed per-method table: the lattice's converged row is the study's
# reference (richardson.csv, the upstream fine at 2 ms)
methods = os.path.join(STUDY, "results", "methodConvergence.csv")
if os.path.exists(methods):
    with open(os.path.join(STUDY, "results", "richardson.csv")) as f:
        reference = next(r for r in csv.DictReader(f) if r["run"] == "attractive"
                         and r["fine"] == "upstream" and float(r["time_ms"]) == 2.0)
    with open(methods) as f:
        lbmConverged = [r for r in csv.DictReader(f)
                        if r["method"] == "lbm" and r["set"] == "converged"]
    check(len(lbmConverged) == 1
          and abs(float(lbmConverged[0]["dx_2ms_um"]) - float(reference["extrapolated_um"])) < 1e-4,
          f"methodConvergence.csv: the lattice's converged row {lbmConverged} is not "
          f"richardson.csv's {reference}")

# The superposition operator: the detachment the same at every grid phase of
# 8 cells per diameter (the bounce-back's scatters 15%), but early against
# the lattice's own Richardson value at every level, with the case's law and
# with its own calibration (x at 2 ms 1.3-2.6 um against 0.56, the
# detachment 21-28% early at 8, 12 and 16 cells)
if os.path.exists(methods):
    with open(os.path.join(STUDY, "results", "convergence.csv")) as f:
        spread = [float(r["dx_2ms_um"]) for r in csv.DictReader(f)
                  if r["set"].startswith(dc.SUPERPOSITION_BASES[0] + "-phase")
                  and not r["set"].endswith(dc.MEAN) and r["run"] == "attractive"
                  and r["fine"] == "upstream"]
    if len(spread) > 1:
        check(max(spread) / min(spread) - 1.0 < 5e-3,
              f"convergence.csv: the superposition detachment scatters over the phases: {spread}")
    with open(methods) as f:
        rows = list(csv.DictReader(f))
    reference = next(r for r in rows if r["method"] == "lbm" and r["set"] == "converged")
    for r in (r for r in rows if r["method"] == "lbmSuperposition" and r["cells"]):
        check(float(r["t_detach_ms"]) < 0.85 * float(reference["t_detach_ms"])
              and float(r["dx_2ms_um"]) > 2 * float(reference["dx_2ms_um"]),
              f"methodConvergence.csv: the superposition family against the reference: {r}")

# The main job's resolvedDemFoam step and inertia scale (Allrun.compare's
# defaults, the step 4e-6 s times the scale) are ones the study measured:
# each change against the one before it (1e-6 s to 4e-6 s, then the inertia
# scale with its step, in both methods) moves x at 2 ms by under 3% and the
# detachment time by under 1%, and each set runs the step and scale its name
# says
with open(os.path.join(os.path.dirname(STUDY), "Allrun.compare")) as f:
    compareScript = f.read()
mainScale = float(re.search(r"^inertiaScale=(\S+)", compareScript, re.M).group(1))
mainStep = 4e-6 * mainScale
for name, (_, step, correctors) in dc.FOAM_STEP_SETS.items():
    args = dc.allrun_args(name, "attractive", 2e-3, "/tmp/out")
    check(args[args.index("-foam-step") + 1] == f"{step:g}"
          and args[args.index("-piso-correctors") + 1] == str(correctors),
          f"{name}: ../Allrun arguments {args}")
for name, (_, k, _) in dc.INERTIA_SETS.items():
    args = dc.allrun_args(name, "attractive", 2e-3, "/tmp/out")
    check(args[args.index("-inertia-scale") + 1] == f"{k:g}", f"{name}: ../Allrun arguments {args}")
stepSet = dc.FOAM_WIDENED_BASES[0] + "-step4e-06"
mainSets = [stepSet] + ([n for n, (_, k, step) in dc.INERTIA_SETS.items()
                         if k == mainScale and step in (None, mainStep)] if mainScale != 1 else [])
check(stepSet in dc.FOAM_STEP_SETS and len(mainSets) == (1 if mainScale == 1 else 3),
      f"Allrun.compare's inertia scale {mainScale} and foam step {mainStep}: the study's sets "
      f"{mainSets}")
pairedPath = os.path.join(STUDY, "results", "pairedDifference.csv")
if os.path.exists(pairedPath):
    with open(pairedPath) as f:
        paired = {r["set"]: r for r in csv.DictReader(f)}
    for name in mainSets:
        row = paired.get(name)
        check(row is not None and abs(float(row["difference_2ms"])) < 0.03
              and abs(float(row["difference_tDetach"])) < 0.01,
              f"pairedDifference.csv: the main job's {name} against its base: {row}")

finish("detachment convergence analysis: all checks passed")
