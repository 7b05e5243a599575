"""x at 2 ms as the net of the pocket's two resolution deficits.

At every resolution the reference family's fines meet two resolution errors
of their pocket with opposite effects: the lift-off resistance R (the fines
lifted off, convergence/liftOff) falls short, which lets them out early, and
their share of the pocket's drag F (held, convergence/pocketForce) falls
short, which holds them back. The pocket family (the corrected law's pocket
term) moves R alone to its converged value at every level, at the same drag,
so the pair of families gives the two sensitivities apart:

    ln x = c + beta_R ln R + beta_F ln F

beta_R from the pocket and reference runs at the same grid phase and level,
beta_F from the reference family's levels once beta_R's part is taken out
(least squares over the levels). Each level's x at 2 ms, with both deficits
taken away, x (R_inf / R)^beta_R (F_inf / F)^beta_F, is then an estimate of
the converged x: the model holds where the levels' estimates agree. R_inf is
the pocket family's R, the same at every level (pocketFit.csv), F_inf the
held drag's Richardson value (pocketForceSummary.csv); R at the 30 nm gap.
The estimate's uncertainty: half the levels' range plus what F_inf's
uncertainty moves it by (beta_F times its relative uncertainty).
"""
import csv
import math
import os

LIFT = "5e-08"


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def level_inputs(results):
    """The reference family's R and F phase means per level, R_inf and F_inf
    with its uncertainty; None where a table is missing"""
    paths = [os.path.join(results, n) for n in ("liftOffSummary.csv", "pocketFit.csv",
                                                "pocketForceSummary.csv")]
    if not all(os.path.exists(p) for p in paths):
        return None
    lift, fit, force = (read(p) for p in paths)
    R = {int(r["cells"]): float(r["R_N"]) for r in lift
         if r["family"] == "reference" and r["lift_m"] == LIFT and r["cells"].isdigit()}
    pocketR = {int(r["cells"]): float(r["pocket_R_N"]) for r in fit
               if r["lift_m"] == LIFT and r["cells"].isdigit()}
    F = {int(r["cells"]): float(r["mean_N"]) for r in force
         if (r["fine"], r["component"]) == ("upstream", "fhx_N") and r["cells"].isdigit()}
    extrapolated = next(r for r in force if (r["fine"], r["component"], r["cells"])
                        == ("upstream", "fhx_N", "extrapolated"))
    Finf = (float(extrapolated["mean_N"]), float(extrapolated.get("std_N") or 0.0))
    Rinf = next(float(r["pocket_R_N"]) for r in fit
                if r["lift_m"] == LIFT and r["cells"] == "levels")
    return R, pocketR, F, Rinf, Finf


def x_2ms(rows, name):
    r = next((r for r in rows if r["set"] == name and r["run"] == "attractive"
              and r["fine"] == "upstream"), None)
    return None if r is None else float(r["dx_2ms_um"])


def phase_carried(x, ran, referenceBase, phases):
    """The factor that carries a level's mean over the grid phases it ran
    (ran: their suffixes) to every phase of the reference family's level
    (referenceBase, its phases among phases): the reference's all-phase
    mean over its mean at the same phases; 1 where the level ran them all.
    x: {set: value}. The grid phase moves both families alike (the pocket
    family's x stands in one ratio to the reference family's at every phase
    of a level: within 3% at 8 cells per diameter, 5% at 12 and 1% at 16
    and 20)"""
    every = [x[referenceBase + s] for s in phases if referenceBase + s in x]
    same = [x.get(referenceBase + s) for s in ran]
    if None in same or len(every) <= len(same):
        return 1.0
    return (sum(every) / len(every)) / (sum(same) / len(same))


def level_mean(rows, base, phases, reference_base=None):
    """The mean x at 2 ms over the grid phases of base that ran (the mirror
    images' rows included), and their count; carried to reference_base's
    phases (phase_carried) where given"""
    ran = {s: x for s, x in ((s, x_2ms(rows, base + s)) for s in phases) if x is not None}
    if not ran:
        return None, 0
    mean = sum(ran.values()) / len(ran)
    if reference_base is not None:
        x = {reference_base + s: x_2ms(rows, reference_base + s) for s in phases}
        mean *= phase_carried({k: v for k, v in x.items() if v}, ran, reference_base, phases)
    return mean, len(ran)


def sensitivities(rows, reference, pocket, phases, R, pocketR, F):
    """beta_R from the pairs (pocket, reference) at one phase and level,
    beta_F from the reference levels with beta_R's part taken out; the pairs"""
    pairs = []
    for cells, ref_base in reference.items():
        if cells not in pocket or cells not in pocketR:
            continue
        for suffix in phases:
            x_ref, x_pocket = x_2ms(rows, ref_base + suffix), x_2ms(rows, pocket[cells] + suffix)
            if x_ref and x_pocket:
                pairs.append((cells, math.log(x_pocket / x_ref)
                              / math.log(pocketR[cells] / R[cells])))
    betaR = sum(b for _, b in pairs) / len(pairs)
    levels = [(math.log(F[c]), math.log(x) - betaR * math.log(R[c]))
              for c, (x, _) in ((c, level_mean(rows, b, phases)) for c, b in reference.items())
              if x and c in F and c in R]
    fm = sum(f for f, _ in levels) / len(levels)
    ym = sum(y for _, y in levels) / len(levels)
    betaF = (sum((f - fm) * (y - ym) for f, y in levels)
             / sum((f - fm) ** 2 for f, _ in levels))
    return betaR, betaF, pairs


def deficit_rows(rows, results, reference, pocket, phases):
    """Per family and level: x at 2 ms (phase mean), R, F and the converged
    estimate; a row with the two sensitivities and the estimates' mean and
    spread. reference, pocket: {cells: set base}; phases: the phase
    suffixes ("" the unshifted set). [] without the tables or the runs"""
    inputs = level_inputs(results)
    if inputs is None:
        return []
    R, pocketR, F, Rinf, (Finf, FinfUncertainty) = inputs
    betaR, betaF, pairs = sensitivities(rows, reference, pocket, phases, R, pocketR, F)
    out = []
    for family, bases, resistance in (("reference", reference, R), ("pocket", pocket, pocketR)):
        for cells, base in sorted(bases.items()):
            x, count = level_mean(rows, base, phases,
                                  None if family == "reference" else reference.get(cells))
            if x is None or cells not in F or cells not in resistance:
                continue
            estimate = (x * (Rinf / resistance[cells]) ** betaR * (Finf / F[cells]) ** betaF)
            out.append({"family": family, "cells": cells, "phases": count,
                        "dx_2ms_um": round(x, 5), "R_N": resistance[cells], "F_N": F[cells],
                        "converged_2ms_um": round(estimate, 5)})
    estimates = [r["converged_2ms_um"] for r in out if r["phases"] > 1]
    mean = sum(estimates) / len(estimates)
    out.append({"family": "model", "cells": "", "phases": len(pairs), "dx_2ms_um": "",
                "R_N": Rinf, "F_N": Finf, "converged_2ms_um": round(mean, 5),
                "betaR": round(betaR, 4),
                "betaR_std": round(math.sqrt(sum((b - betaR) ** 2 for _, b in pairs)
                                             / max(len(pairs) - 1, 1)), 4),
                "betaF": round(betaF, 4),
                "spread_2ms_um": round(max(estimates) - min(estimates), 5),
                # half the levels' range and what F_inf's uncertainty moves the estimate by
                "uncertainty_2ms_um": round(0.5 * (max(estimates) - min(estimates))
                                            + abs(betaF) * FinfUncertainty / Finf * mean, 5)})
    return out
