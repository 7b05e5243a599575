#!/usr/bin/env python3
"""The resistance of the detachment's fines to lifting off their pockets, over
resolution and sub-cell grid phase: how fast the near-contact resistance of a
fine among four bed spheres converges, where the single-contact tests
(benchmarks/nearContact) cannot say.

Usage: convergence/liftOff [-cells "8 12 16"] [-phases "phase0 ..."]
                           [-family reference|widened|superposition|
                                    superpositionCalibrated|pocket] [-speed V] [-end T]
                           [-analyse-only]

Each (resolution, phase) builds the attractive case with ../Allrun and the
settings of the convergence study's set of the family (reference: the
reference family lbm-trt-corrected-N-tangential0.15[-phaseK], the case's law;
widened: lbm-trt-corrected-N-widened0.4[-phaseK], the widened-gap normal form
that meets the single-contact goals; superposition:
lbm-trtSP-corrected-N-tangential0.15[-phaseK], the reference family with the
partial cells' superposition operator (../Allrun -solid-collision) in place
of the bounce-back of the non-equilibrium part; superpositionCalibrated:
lbm-trtSP-corrected-N-widened0.45-tangential0.3, the same operator with the
law calibrated for it on the single contacts; pocket:
lbm-trt-corrected-N-pocket17.3[-phaseK], the reference family with the
corrected law's pocket term), switches the channel's body
force off
and tows both fines straight up from rest at their resting gap of 20 nm
(lockTranslation, velocity [0, V, 0], default 1e-3 m/s; rotation is locked in
the case) for 3e-4 s, 300 nm. Each fine touches four bed spheres (its normals
at 53 degrees from the vertical), so lifting opens four gaps at once and draws
fluid into the hollow under it. The fluid's force against the lift, R =
-(fhy + fluby) (the lattice's part and the corrected law's), at lifts of 50,
100, 200 and 300 nm (gaps of 30, 61, 123 and 187 nm: from 0.06 cells at 8
cells per diameter to 0.9 at 20) goes to
    results/liftOff.csv          per family, resolution, phase, fine and lift
                                 (the committed rows of runs not made this
                                 time are kept; the phases 4 and 5 not run
                                 are the mirror images of 2 and 3, mirrorOf)
    results/liftOffSummary.csv   per family, lift and resolution, the upstream
                                 fine: the phase mean, standard deviation and
                                 count of R and its two parts, and the
                                 correlation over the phases of ln R with ln x
                                 at 2 ms of the detachment study's run at the
                                 same phase (convergence.csv); per family and
                                 lift the observed order and Richardson value
                                 of the means at 8, 12 and 16 cells with its
                                 uncertainty (the GCI plus the 16-cell phase
                                 noise), their first-order value from 12 and
                                 16, what the fit predicts at 20 cells, and
                                 the order and Richardson value of 12, 16 and
                                 20; the widened family against the reference
                                 at the same phases
    results/liftOff.png
    results/pocketFit.csv        the pocket term's length fitted so that the
                                 reference family's levels plus what the term
                                 adds (scaled from the pocket family's 8-cell
                                 law part) give one R at every level: per lift
                                 and level the two families' R, per lift the
                                 fit and the levels' spread with and without it
Run folders: results/liftOff/<family>-<cells>-<phase>/ (not committed).
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

import detachmentConvergence as study
import pocketForce

RESULTS = study.RESULTS
RUNS = os.path.join(RESULTS, "liftOff")
FAMILIES = {"reference": "lbm-trt-corrected-{cells}-tangential0.15",
            "widened": "lbm-trt-corrected-{cells}-widened0.4",
            "superposition": "lbm-trtSP-corrected-{cells}-tangential0.15",
            "superpositionCalibrated": "lbm-trtSP-corrected-{cells}-widened0.45-tangential0.3",
            "pocket": "lbm-trt-corrected-{cells}-pocket17.3"}
FINE_IDS = pocketForce.FINE_IDS
LIFTS = (5e-8, 1e-7, 2e-7, 3e-7)
RICHARDSON_CELLS = pocketForce.RICHARDSON_CELLS
PARTS = ("R_N", "lattice_N", "law_N")


def set_name(family, cells, phase):
    base = FAMILIES[family].format(cells=cells)
    return base if phase == "phase0" else f"{base}-{phase}"


def run_folder(family, cells, phase):
    return os.path.join(RUNS, f"{family}-{cells}-{phase}")


def towed_scene(path, speed, end):
    """The case's scene without the channel's body force, the free fines
    towed straight up at speed from where they rest, run to end"""
    with open(path) as f:
        scene = json.load(f)
    scene["fluid"]["bodyForce"] = [0.0, 0.0, 0.0]
    for p in scene["particles"]:
        if not p.get("fixed"):
            p["lockTranslation"] = True
            p["velocity"] = [0.0, speed, 0.0]
    scene["time"]["end"] = end
    scene["output"] = {**scene["output"], "directory": "towed", "interval": end / 30}
    return scene


def run_towed(family, cells, phase, speed, end):
    folder = run_folder(family, cells, phase)
    name = os.path.basename(folder)
    if os.path.exists(os.path.join(folder, "towed", "particles.csv")):
        print(f"{name}: kept (results exist)")
        return
    os.makedirs(folder, exist_ok=True)
    built = pocketForce.build_case(set_name(family, cells, phase), folder)
    with open(os.path.join(folder, "scene.json"), "w") as f:
        json.dump(towed_scene(built, speed, end), f, indent=1)
    print(f"{name}: lbmDem to {end:g} s", flush=True)
    with open(os.path.join(folder, "log.lbmDem"), "w") as log:
        subprocess.run(["lbmDem", "scene.json"], cwd=folder, check=True, stdout=log,
                       stderr=subprocess.STDOUT)


def interpolate(xs, ys, x):
    """ys at x, linear between the two samples around it (None outside; the
    ends stretched by a part in 1e6, the round-off of a position)"""
    slack = 1e-6 * (xs[-1] - xs[0])
    for k in range(1, len(xs)):
        if xs[k - 1] - slack <= x <= xs[k] + slack:
            w = (x - xs[k - 1]) / (xs[k] - xs[k - 1])
            return ys[k - 1] + w * (ys[k] - ys[k - 1])
    return None


def resistances(folder):
    """Per fine and lift: R and its lattice and law parts against the lift,
    and the smallest surface gap to the bed spheres it touched at rest"""
    with open(os.path.join(folder, "scene.json")) as f:
        scene = json.load(f)
    with open(os.path.join(folder, "towed", "particles.csv")) as f:
        rows = list(csv.DictReader(f))
    out = {}
    for pid, fine in FINE_IDS.items():
        mine = [r for r in rows if int(r["id"]) == pid]
        start = float(mine[0]["y_m"])
        lift = [float(r["y_m"]) - start for r in mine]
        lattice = [-float(r["fhy_N"]) for r in mine]
        law = [-float(r["fluby_N"]) for r in mine]
        touches = pocketForce.touching(scene, pid)
        out[fine] = []
        for h in LIFTS:
            parts = [interpolate(lift, series, h) for series in (lattice, law)]
            if parts[0] is None:
                continue
            gaps = pocketForce.surface_gaps(scene, pid, h)
            out[fine].append({"lift_m": h, "gap_m": min(gaps[b] for b in touches),
                              "R_N": parts[0] + parts[1], "lattice_N": parts[0],
                              "law_N": parts[1]})
    return out


def with_mirror_images(rows):
    """rows and, for each phase of the family's sets not run whose mirror
    image in z ran (study.mirror_image), the image's rows marked mirrorOf"""
    have = {(r["family"], r["cells"], r["phase"]) for r in rows}
    out = list(rows)
    for family, cells in sorted({key[:2] for key in have}):
        for phase in pocketForce.PHASES:
            name = set_name(family, cells, phase)
            image = name in study.SETS and study.mirror_image(name)
            image = image and image.rsplit("-", 1)[1]
            if image and (family, cells, phase) not in have and (family, cells, image) in have:
                out += [{**r, "phase": phase, "mirrorOf": image} for r in rows
                        if (r["family"], r["cells"], r["phase"]) == (family, cells, image)]
    return out


def level_stats(rows, family, lift, cells, part):
    values = [r[part] for r in rows if (r["family"], r["lift_m"], r["cells"], r["fine"])
              == (family, lift, cells, "upstream")]
    if not values:
        return None
    m, std = study.mean_std(values)
    return m, (float("nan") if std is None else std), len(values)


def against_reference(rows, family, lift, cells):
    """The upstream fine's R against the reference family's at the same grid
    phases: the mean and standard deviation of the relative difference"""
    def by_phase(fam):
        return {r["phase"]: r["R_N"] for r in rows if (r["family"], r["lift_m"], r["cells"],
                                                       r["fine"]) == (fam, lift, cells, "upstream")}
    mine, theirs = by_phase(family), by_phase("reference")
    diffs = [mine[ph] / theirs[ph] - 1.0 for ph in mine if ph in theirs]
    if not diffs:
        return {}
    m, std = study.mean_std(diffs)
    return {"vsReference": m, "std_vsReference": float("nan") if std is None else std}


def displacement_at_end():
    """The upstream fine's x at 2 ms in the detachment study by set
    (convergence.csv), {} without it"""
    path = os.path.join(RESULTS, "convergence.csv")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        return {r["set"]: float(r["dx_2ms_um"]) for r in csv.DictReader(f)
                if r["run"] == "attractive" and r["fine"] == "upstream" and r["dx_2ms_um"]}


def correlation_with_displacement(rows, family, lift, cells, displacement):
    """The correlation over the distinct grid phases of ln R with ln x at 2 ms
    of the detachment run at the same phase; None with fewer than three"""
    pairs = [(math.log(r["R_N"]), math.log(displacement[set_name(family, cells, r["phase"])]))
             for r in rows if (r["family"], r["lift_m"], r["cells"], r["fine"])
             == (family, lift, cells, "upstream") and not r.get("mirrorOf")
             and set_name(family, cells, r["phase"]) in displacement]
    if len(pairs) < 3:
        return None
    ma, mb = (sum(p[k] for p in pairs) / len(pairs) for k in (0, 1))
    sab = sum((a - ma) * (b - mb) for a, b in pairs)
    saa, sbb = (sum((p[k] - m) ** 2 for p in pairs) for k, m in ((0, ma), (1, mb)))
    return sab / math.sqrt(saa * sbb)


def summary_rows(rows):
    """Per family, lift and resolution the upstream fine's phase mean,
    standard deviation and count of R and its parts; per family and lift the
    Richardson value of R's means at 8, 12 and 16 cells (its uncertainty the
    GCI plus the 16-cell phase noise), their first-order value and the fit's
    prediction at each other level"""
    out = []
    displacement = displacement_at_end()
    for family in sorted({r["family"] for r in rows}, key=lambda f: (f != "reference", f)):
        levels = sorted({r["cells"] for r in rows if r["family"] == family})
        for lift in LIFTS:
            stats = {c: {part: level_stats(rows, family, lift, c, part) for part in PARTS}
                     for c in levels}
            family_means = [stats.get(c, {}).get("R_N") for c in RICHARDSON_CELLS]
            fit = None
            if all(family_means):
                fit = study.richardson(*(f[0] for f in family_means))
            for cells in levels:
                if stats[cells]["R_N"] is None:
                    continue
                row = {"family": family, "lift_m": lift, "cells": cells,
                       "phases": stats[cells]["R_N"][2]}
                for part in PARTS:
                    m, std, _ = stats[cells][part]
                    row[part] = m
                    row["std_" + part] = std
                if family != "reference":
                    row.update(against_reference(rows, family, lift, cells))
                correlation = correlation_with_displacement(rows, family, lift, cells,
                                                            displacement)
                if correlation is not None:
                    row["corr_lnR_lnx2ms"] = correlation
                if fit and fit[0] is not None and cells not in RICHARDSON_CELLS:
                    row["predicted_R_N"] = study.richardson_curve(fit[1], family_means[-1][0],
                                                                  fit[0], cells)
                out.append(row)
            if fit:
                p, value, gci = fit
                noise = study.finest_noise([f[1] for f in family_means],
                                           [f[2] for f in family_means])
                row = {"family": family, "lift_m": lift, "cells": "extrapolated",
                       "R_N": value, "std_R_N": gci + noise, "order": p,
                       "firstOrder_R_N": study.first_order_limit(
                           [f[0] for f in family_means[1:]], RICHARDSON_CELLS[1:])[0]}
                finer = stats.get(20, {}).get("R_N")
                if finer:
                    q, limit, _ = study.richardson(family_means[1][0], family_means[2][0],
                                                   finer[0], cells=(12, 16, 20))
                    row.update({"order_12_16_20": q, "R_12_16_20_N": limit})
                out.append(row)
    return out


# The case's fines (case/system/placeParticlesDict): the pocket term's eps = h / a,
# the cell their diameter over the cells per diameter
FINE_RADIUS = 2e-6


def pocket_shape(gap, cells):
    """The pocket term's gap function per unit length (l/a) at this gap and
    resolution, times the cell over the 8-cell one's (src/colloid/lubrication.h):
    what the term adds at each level, relative to 8 cells per diameter"""
    cell = 2.0 * FINE_RADIUS / cells
    eps, eps_r = gap / FINE_RADIUS, study.POCKET_RANGE * cell / FINE_RADIUS
    return (8.0 / cells) * max(eps ** -0.5 - eps_r ** -0.5, 0.0)


def pocket_fit(rows, summary):
    """The pocket term's length fitted so that the reference family's phase
    means plus what the term adds make the resistance the same at every
    level: per level and lift, the reference's R, the pocket family's
    predicted R (the term's part scaled from the pocket family's measured
    law part at 8 cells) and, where run, its measured R; per lift the
    fitted length and the levels' spread. None without the 8-cell pocket run"""
    by = {(r["family"], r["cells"], r["lift_m"]): r for r in summary}
    if any(("pocket", 8, lift) not in by for lift in LIFTS):
        return None
    levels = sorted(c for c in {r["cells"] for r in summary if r["family"] == "reference"}
                    if c != "extrapolated")
    gaps = {lift: study.mean_std([r["gap_m"] for r in rows if (r["family"], r["cells"],
                                                                r["lift_m"]) ==
                                  ("reference", 8, lift)])[0] for lift in LIFTS}
    length = study.POCKET_LENGTH
    # The term's part at 8 cells per unit length: the pocket family's law part less the reference's
    unit = {lift: (by[("pocket", 8, lift)]["law_N"] - by[("reference", 8, lift)]["law_N"])
            / length / pocket_shape(gaps[lift], 8) for lift in LIFTS}
    added = {lift: [unit[lift] * pocket_shape(gaps[lift], c) for c in levels] for lift in LIFTS}
    reference = {lift: [by[("reference", c, lift)]["R_N"] for c in levels] for lift in LIFTS}
    # least squares: the length whose additions leave the least spread over the levels
    num = den = 0.0
    for lift in LIFTS:
        am, rm = (study.mean_std(v)[0] for v in (added[lift], reference[lift]))
        num += sum((x - am) * (y - rm) for x, y in zip(added[lift], reference[lift]))
        den += sum((x - am) ** 2 for x in added[lift])
    out = []
    for lift in LIFTS:
        predicted = [r + length * a for r, a in zip(reference[lift], added[lift])]
        for c, ref, value in zip(levels, reference[lift], predicted):
            measured = by.get(("pocket", c, lift))
            out.append({"lift_m": lift, "gap_m": gaps[lift], "cells": c,
                        "reference_R_N": ref, "pocket_R_N": value,
                        "measured_R_N": measured["R_N"] if measured else None})
        (refMean, refStd), (mean, std) = study.mean_std(reference[lift]), study.mean_std(predicted)
        out.append({"lift_m": lift, "gap_m": gaps[lift], "cells": "levels",
                    "reference_R_N": refMean, "pocket_R_N": mean,
                    "referenceSpread": refStd / refMean, "pocketSpread": std / mean,
                    "fittedDeficit": -num / den, "deficit": length})
    return out


def plot(rows, summary, path):
    """R of the upstream fine by resolution and phase at each lift, and each
    level's phase mean against the reference family's extrapolated value"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.2))
    styles = {"reference": ("o", 0.0, "full"), "widened": ("s", 0.3, "none"),
              "superposition": ("^", -0.3, "none"),
              "superpositionCalibrated": ("v", -0.15, "none"), "pocket": ("D", 0.15, "none")}
    for family, (marker, shift, fill) in styles.items():
        for k, lift in enumerate(LIFTS):
            pts = [(r["cells"], r["R_N"]) for r in rows if (r["family"], r["lift_m"], r["fine"])
                   == (family, lift, "upstream")]
            if not pts:
                continue
            axes[0].plot([p[0] + shift for p in pts], [p[1] * 1e12 for p in pts], marker,
                         color=f"C{k}", alpha=0.6, fillstyle=fill,
                         label=f"{family}, lift {lift * 1e9:g} nm")
            limit = next((r["R_N"] for r in summary if (r["family"], r["lift_m"], r["cells"])
                          == ("reference", lift, "extrapolated")), None)
            if limit is None:
                continue
            levels = [r for r in summary if (r["family"], r["lift_m"]) == (family, lift)
                      and r["cells"] != "extrapolated"]
            axes[1].plot([1.0 / r["cells"] for r in levels],
                         [100 * (r["R_N"] / limit - 1) for r in levels], marker + "-",
                         color=f"C{k}", fillstyle=fill, label=f"{family}, lift {lift * 1e9:g} nm")
    axes[0].set_xlabel("cells per diameter")
    axes[0].set_ylabel("R, resistance to the lift [pN] (tow 1 mm/s)")
    axes[1].set_xlabel("1 / cells per diameter")
    axes[1].set_ylabel("phase mean against the reference's Richardson value [%]")
    axes[1].set_xlim(left=0)
    for ax in axes:
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    axes[1].legend(fontsize=6)
    fig.suptitle("The fines lifted off their pockets (TRT, tau 1): the grid phase scatters "
                 "the resistance of the sub-cell gaps, not of the one-cell gap", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def order_text(p):
    """An observed order, or what its absence means (study.observed_order)"""
    return "none (not in 0.05-10: the finest and the levels' range)" if p is None else f"{p:.2f}"


def committed_rows(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [{**r, "cells": int(r["cells"]), "lift_m": float(r["lift_m"]),
                 **{k: float(r[k]) for k in ("gap_m",) + PARTS}}
                for r in csv.DictReader(f) if not r.get("mirrorOf")]


def arguments():
    parser = argparse.ArgumentParser(prog="convergence/liftOff",
                                     description=__doc__.split("\n")[0])
    parser.add_argument("-cells", default="8 12 16")
    parser.add_argument("-phases", default="",
                        help="default: every phase the family has a set for, but the mirror "
                             "images of another (phases 4 and 5 those of 2 and 3)")
    parser.add_argument("-family", default="reference", choices=sorted(FAMILIES))
    parser.add_argument("-speed", type=float, default=1e-3)
    parser.add_argument("-end", type=float, default=3e-4)
    parser.add_argument("-analyse-only", action="store_true")
    args = parser.parse_args()
    try:
        args.cells = [int(c) for c in args.cells.split()]
    except ValueError as e:
        sys.exit(f"convergence/liftOff: -cells: expected whole numbers ({e})")
    if args.speed <= 0 or args.end * args.speed < LIFTS[-1]:
        sys.exit(f"convergence/liftOff: -speed, -end: expected a positive speed that lifts "
                 f"the fines {LIFTS[-1]:g} m by the end (got {args.speed:g} m/s to "
                 f"{args.end:g} s)")
    for cells in args.cells:
        for phase in args.phases.split() or phases_of(args.family, cells):
            if set_name(args.family, cells, phase) not in study.SETS:
                sys.exit(f"convergence/liftOff: -cells, -phases: the study has no set "
                         f"{set_name(args.family, cells, phase)} (expected the reference "
                         "family at 8, 12, 16 or 20 cells per diameter with phases 0-7, "
                         "the widened one at 8 or 12 with phases 0-3, the superposition "
                         "one at 8 with phases 0-7 and at 12 or 16 with phase0, its "
                         "calibrated one at 8, 12 or 16 with phase0)")
    return args


def phases_of(family, cells):
    """The family's phases at this resolution whose runs are not the mirror
    image of an earlier phase's"""
    out = []
    for phase in pocketForce.PHASES:
        name = set_name(family, cells, phase)
        image = study.mirror_image(name)
        if name in study.SETS and not (image and image.rsplit("-", 1)[1] in out):
            out.append(phase)
    return out


def main():
    args = arguments()
    table = os.path.join(RESULTS, "liftOff.csv")
    rows = []
    for cells in args.cells:
        for phase in args.phases.split() or phases_of(args.family, cells):
            folder = run_folder(args.family, cells, phase)
            if not args.analyse_only:
                run_towed(args.family, cells, phase, args.speed, args.end)
            if not os.path.exists(os.path.join(folder, "towed", "particles.csv")):
                continue
            for fine, values in resistances(folder).items():
                rows += [{"family": args.family, "cells": cells, "phase": phase, "fine": fine,
                          **v} for v in values]

    def run_key(r):
        return r["family"], r["cells"], r["phase"]
    made = {run_key(r) for r in rows}
    rows += [r for r in committed_rows(table) if run_key(r) not in made]
    rows = with_mirror_images(rows)
    if not rows:
        sys.exit(f"convergence/liftOff: no results under {RUNS} and no {table}")
    rows.sort(key=lambda r: (list(FAMILIES).index(r["family"]), r["cells"], r["phase"],
                             list(FINE_IDS.values()).index(r["fine"]), r["lift_m"]))
    pocketForce.write(table, rows)
    # The summary from the table as written (six digits), whichever runs are here
    rows = with_mirror_images(committed_rows(table))
    summary = summary_rows(rows)
    pocketForce.write(os.path.join(RESULTS, "liftOffSummary.csv"), summary)
    plot(rows, summary, os.path.join(RESULTS, "liftOff.png"))
    fit = pocket_fit(rows, summary)
    if fit:
        pocketForce.write(os.path.join(RESULTS, "pocketFit.csv"), fit)
        for r in (r for r in fit if r["cells"] == "levels"):
            print(f"pocket term at a {r['gap_m'] * 1e9:.0f} nm gap: the levels spread by "
                  f"{100 * r['referenceSpread']:.1f}% (reference) and "
                  f"{100 * r['pocketSpread']:.1f}% (with {r['deficit']:g} cells; "
                  f"the fit gives {r['fittedDeficit']:.2f})")
    for r in summary:
        extra = ""
        if r["cells"] == "extrapolated":
            extra = (f", order {order_text(r['order'])}, first order "
                     f"{r['firstOrder_R_N'] * 1e12:.1f} pN")
            if "order_12_16_20" in r:
                extra += (f"; 12, 16, 20: order {order_text(r['order_12_16_20'])}, "
                          f"{r['R_12_16_20_N'] * 1e12:.1f} pN")
        elif "predicted_R_N" in r:
            extra = f", predicted {r['predicted_R_N'] * 1e12:.1f} pN"
        if r.get("corr_lnR_lnx2ms") is not None:
            extra += f", correlation of ln R with ln x at 2 ms {r['corr_lnR_lnx2ms']:+.2f}"
        if "vsReference" in r:
            extra += f", {100 * r['vsReference']:+.2f}% against the reference family"
        print(f"{r['family']:9s} lift {r['lift_m'] * 1e9:3g} nm, {r['cells']}: "
              f"R {r['R_N'] * 1e12:.1f} pN (std {r['std_R_N'] * 1e12:.1f}){extra}")


if __name__ == "__main__":
    main()
