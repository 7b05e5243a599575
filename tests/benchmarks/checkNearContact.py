"""Checks the near-contact study's CSV files (benchmarks/nearContact).

  checkNearContact.py reduced RESULTS_DIR
      the reduced set just run: both sweeps wrote every gap, each measured
      value is finite and positive, the calibration (the far resistance in
      the same box over Brenner's) lies within CALIBRATION_RANGE, and each
      relative error is within REDUCED_TOLERANCE of the reference.
  checkNearContact.py committed RESULTS_DIR
      the committed results: every file well formed, and every row's error
      printed against the issue's goals (GOALS: 10% at 8 cells per diameter,
      5% at 16). The corrected law's widened-gap normal form is held to
      them (WIDENED_HELD); for the cut-off form what is
      held is the accuracy measured for the recommended setting, TRT with
      Noble and Torczynski's weighting and the corrected lubrication
      (RECOMMENDED, with its worst error plus a margin), so that a change
      that makes it worse fails, and the lattice alone at resolved gaps
      (>= RESOLVED_GAP radii, TRT or BGK with Noble and Torczynski's
      weighting) within RESOLVED_TOLERANCE of Brenner's series; and the
      tau-1 cells' resistance at tau 0.6 within TAU_INVARIANCE of tau 1's.

REDUCED_TOLERANCE is the issue's goal at 8 cells per diameter, which the
recommended setting, the widened-gap normal form, meets at the reduced gaps
(measured -0.9%, -0.3%, -1.9% at the wall and -0.3%, -1.2%, -3.5% for two
spheres at 0.05, 0.25 and 1 a in the 12-radius box, where the cut-off form at
1.1 cells was -15.8% and -19.1% at 0.25 a).
"""
import csv
import glob
import math
import os
import sys

REDUCED_TOLERANCE = 0.10
# collision label, lubrication -> the largest |error| held at 8 cells per
# diameter (measured 18.0% for the normal sweeps at tau 1, normal cut-off 1 cell, benchmarks/nearContact/results/calibration)
# (and 14.1% with 1.1 cells at tau 1, 13.9% with the tau-1 cells at tau 0.6,
# results/calibration/normalCutoff1.1, results/tau1Cells)
RECOMMENDED = {("trt-nobleTorczynski", "corrected"): 0.20,
               ("trt-nobleTorczynskiTau1", "corrected"): 0.20}
# the same for the sphere driven along the wall, the tangential cut-off 0.15
# cells (measured worst 7.6%, at 0.05 a: the 10% at 8 cells per
# diameter, results/calibration/tangentialCutoff0.15)
# (the tau-1 cells at tau 0.6: the same 7.6%, results/tau1Cells)
RECOMMENDED_TANGENTIAL = {("trt-nobleTorczynski", "corrected"): 0.10,
                          ("trt-nobleTorczynskiTau1", "corrected"): 0.10}
# the sphere turned about an axis parallel to the wall with the same cut-off
# (measured worst 9.97% at tau 1, 9.9% with the tau-1 cells at tau 1.5, both
# at 0.05 a, above the cut-off: the goal's edge, held with a point's margin)
RECOMMENDED_ROTATION = {key: 0.11 for key in RECOMMENDED_TANGENTIAL}
# The widened-gap form of the normal part (normalGapOffset > 0; 0.4 cells
# within 8, TRT with Noble and Torczynski's weighting or their tau-1 cells),
# per cells per diameter: held to the goal at 8 (measured 3.6% worst), and at
# 16 to its measured 6.2% (two spheres at 0.5 a, the lattice's resolved
# range; the wall 4.3%) with a margin (results/widenedGap)
WIDENED_COLLISIONS = {"trt-nobleTorczynski", "trt-nobleTorczynskiTau1"}
WIDENED_HELD = {8: 0.10, 16: 0.07}
# resolvedDemFoam (collision label resolvedDemFoam-D<nu dt/dx^2>) with its
# own calibration, the widened-gap form at 0.3 cells within 8 and the
# tangential cut-off 0.15: held to the goal at 8 cells per diameter (measured
# worst 4.9% at the wall, 7.7% for two spheres, +2.6% along the wall at
# 0.01 a; 16 cells per diameter: the wall 4.3%, results/resolvedDemFoam);
# alone at resolved gaps (>= RESOLVED_GAP)
# within its measured 6.7% with a margin
FOAM = "resolvedDemFoam"
FOAM_HELD = {8: 0.10, 16: 0.05}
# Two spheres at 16 cells per diameter with the 8-cell calibration miss the
# goal: measured +17.3% at 0.05 a (the law's 0.3 cells per surface overshoots
# there; alone the pair would want 0.15), held at what it measures
FOAM_HELD_CASE = {("twoSpheres", 16): 0.18}
FOAM_RESOLVED_TOLERANCE = 0.10
TANGENTIAL_CASES = ("wallParallel",)
# The towed sliding pair, the same 0.15 cells: measured worst 10.7%, at 0.05 a
# (0.2 cells, above the cut-off: the lattice's own deficit;
# results/sliding/tangentialCutoff0.15), -4.9% at 0.01 a
SLIDING_HELD = {("trt-nobleTorczynski", "corrected"): 0.11}
RESOLVED_GAP = 0.5
RESOLVED_TOLERANCE = 0.20  # measured worst 19.5%: TRT tau 0.6, two spheres at 0.5 a
CALIBRATION_RANGE = (0.5, 2.0)
GOALS = {8: 0.10, 16: 0.05}
REDUCED_CASES = ("wallNormal", "twoSpheres")
REDUCED_GAPS = 3


def rows_of(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def number(row, key):
    try:
        return float(row[key])
    except (KeyError, ValueError):
        return float("nan")


def check_reduced(folder):
    failures = []
    for case in REDUCED_CASES:
        files = glob.glob(os.path.join(folder, case + "_*_reduced.csv"))
        if len(files) != 1:
            failures.append(f"{case}: expected one reduced CSV in {folder}, found {len(files)}")
            continue
        if not os.path.exists(files[0][:-4] + ".png"):
            failures.append(f"{case}: no PNG beside {files[0]}")
        rows = rows_of(files[0])
        if len(rows) != REDUCED_GAPS:
            failures.append(f"{case}: {len(rows)} rows, expected {REDUCED_GAPS}")
        for r in rows:
            m, ref, err, cal = (number(r, k) for k in ("measured", "reference", "relError",
                                                       "calibration"))
            where = f"{case} gap {r.get('gap_a')} a"
            print(f"{where}: measured {m:.4g}, reference {ref:.4g}, error {err:+.3f}, "
                  f"calibration {cal:.3f}")
            if not (m > 0 and math.isfinite(m)):
                failures.append(f"{where}: measured resistance {m} is not a positive number")
                continue
            if not CALIBRATION_RANGE[0] < cal < CALIBRATION_RANGE[1]:
                failures.append(f"{where}: calibration {cal} outside {CALIBRATION_RANGE}")
            if not abs(err) <= REDUCED_TOLERANCE:
                failures.append(f"{where}: relative error {err:+.3f} above "
                                f"{REDUCED_TOLERANCE}")
    return failures


def check_committed(folder):
    failures = []
    files = sorted(glob.glob(os.path.join(folder, "**", "*.csv"), recursive=True))
    files = [f for f in files if rows_of(f) and "relError" in rows_of(f)[0]]
    if not files:
        failures.append(f"no results CSV in {folder}")
    for path in files:
        name = os.path.relpath(path, folder)
        for r in rows_of(path):
            err = number(r, "relError")
            cpd = int(number(r, "cellsPerDiameter")) if r.get("cellsPerDiameter") else 0
            goal = GOALS.get(cpd)
            key = (r.get("collision"), r.get("lubrication"))
            where = (f"{name}: {r.get('case')} {key[0]} {key[1]} tau {r.get('tau')} "
                     f"{cpd} cells/d gap {r.get('gap_a')} a")
            if not math.isfinite(err):
                continue
            met = "meets" if goal is not None and abs(err) <= goal else "misses"
            print(f"{where}: error {err:+.3f} ({met} the goal {goal})")
            held = None
            if cpd == 8 and r.get("case") in REDUCED_CASES:
                held = RECOMMENDED.get(key)
            elif cpd == 8 and r.get("case") in TANGENTIAL_CASES:
                held = RECOMMENDED_TANGENTIAL.get(key)
            elif cpd == 8 and r.get("case") == "wallRotation":
                held = RECOMMENDED_ROTATION.get(key)
            elif cpd == 8 and r.get("case") == "sliding":
                held = SLIDING_HELD.get(key)
            widened = number(r, "normalGapOffset") > 0
            if widened and r.get("case") in REDUCED_CASES and key[0] in WIDENED_COLLISIONS:
                held = WIDENED_HELD.get(cpd)
            foam = (key[0] or "").startswith(FOAM)
            if foam and key[1] == "corrected" and (
                    (widened and r.get("case") in REDUCED_CASES)
                    or r.get("case") in TANGENTIAL_CASES):
                held = FOAM_HELD_CASE.get((r.get("case"), cpd), FOAM_HELD.get(cpd))
            if (foam and key[1] == "none" and number(r, "gap_a") >= RESOLVED_GAP
                    and abs(err) > FOAM_RESOLVED_TOLERANCE):
                failures.append(f"{where}: resolvedDemFoam alone at a resolved gap, error "
                                f"{err:+.3f} above {FOAM_RESOLVED_TOLERANCE}")
            if held is not None and abs(err) > held:
                failures.append(f"{where}: error {err:+.3f} above the measured {held}")
            if (key[1] == "none" and r.get("collision") in ("bgk", "trt-nobleTorczynski")
                    and number(r, "gap_a") >= RESOLVED_GAP and abs(err) > RESOLVED_TOLERANCE):
                failures.append(f"{where}: the lattice alone at a resolved gap, error {err:+.3f} "
                                f"above {RESOLVED_TOLERANCE}")
    return failures


# The tangential cut-off calibrated for TRT with Noble and Torczynski's
# weighting at every tau (calibrate.py, results/calibration/best.csv) and the
# largest predicted error with it over 0.01-2 a (measured 2.8%, 10.0%, 12.6%
# at tau 0.6, 1, 1.5: the tau-independence of the calibrated cut-off)
TANGENTIAL_CUTOFF_CELLS = 0.15
TANGENTIAL_CALIBRATED_WORST = 0.13


def check_calibration(folder):
    """The committed calibration picks the same tangential cut-off at every
    tau, within its measured worst error"""
    failures = []
    best = os.path.join(folder, "calibration", "best.csv")
    if not os.path.exists(best):
        return failures
    rows = [r for r in rows_of(best)
            if r["collision"] == "trt-nobleTorczynski" and r["kind"] == "tangential"]
    taus = sorted(float(r["tau"]) for r in rows)
    if taus != [0.6, 1.0, 1.5]:
        failures.append(f"{best}: the tangential calibration has tau {taus}, not 0.6, 1, 1.5")
    for r in rows:
        cutoff, worst = number(r, "cutoff_cells"), number(r, "worst")
        print(f"{best}: tangential cut-off at tau {r['tau']}: {cutoff} cells, worst {worst:.3f}")
        if cutoff != TANGENTIAL_CUTOFF_CELLS or worst > TANGENTIAL_CALIBRATED_WORST:
            failures.append(f"{best}: tau {r['tau']}: cut-off {cutoff} cells with worst {worst}, "
                            f"not {TANGENTIAL_CUTOFF_CELLS} within {TANGENTIAL_CALIBRATED_WORST}")
    return failures


# The superposition operator's own calibration (TRT, tau 1, 8 cells per
# diameter, results/superposition/calibration/best.csv): kind -> (the cut-off
# or widening in cells, its worst predicted error over 0.01-2 a, measured
# 19.4%, 9.8% and 14.8%), and the lattice alone's worst error of the
# bounce-back of the non-equilibrium part (results/calibration/best.csv),
# which the superposition operator's exceeds at every case
SUPERPOSITION_CALIBRATION = {"normal": ("cutoff_cells", 1.25, 0.20),
                             "normalWidened": ("widening_cells", 0.45, 0.10),
                             "tangential": ("cutoff_cells", 0.30, 0.15)}


def check_superposition_calibration(folder):
    """The committed superposition calibration: its cut-offs and widening
    within their measured errors, and its lattice alone further from the
    references near contact than the bounce-back of the non-equilibrium part"""
    failures = []
    best = os.path.join(folder, "superposition", "calibration", "best.csv")
    bounce = os.path.join(folder, "calibration", "best.csv")
    if not (os.path.exists(best) and os.path.exists(bounce)):
        return failures
    rows = {r["kind"]: r for r in rows_of(best) if r["collision"] == "trt-superposition"}
    theirs = {r["kind"]: r for r in rows_of(bounce)
              if r["collision"] == "trt-nobleTorczynski" and float(r["tau"]) == 1.0}
    for kind, (column, value, worst) in SUPERPOSITION_CALIBRATION.items():
        r = rows.get(kind)
        if r is None or number(r, column) != value or number(r, "worst") > worst:
            failures.append(f"{best}: {kind}: {r}, not {column} {value} within {worst}")
            continue
        print(f"{best}: {kind}: {value} cells, worst {number(r, 'worst'):.3f}")
        for key in (k for k in r if k.startswith("latticeAlone_") and r[k]):
            if theirs.get(kind, {}).get(key) and not number(r, key) > number(theirs[kind], key):
                failures.append(f"{best}: {kind}: {key} {r[key]} not above the bounce-back's "
                                f"{theirs[kind][key]}")
    return failures


# Noble and Torczynski's tau-1 cells at tau 0.6 and 1.5 against their cell at
# tau 1 (Noble and Torczynski's weighting, results/calibration/lattice), the
# sphere's speed in cells per step scaled by tau - 1/2 so that all run at one
# particle Reynolds number: the lattice's resistance, raw, at every gap.
# Measured within 0.5% at tau 0.6 and 0.2% at tau 1.5 but for the normal
# approach at 0.01 a (-0.6% at the wall, -1.3% for two spheres, where the
# lattice carries a tenth of the resistance with the law); Noble and
# Torczynski's weighting at tau 0.6 is 2.2% above at 2 a, at tau 1.5 3-17%
# below
TAU1_CELLS = {0.6: ("{case}_trt-nobleTorczynskiTau1_tau0.6_none_speed0.0004.csv",
                    ("wallNormal", "twoSpheres", "wallParallel")),
              1.5: ("{case}_trt-nobleTorczynskiTau1_tau1.5_none_speed0.004.csv",
                    ("wallNormal", "twoSpheres", "wallParallel", "wallRotation"))}
TAU1_BASE = os.path.join("calibration", "lattice", "{case}_trt-nobleTorczynski_tau1_none.csv")
TAU_INVARIANCE = 0.01
# The normal approach's smallest gap at tau 1.5
TAU_INVARIANCE_CONTACT = 0.02


def check_tau_invariance(folder):
    """The tau-1 cells' committed runs at tau 0.6 and 1.5 give tau 1's raw
    resistance at each gap both ran"""
    failures = []
    for tau, (pattern, cases) in TAU1_CELLS.items():
        for case in cases:
            cells, base = (os.path.join(folder, f.format(case=case)) for f in
                           (os.path.join("tau1Cells", pattern), TAU1_BASE))
            if not (os.path.exists(cells) and os.path.exists(base)):
                failures.append(f"{case}: no {cells} or {base}")
                continue
            tau1 = {number(r, "gap_a"): number(r, "raw") for r in rows_of(base)}
            for r in rows_of(cells):
                gap = number(r, "gap_a")
                if gap not in tau1:
                    continue
                change = number(r, "raw") / tau1[gap] - 1.0
                limit = TAU_INVARIANCE_CONTACT if gap < 0.02 else TAU_INVARIANCE
                print(f"{case} gap {gap} a: tau-1 cells at tau {tau} against tau 1, raw "
                      f"{change:+.4f}")
                if not abs(change) <= limit:
                    failures.append(f"{cells}: gap {gap} a: raw resistance {change:+.4f} from "
                                    f"tau 1's, above {limit}")
    return failures


def main(argv):
    if len(argv) != 2 or argv[0] not in ("reduced", "committed"):
        print("usage: checkNearContact.py reduced|committed RESULTS_DIR", file=sys.stderr)
        return 1
    if argv[0] == "reduced":
        failures = check_reduced(argv[1])
    else:
        failures = (check_committed(argv[1]) + check_calibration(argv[1])
                    + check_superposition_calibration(argv[1])
                    + check_tau_invariance(argv[1]))
    for f in failures:
        print("FAILED: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
