#!/usr/bin/env python3
"""Calibration of the corrected lubrication's cut-offs from the lattice alone.

Usage: calibrate.py RESULTS_DIR [-out DIR]

Reads the near-contact results without lubrication (`-lubrication none`,
files <case>_<collision>_tau<tau>_none[_phaseS].csv, resolvedDemFoam's
<case>_resolvedDemFoam-D<D>_none.csv, each grid phase a group of its own) and adds to each measured
resistance the corrected law's term at a trial cut-off h_c (in cells), the
same term lbmDem's DEM adds in a run with the corrected law:
    wall, normal:        1/eps - 1/eps_c                (eps = h/a)
    two equal spheres:   (1/2)(1/eps - 1/eps_c)         (kappa = 1: 1/4, at the
                                                          relative speed 2U)
    wall, parallel:      (8/15) ln(eps_c/eps)            (force, rotation locked)
    wall, rotation:      (2/5) ln(eps_c/eps)             (torque, translation locked)
    two equal spheres    (1/3) ln(eps_c/eps)             (force, towed at +-U, rotation
      sliding:                                            locked: Jeffrey & Onishi's 1/6 at
                                                          the relative speed 2U)
in units of the Stokes resistance, zero at and beyond eps_c. The normal
part's widened-gap form (src/colloid/lubrication.h) is calibrated too: a
trial widening g per sphere surface (n = 1 at the wall, 2 between the
spheres), within the range h_r of 8 cells,
    (1/eps - 1/(eps + n g/a)) - (1/eps_r - 1/(eps_r + n g/a))
times the same factors (kind normalWidened). The resistance
is additive in the quasi-steady sweep (the correction is an added force), so
the best cut-off per collision operator and tau follows without a run per
trial; a run with the chosen cut-off then checks it (README). The measured
values are normalised as in the study (the calibration column: the same
sphere far from the contact in the same box), the correction is added before
that factor, as in a run.

Writes DIR/cutoffs.csv (per collision, tau, case and trial cut-off: the
largest |error| over the gaps) and DIR/best.csv (the cut-off with the
smallest largest error, per collision and tau, normal and tangential).
"""
import argparse
import csv
import glob
import math
import os
import re

NORMAL = {"wallNormal": 1.0, "twoSpheres": 0.5}
TANGENTIAL = {"wallParallel": 8.0 / 15.0, "wallRotation": 2.0 / 5.0, "sliding": 1.0 / 3.0}
TRIALS = [round(0.05 + 0.05 * k, 2) for k in range(50)]  # 0.05 .. 2.5 cells
WIDENED_RANGE = 8.0  # cells: 2 a at 8 cells per diameter, the normalisation's gap
WIDENED_TRIALS = [round(0.05 * k, 2) for k in range(1, 21)]  # 0.05 .. 1 cell per surface
SURFACES = {"wallNormal": 1, "twoSpheres": 2}


def read(path):
    with open(path) as f:
        return [r for r in csv.DictReader(f)]


def correction(case, eps, epsC):
    if eps >= epsC:
        return 0.0
    if case in NORMAL:
        return NORMAL[case] * (1.0 / eps - 1.0 / epsC)
    return TANGENTIAL[case] * math.log(epsC / eps)


def widened_correction(case, eps, epsG, epsR):
    """The widened-gap form's normal term, epsG the widening per surface"""
    if eps >= epsR:
        return 0.0
    g = SURFACES[case] * epsG
    return NORMAL[case] * ((1.0 / eps - 1.0 / (eps + g)) - (1.0 / epsR - 1.0 / (epsR + g)))


def worst_error(rows, cutoffCells, widenedCells=None):
    """Largest |relative error| over the gaps with a reference, the cut-off
    in cells (a = cellsPerDiameter / 2 cells), or with widenedCells the
    widened-gap form's widening in cells within WIDENED_RANGE"""
    worst = 0.0
    for r in rows:
        ref, raw, cal = float(r["reference"]), float(r["raw"]), float(r["calibration"])
        if not (ref == ref and raw == raw and cal == cal):
            continue
        radiusCells = 0.5 * float(r["cellsPerDiameter"])
        eps, epsC = float(r["gap_a"]), cutoffCells / radiusCells
        if widenedCells is None:
            term = correction(r["case"], eps, epsC)
        else:
            term = widened_correction(r["case"], eps, widenedCells / radiusCells,
                                      WIDENED_RANGE / radiusCells)
        value = (raw + term) * cal
        worst = max(worst, abs(value - ref) / ref)
    return worst


def trial_columns(widened, trial):
    """The cut-off (the widened-gap form: its range) and the widening, cells"""
    if widened:
        return {"cutoff_cells": WIDENED_RANGE, "widening_cells": trial}
    return {"cutoff_cells": trial, "widening_cells": ""}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("results")
    parser.add_argument("-out", default=None)
    args = parser.parse_args()
    out = args.out or args.results
    os.makedirs(out, exist_ok=True)
    groups = {}
    for path in sorted(glob.glob(os.path.join(args.results, "*_none*.csv"))):
        # resolvedDemFoam's files have no tau
        m = re.match(r"(\w+?)_(.+?)(?:_tau([0-9.]+))?_none(_phase[0-9.]+)?\.csv",
                     os.path.basename(path))
        if m and m.group(1) in {**NORMAL, **TANGENTIAL}:
            # a grid phase's runs are a group of their own
            lattice = m.group(2) + (m.group(4) or "")
            groups.setdefault((lattice, m.group(3) or "-"), {})[m.group(1)] = read(path)
    rows, best = [], []
    for (collision, tau), cases in sorted(groups.items()):
        for kind, names in (("normal", NORMAL), ("normalWidened", NORMAL),
                            ("tangential", TANGENTIAL)):
            present = [c for c in names if c in cases]
            if not present:
                continue
            scores = []
            widened = kind == "normalWidened"
            for trial in (WIDENED_TRIALS if widened else TRIALS):
                per_case = {c: (worst_error(cases[c], WIDENED_RANGE, trial) if widened
                                else worst_error(cases[c], trial)) for c in present}
                rows.append({"collision": collision, "tau": tau, "kind": kind,
                             **trial_columns(widened, trial),
                             **{f"worst_{c}": round(v, 4) for c, v in per_case.items()}})
                scores.append((max(per_case.values()), trial, per_case))
            score, trial, per_case = min(scores)
            none = {c: worst_error(cases[c], 0.0) for c in present}
            best.append({"collision": collision, "tau": tau, "kind": kind,
                         **trial_columns(widened, trial), "worst": round(score, 4),
                         **{f"worst_{c}": round(v, 4) for c, v in per_case.items()},
                         **{f"latticeAlone_{c}": round(v, 4) for c, v in none.items()}})
            what = "widening" if widened else "cut-off"
            print(f"{collision:28s} tau {tau:4s} {kind:13s}: {what} {trial:.2f} cells, "
                  f"worst error {100 * score:.1f}% (lattice alone "
                  + ", ".join(f"{c} {100 * v:.1f}%" for c, v in none.items()) + ")")
    for name, table in (("cutoffs.csv", rows), ("best.csv", best)):
        keys = []
        for r in table:
            keys += [k for k in r if k not in keys]
        with open(os.path.join(out, name), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=keys, lineterminator="\n")
            w.writeheader()
            w.writerows(table)


if __name__ == "__main__":
    main()
