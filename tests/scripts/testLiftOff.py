#!/usr/bin/env python3
"""The lift-off study (tutorials/detachment/convergence/liftOff.py): the
towed scene, the gaps of a lifted fine, the interpolation at a lift, the
phase pairing and the convergence statistics on series of known order. Then,
when the study's results are committed, that its tables hold what the README
reports: R is the sum of its two parts and the lattice's resistance
converges at first order."""
import csv
import json
import math
import os

from studyChecks import STUDY, check, finish
import liftOff as lo  # noqa: E402


def close(a, b, tol=1e-9):
    return abs(a - b) <= tol * max(abs(a), abs(b), 1e-300)


# The towed scene: no body force, the free fines locked and moving up at the
# speed, the bed untouched
scene = {"fluid": {"bodyForce": [500.0, 0.0, 0.0]},
         "particles": [{"id": 1, "fixed": True}, {"id": 21}],
         "time": {"end": 1.0}, "output": {"directory": "lbmDem", "interval": 0.1}}
path = os.path.join(os.environ.get("TMPDIR", "/tmp"), "liftOffScene.json")
with open(path, "w") as f:
    json.dump(scene, f)
towed = lo.towed_scene(path, 2e-3, 3e-4)
fine, bed = towed["particles"][1], towed["particles"][0]
check(towed["fluid"]["bodyForce"] == [0.0, 0.0, 0.0] and fine["lockTranslation"] is True
      and fine["velocity"] == [0.0, 2e-3, 0.0] and "velocity" not in bed
      and "lockTranslation" not in bed and towed["time"]["end"] == 3e-4
      and towed["output"]["directory"] == "towed" and close(towed["output"]["interval"], 1e-5),
      f"towed scene: {towed}")

# A lifted fine's gap to a bed sphere below it at 53 degrees from the
# vertical (the detachment's contacts: normal (0.8, -0.6)), across the
# periodic x: at rest 0.02, raised by 0.1 the distance of the centres is
# |(1.616, -1.212 - 0.1)| (radii 1)
box = {"lo": [0.0, 0.0, 0.0], "hi": [10.0, 10.0, 10.0],
       "boundaries": ["periodic", "wall", "periodic"]}
pocket = {"box": box, "particles": [
    {"id": 21, "position": [9.0, 5.0, 5.0], "radius": 1.0},
    {"id": 1, "fixed": True, "position": [0.616, 5.0 - 1.212, 5.0], "radius": 1.0}]}
gaps = lo.pocketForce.surface_gaps(pocket, 21, 0.1)
check(close(lo.pocketForce.surface_gaps(pocket, 21)[1], 0.02, 1e-12)
      and close(gaps[1], math.hypot(1.616, 1.312) - 2.0, 1e-12),
      f"lifted gap: {gaps}, at rest {lo.pocketForce.surface_gaps(pocket, 21)}")

# Linear between the samples around the lift, the ends stretched by a part in
# 1e6 (a position's round-off), None beyond
xs, ys = [0.0, 1.0, 3.0], [10.0, 20.0, 0.0]
check(lo.interpolate(xs, ys, 0.5) == 15.0 and lo.interpolate(xs, ys, 2.0) == 10.0
      and abs(lo.interpolate(xs, ys, 3.0 + 1e-7)) < 1e-5 and lo.interpolate(xs, ys, 3.1) is None,
      "lift interpolation")

# Statistics on R = 2 - 1/N pN-like values: first order exactly; the phase
# scatter a factor per phase; the widened family paired at its phases
def fake_rows(family, cells, values_by_phase):
    return [{"family": family, "cells": cells, "phase": phase, "fine": "upstream",
             "lift_m": lift, "gap_m": 1e-8, "R_N": value, "lattice_N": value / 3.0,
             "law_N": 2.0 * value / 3.0}
            for phase, value in values_by_phase.items() for lift in lo.LIFTS]


rows = []
for n in (8, 12, 16, 20):
    rows += fake_rows("reference", n, {"phase0": 2.0 - 1.0 / n, "phase2": 1.1 * (2.0 - 1.0 / n)})
rows += fake_rows("widened", 12, {"phase0": 1.05 * (2.0 - 1.0 / 12), "phase1": 5.0})
rows = lo.with_mirror_images(rows)
copied = [r for r in rows if r.get("mirrorOf")]
check(len(copied) == 4 * len(lo.LIFTS) and all(r["phase"] == "phase4" and
                                               r["mirrorOf"] == "phase2" for r in copied),
      f"lift-off mirror images: {[(r['family'], r['cells'], r['phase']) for r in copied]}")
summary = {(r["family"], r["cells"], r["lift_m"]): r for r in lo.summary_rows(rows)}
lift = lo.LIFTS[0]
limit = summary[("reference", "extrapolated", lift)]
mean20 = (2.0 + 1.1 * 2 * 2.0 - (1.0 + 1.1 * 2) / 20) / 3.0  # phases 0, 2 and 4 (2's)
check(close(limit["order"], 1.0, 1e-6) and close(limit["R_N"], 2.0 * 3.2 / 3.0, 1e-9)
      and close(limit["firstOrder_R_N"], limit["R_N"], 1e-9)
      and close(summary[("reference", 20, lift)]["predicted_R_N"], mean20, 1e-9)
      and summary[("reference", 16, lift)]["phases"] == 3,
      f"lift-off summary: {limit}, {summary[('reference', 20, lift)]}")
widened = summary[("widened", 12, lift)]
check(close(widened["vsReference"], 0.05, 1e-12) and math.isnan(widened["std_vsReference"]),
      f"lift-off widened against the reference at its phases: {widened}")

# The pocket fit recovers the length whose first-order additions flatten
# levels made to lack it: R = R_inf - 12 u shape(cells) at every gap
shape8 = lo.pocket_shape(3e-8, 8)
check(close(shape8, (3e-8 / 2e-6) ** -0.5 - (8 * 0.5e-6 / 2e-6) ** -0.5, 1e-12)
      and close(lo.pocket_shape(3e-8, 16), 0.5 * ((3e-8 / 2e-6) ** -0.5 - 1.0), 1e-12)
      and lo.pocket_shape(5e-6, 8) == 0.0, "pocket term's shape")
fake_rows_ = [{"family": "reference", "cells": 8, "lift_m": lift, "gap_m": 3e-8 * (k + 1)}
              for k, lift in enumerate(lo.LIFTS)]
fake_summary = []
for k, lift in enumerate(lo.LIFTS):
    u = 2e-11 * (k + 1)
    for cells in (8, 12, 16, 20):
        fake_summary.append({"family": "reference", "cells": cells, "lift_m": lift,
                             "R_N": 1e-9 - 12 * u * lo.pocket_shape(3e-8 * (k + 1), cells),
                             "law_N": 1e-10})
    fake_summary.append({"family": "pocket", "cells": 8, "lift_m": lift, "R_N": 0.0,
                         "law_N": 1e-10 + 17.3 * u * lo.pocket_shape(3e-8 * (k + 1), 8)})
fitted = [r for r in lo.pocket_fit(fake_rows_, fake_summary) if r["cells"] == "levels"]
check(len(fitted) == 4 and all(close(r["fittedDeficit"], 12.0, 1e-9) for r in fitted),
      f"pocket fit: {fitted}")

# Each family's phases but the mirror images of earlier ones
check(lo.phases_of("reference", 16) == ["phase0", "phase1", "phase2", "phase3", "phase6",
                                        "phase7"]
      and lo.phases_of("widened", 12) == ["phase0", "phase1", "phase2", "phase3"]
      and lo.phases_of("widened", 16) == [], "lift-off phases")

# The committed tables
table = os.path.join(STUDY, "results", "liftOff.csv")
if os.path.exists(table):
    with open(table) as f:
        committed = list(csv.DictReader(f))
    for r in committed:
        check(close(float(r["R_N"]), float(r["lattice_N"]) + float(r["law_N"]), 1e-5)
              and float(r["R_N"]) > 0 and float(r["gap_m"]) > 2e-8,
              f"liftOff.csv: R is not the sum of its parts, or not against the lift: {r}")
summary_table = os.path.join(STUDY, "results", "liftOffSummary.csv")
if os.path.exists(summary_table):
    with open(summary_table) as f:
        by = {(r["family"], r["cells"], float(r["lift_m"])): r for r in csv.DictReader(f)}
    # The summary is the committed table's, whichever run folders are here
    if os.path.exists(table):
        again = lo.summary_rows(lo.with_mirror_images(lo.committed_rows(table)))
        def committed_R(r):
            row = by.get((r["family"], str(r["cells"]), r["lift_m"]))
            return float(row["R_N"]) if row else float("nan")
        check(len(again) == len(by) and all(close(r["R_N"], committed_R(r), 1e-5) for r in again),
              "liftOffSummary.csv is not the summary of liftOff.csv")
    for lift in lo.LIFTS:
        means = [float(by[("reference", str(n), lift)]["R_N"]) for n in (8, 12, 16)]
        # Each level resists more than the coarser one, and the gap's
        # resistance at 50 nm converges at first order (0.7 to 1.5)
        check(means[0] < means[1] < means[2], f"liftOffSummary.csv: not monotone at {lift}")
        # The fourth level lies within 2% of what 8, 12 and 16 predict there
        finer = by.get(("reference", "20", lift))
        if finer:
            check(abs(float(finer["R_N"]) / float(finer["predicted_R_N"]) - 1.0) < 0.02,
                  f"liftOffSummary.csv: 20 cells off the prediction at {lift}: {finer}")
    order = float(by[("reference", "extrapolated", lo.LIFTS[0])]["order"])
    check(0.7 < order < 1.5, f"liftOffSummary.csv: order {order} at 50 nm is not first")
    for n in ("8", "12", "16", "20"):
        creeping, resolved = by.get(("reference", n, lo.LIFTS[0])), by.get(("reference", n,
                                                                             lo.LIFTS[-1]))
        if creeping and resolved:
            # The grid phase scatters the creeping gap's resistance, five times and more
            # the one-cell gap's, and orders the detachment's x at 2 ms by it
            check(float(creeping["std_R_N"]) / float(creeping["R_N"])
                  > 5 * float(resolved["std_R_N"]) / float(resolved["R_N"])
                  and float(creeping["corr_lnR_lnx2ms"]) < -0.9,
                  f"liftOffSummary.csv at {n} cells: {creeping}")
    # The superposition operator: the resistance the same at every grid phase,
    # and short of the bounce-back's at the same phases by 15-40% at every
    # level and gap, with the case's law and with its own single-contact
    # calibration (which adds 0.1-11%: the gap it lacks is not the law's)
    for lift in lo.LIFTS:
        row = by.get(("superposition", "8", lift))
        if row:
            check(float(row["std_R_N"]) < 5e-3 * float(row["R_N"]),
                  f"liftOffSummary.csv: superposition scatters over the phases at {lift}: {row}")
        for n in ("8", "12", "16"):
            plain, calibrated = (by.get((f, n, lift)) for f in
                                 ("superposition", "superpositionCalibrated"))
            for row in (r for r in (plain, calibrated) if r):
                check(-0.40 < float(row["vsReference"]) < -0.15,
                      f"liftOffSummary.csv: superposition against the reference: {row}")
            if plain and calibrated:
                check(0.0 <= float(calibrated["R_N"]) / float(plain["R_N"]) - 1.0 < 0.15,
                      f"liftOffSummary.csv: the calibration at {lift}, {n} cells: {calibrated}")
# The pocket term: fitted on the reference family's levels, it leaves R the
# same at 8, 12, 16 and 20 cells per diameter at every gap (within 1%, where
# the family spreads by 5-15%), at the length the study runs (within 10% of
# the fit's); at 8 cells it adds 30-60% to the reference's resistance
pocket_table = os.path.join(STUDY, "results", "pocketFit.csv")
if os.path.exists(pocket_table):
    with open(pocket_table) as f:
        levels = [r for r in csv.DictReader(f) if r["cells"] == "levels"]
    check(len(levels) == len(lo.LIFTS), f"pocketFit.csv: {len(levels)} lifts")
    for r in levels:
        check(float(r["pocketSpread"]) < 0.01 and 0.05 < float(r["referenceSpread"]) < 0.15
              and abs(float(r["fittedDeficit"]) / float(r["deficit"]) - 1.0) < 0.1,
              f"pocketFit.csv: {r}")
    with open(pocket_table) as f:
        measured = [r for r in csv.DictReader(f) if r["measured_R_N"]]
    # where the pocket family ran, it gives the R predicted from its 8-cell law part
    # (the lattice part does not depend on the law: the motion is prescribed)
    check(len(measured) >= 4 and all(abs(float(r["measured_R_N"]) / float(r["pocket_R_N"]) - 1.0)
                                     < 0.01 for r in measured),
          f"pocketFit.csv: measured against predicted: {measured}")
    for lift in lo.LIFTS:
        row = by.get(("pocket", "8", lift))
        check(row is not None and 0.3 < float(row["vsReference"]) < 0.6,
              f"liftOffSummary.csv: the pocket term at 8 cells, {lift}: {row}")

finish("lift-off study: all checks passed")
