#!/usr/bin/env python3
"""The hydrodynamic force on the two fines held at rest in their pockets, over
resolution and sub-cell grid phase: is the detachment's grid-phase scatter
already in the force that starts it?

Usage: convergence/pocketForce [-cells "8 12 16"] [-phases "phase0 ... phase7"]
                               [-tau "1 0.6 ..."] [-collision trt|trtNT1|trtSP] [-end T]
                               [-analyse-only]

Each (resolution, phase) builds the attractive case with ../Allrun and the
settings of the convergence study's set lbm-trt-corrected-N[-phaseK] (TRT,
Noble & Torczynski's weighting, the corrected lubrication, the grid shift of
the phase; phase0 the unshifted set; phases 4-7 the reference family's
lbm-trt-corrected-N-tangential0.15-phaseK, the same held state), holds both
fines in place (lockTranslation; rotation is locked in the case) and runs
lbmDem until the channel flow is steady (default 3e-4 s: 7 times the slowest
viscous mode's H^2 / (pi^2 nu) = 4e-5 s). -tau runs the study's tau sets
(lbm-trt-corrected-8-tau0.6[-phaseK], ...) instead, -collision trtNT1 its sets
with Noble and Torczynski's tau-1 permeability held
(lbm-trtNT1-corrected-8-tau0.6, ...), -collision trtSP the study's sets with
the partial cells' superposition operator (../Allrun -solid-collision) in
place of the bounce-back of the non-equilibrium part
(lbm-trtSP-corrected-8-tangential0.15[-phaseK]). The fines' hydrodynamic force at the
end, its change over the last tenth of the run (how steady it is), and the
force along the flow on the bed spheres each fine touches and on its pocket
(the fine with them) go to
    results/pocketForce.csv          per collision, tau, resolution, phase and
                                     fine (the committed rows of runs not
                                     made this time are kept)
    results/pocketForceSummary.csv   per fine, component and resolution at
                                     tau 1 (trt): the phase mean, standard deviation
                                     and count; the Richardson value of the
                                     phase means at 8, 12 and 16 cells with its
                                     uncertainty (the GCI plus the 16-cell phase
                                     noise), and what it predicts at a finer
                                     level (-cells 20)
    results/pocketForceTau.csv       per collision and tau other than trt's 1,
                                     resolution and component: the held force
                                     against trt's at tau 1 at the same grid
                                     phase (mean and standard deviation over
                                     the phases both have)
    results/pocketForce.png
Run folders: results/pocketForce/<cells>[-tau<T>][-trtNT1|-trtSP]-<phase>/ (not
committed).
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

import detachmentConvergence as study

HERE = study.HERE
RESULTS = study.RESULTS
RUNS = os.path.join(RESULTS, "pocketForce")
PHASES = ("phase0",) + tuple(study.ALL_PHASES)
FINE_IDS = {21: "upstream", 22: "downstream"}
COMPONENTS = ("fhx_N", "fhy_N")
# The force along the flow on the bed spheres a fine touches, and on the
# pocket (the fine with them): where the fine's drag goes as the grid phase
# changes
POCKET_COMPONENTS = ("fhx_touching_N", "fhx_pocket_N")
# The resolutions of the Richardson value; a finer one is compared with it
RICHARDSON_CELLS = (8, 12, 16)
# A bed sphere touches a fine when their surfaces are this close (relative to
# the fine's radius; the case's gap is 20 nm, 1e-2 of it)
TOUCHING_GAP = 0.05


def study_set(cells, phase, tau=1.0, collision="trt"):
    """The convergence study's set of this resolution, grid phase (phase0 its
    unshifted set), tau and collision: phases 4-7, and every phase of a
    collision whose family has only the calibrated tangential cut-off, from
    the -tangential0.15 sets (the tangential cut-off, all the two families
    differ in, acts on a moving fine only)"""
    base = f"lbm-{collision}-corrected-{cells}" + ("" if tau == 1.0 else f"-tau{tau:g}")
    if phase in study.MORE_PHASES or base not in study.SETS:
        base += "-tangential0.15"
    return base if phase == "phase0" else f"{base}-{phase}"


def run_folder(cells, phase, tau=1.0, collision="trt"):
    name = str(cells) + ("" if tau == 1.0 else f"-tau{tau:g}") \
        + ("" if collision == "trt" else f"-{collision}") + f"-{phase}"
    return os.path.join(RUNS, name)


def build_case(name, folder):
    """The case and its scene.json by ../Allrun with the study set name's
    settings, with a run of one microsecond (the case is what is wanted, not
    the run); a case already built in folder is kept"""
    built = os.path.join(folder, "build", "attractive", "case", "scene.json")
    if os.path.exists(built):
        return built
    args = study.allrun_args(name, "attractive", 1e-6, os.path.join(folder, "build"))
    subprocess.run(args, cwd=study.TUTORIAL, check=True, stdout=subprocess.DEVNULL)
    return os.path.join(folder, "build", "attractive", "case", "scene.json")


def held_scene(path, end):
    """The case's scene with the free fines held in place, run to end"""
    with open(path) as f:
        scene = json.load(f)
    for p in scene["particles"]:
        if not p.get("fixed"):
            p["lockTranslation"] = True
    scene["time"]["end"] = end
    scene["output"] = {**scene["output"], "directory": "held", "interval": end / 20}
    return scene


def run_held(cells, phase, tau, collision, end):
    folder = run_folder(cells, phase, tau, collision)
    name = os.path.basename(folder)
    result = os.path.join(folder, "held", "particles.csv")
    if os.path.exists(result):
        print(f"{name}: kept (results exist)")
        return folder
    os.makedirs(folder, exist_ok=True)
    scene = held_scene(build_case(study_set(cells, phase, tau, collision), folder), end)
    with open(os.path.join(folder, "scene.json"), "w") as f:
        json.dump(scene, f, indent=1)
    print(f"{name}: lbmDem to {end:g} s", flush=True)
    with open(os.path.join(folder, "log.lbmDem"), "w") as log:
        subprocess.run(["lbmDem", "scene.json"], cwd=folder, check=True, stdout=log,
                       stderr=subprocess.STDOUT)
    return folder


def surface_gaps(scene, fine_id, lift=0.0):
    """The surface gap from the fine, raised by lift, to each fixed sphere
    (nearest periodic image along the periodic axes), by id"""
    box = scene["box"]
    length = [h - lo for h, lo in zip(box["hi"], box["lo"])]
    fine = next(p for p in scene["particles"] if p["id"] == fine_id)
    centre = [fine["position"][0], fine["position"][1] + lift, fine["position"][2]]
    out = {}
    for p in scene["particles"]:
        if not p.get("fixed"):
            continue
        d = [a - b for a, b in zip(p["position"], centre)]
        for k, kind in enumerate(box["boundaries"]):
            if kind == "periodic":
                d[k] -= length[k] * round(d[k] / length[k])
        out[p["id"]] = math.sqrt(sum(c * c for c in d)) - p["radius"] - fine["radius"]
    return out


def touching(scene, fine_id):
    """The ids of the fixed spheres within TOUCHING_GAP of the fine"""
    radius = next(p["radius"] for p in scene["particles"] if p["id"] == fine_id)
    return [pid for pid, gap in surface_gaps(scene, fine_id).items()
            if gap < TOUCHING_GAP * radius]


def forces(folder):
    """Per fine: the force components at the last output and their largest
    relative change over the last tenth of the run; the force along the flow
    on the bed spheres it touches, and on the pocket (the fine and those)"""
    with open(os.path.join(folder, "scene.json")) as f:
        scene = json.load(f)
    touches = {pid: touching(scene, pid) for pid in FINE_IDS}
    wanted = set(FINE_IDS).union(*touches.values())
    with open(os.path.join(folder, "held", "particles.csv")) as f:
        rows = [r for r in csv.DictReader(f) if int(r["id"]) in wanted]
    times = sorted({float(r["time_s"]) for r in rows})
    last, before = times[-1], [t for t in times if t <= 0.9 * times[-1]][-1]
    final = {int(r["id"]): r for r in rows if float(r["time_s"]) == last}
    out = {}
    for pid, fine in FINE_IDS.items():
        at = {float(r["time_s"]): r for r in rows if int(r["id"]) == pid}
        end, earlier = at[last], at[before]
        change = max(abs(float(end[c]) - float(earlier[c])) for c in COMPONENTS) / \
            math.hypot(*(float(end[c]) for c in COMPONENTS))
        bed = sum(float(final[b]["fhx_N"]) for b in touches[pid])
        out[fine] = {**{c: float(end[c]) for c in COMPONENTS}, "lastChange": change,
                     "touching": len(touches[pid]), "fhx_touching_N": bed,
                     "fhx_pocket_N": float(end["fhx_N"]) + bed}
    return out


def summary_rows(rows, cells_list):
    """Per fine, component and resolution: the phase mean, standard deviation
    and count; the Richardson value of the means at 8, 12 and 16 cells per
    diameter (study.richardson) with its uncertainty, the GCI plus the 16-cell
    grid-phase noise (in the extrapolated row's std_N); at a finer level, the
    value that fit predicts there (predicted_N)"""
    out = []
    for fine in FINE_IDS.values():
        for comp in COMPONENTS + POCKET_COMPONENTS:
            if not any(r.get(comp) is not None for r in rows):
                continue
            level = {}
            for cells in cells_list:
                values = [r[comp] for r in rows if r["cells"] == cells and r["fine"] == fine
                          and r.get(comp) is not None]
                level[cells] = (*(study.mean_std(values) if values else (float("nan"), None)),
                                len(values))
            family = [level.get(c) for c in RICHARDSON_CELLS]
            fit = None
            if all(f is not None and f[0] == f[0] for f in family):
                fit = study.richardson(*(f[0] for f in family))
            for cells, (m, std, count) in level.items():
                std = float("nan") if std is None else std
                row = {"fine": fine, "component": comp, "cells": cells, "phases": count,
                       "mean_N": m, "std_N": std, "relStd": abs(std / m) if m else float("nan")}
                if fit and fit[0] is not None and cells not in RICHARDSON_CELLS and count:
                    row["predicted_N"] = study.richardson_curve(fit[1], family[-1][0], fit[0],
                                                                cells)
                out.append(row)
            if fit:
                p, value, gci = fit
                uncertainty = gci + study.finest_noise([f[1] for f in family],
                                                       [f[2] for f in family])
                out.append({"fine": fine, "component": comp, "cells": "extrapolated",
                            "phases": None, "mean_N": value, "std_N": uncertainty,
                            "relStd": abs(uncertainty / value), "order": p})
    return out


def mirror_of(cells, phase, tau=1.0, collision="trt"):
    """The phase whose run is this one's mirrored in z about the fines' plane
    (study.mirror_image: the same force on each fine), None if none"""
    image = study.mirror_image(study_set(cells, phase, tau, collision))
    return image and image.rsplit("-", 1)[1]


def with_mirror_images(rows):
    """rows and, for a (collision, tau, resolution) run at the eight phases
    (phase 6 or 7 among them), the rows of each phase not run whose mirror
    image ran (mirror_of), marked mirrorOf"""
    have = {(r["collision"], r["tau"], r["cells"], r["phase"]): r for r in rows
            if r["fine"] == "upstream"}
    eight = {key[:3] for key in have if key[3] in ("phase6", "phase7")}
    out = list(rows)
    for collision, tau, cells in sorted(eight):
        for phase in PHASES:
            image = mirror_of(cells, phase, tau, collision)
            if image and (collision, tau, cells, phase) not in have \
                    and (collision, tau, cells, image) in have:
                out += [{**r, "phase": phase, "mirrorOf": image} for r in rows
                        if (r["collision"], r["tau"], r["cells"], r["phase"])
                        == (collision, tau, cells, image) and not r.get("mirrorOf")]
    return out


def plot(rows, path):
    """The upstream fine's drag and lift by resolution and phase, and its drag
    and its pocket's against their phase means"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    upstream = [r for r in rows if r["fine"] == "upstream"]
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for ax, comp in zip(axes, COMPONENTS):
        for phase, marker in zip(PHASES, "osd^v<>p"):
            pts = [(r["cells"], r[comp]) for r in upstream if r["phase"] == phase]
            ax.plot([p[0] for p in pts], [p[1] * 1e12 for p in pts], marker, ls="none",
                    label=phase, alpha=0.8)
        ax.set_xlabel("cells per diameter")
        ax.set_ylabel(f"{comp[:3].replace('fh', 'F_')} on the upstream fine at rest [pN]",
                      fontsize=8)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    ax = axes[2]
    for comp, shift, fill, label in (("fhx_N", -0.3, "full", "the fine"),
                                     ("fhx_pocket_N", 0.3, "none",
                                      "the fine and the bed spheres it touches")):
        for cells in sorted({r["cells"] for r in upstream if r.get(comp) is not None}):
            values = [r[comp] for r in upstream if r["cells"] == cells and r.get(comp) is not None]
            mean = sum(values) / len(values)
            ax.plot([cells + shift] * len(values), [100 * (v / mean - 1) for v in values], "o",
                    fillstyle=fill, color="C0" if fill == "full" else "C3", alpha=0.7,
                    label=label if cells == 8 else None)
    ax.set_xlabel("cells per diameter")
    ax.set_ylabel("F_x against its phase mean [%]", fontsize=8)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.suptitle("The fines held in their pockets: hydrodynamic force by resolution and grid "
                 "phase (TRT, tau 1); the phase moves drag between the fine and the bed",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def write(path, rows):
    keys = []
    for r in rows:
        keys += [k for k in r if k not in keys]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})


def committed_rows(path):
    """The committed table's rows, typed as main builds them (tau 1 where
    the table predates the tau column)"""
    if not os.path.exists(path):
        return []
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [{"collision": r.get("collision") or "trt", "tau": float(r.get("tau") or 1.0),
             "cells": int(r["cells"]), "phase": r["phase"],
             "fine": r["fine"], **{c: float(r[c]) for c in COMPONENTS + ("lastChange",)},
             **({"touching": int(r["touching"]),
                 **{c: float(r[c]) for c in POCKET_COMPONENTS}} if r.get("touching") else {}),
             **({"mirrorOf": r["mirrorOf"]} if r.get("mirrorOf") else {})}
            for r in rows]


def tau_rows(rows):
    """Per collision and tau other than trt's 1, resolution, fine and component: the
    held force relative to trt's at tau 1 at the same grid phase, mean and
    sample standard deviation over the phases both have"""
    def force(collision, tau, cells, phase, fine, comp):
        return next((r[comp] for r in rows if (r["collision"], r["tau"], r["cells"], r["phase"],
                                                r["fine"]) == (collision, tau, cells, phase, fine)),
                    None)
    out = []
    for collision, tau, cells in sorted({(r["collision"], r["tau"], r["cells"]) for r in rows
                                         if (r["collision"], r["tau"]) != ("trt", 1.0)}):
        for fine in FINE_IDS.values():
            for comp in COMPONENTS:
                diffs = []
                for phase in PHASES:
                    a = force(collision, tau, cells, phase, fine, comp)
                    b = force("trt", 1.0, cells, phase, fine, comp)
                    if a is not None and b is not None:
                        diffs.append((a - b) / b)
                if diffs:
                    m, std = study.mean_std(diffs)
                    out.append({"collision": collision, "tau": tau, "cells": cells,
                                "fine": fine, "component": comp,
                                "phases": len(diffs), "difference": m,
                                "std_difference": float("nan") if std is None else std})
    return out


def arguments():
    parser = argparse.ArgumentParser(prog="convergence/pocketForce",
                                     description=__doc__.split("\n")[0])
    parser.add_argument("-cells", default="8 12 16")
    parser.add_argument("-phases", default="",
                        help="default: every phase the study has a set for")
    parser.add_argument("-tau", default="1")
    parser.add_argument("-collision", default="trt", choices=["trt", "trtNT1", "trtSP"])
    parser.add_argument("-end", type=float, default=3e-4)
    parser.add_argument("-analyse-only", action="store_true")
    args = parser.parse_args()
    try:
        args.tau = [float(t) for t in args.tau.split()]
        args.cells = [int(c) for c in args.cells.split()]
    except ValueError as e:
        sys.exit(f"convergence/pocketForce: -tau, -cells: expected numbers ({e})")
    for tau in args.tau:
        for cells in args.cells:
            if study_set(cells, "phase0", tau, args.collision) not in study.SETS:
                sys.exit(f"convergence/pocketForce: -cells, -tau, -collision: no study set at "
                         f"{cells} cells per diameter, tau {tau:g}, {args.collision} (expected "
                         "trt at 8, 12, 16 or 20 at tau 1, 8 at tau 0.6 or 1.5; trtNT1 at 8, "
                         "tau 0.6 or 1.5)")
    for phase in args.phases.split():
        if phase not in PHASES:
            sys.exit(f"convergence/pocketForce: -phases: unknown phase '{phase}' "
                     f"(expected {', '.join(PHASES)})")
        for tau in args.tau:
            for cells in args.cells:
                if study_set(cells, phase, tau, args.collision) not in study.SETS:
                    sys.exit(f"convergence/pocketForce: -phases: no study set for {phase} at "
                             f"{cells} cells per diameter, tau {tau:g}, {args.collision} "
                             "(phases 4-7 exist for trt at tau 1 only)")
    return args


def phases_of(args, cells, tau):
    """The phases to run at this resolution and tau: -phases, or every phase
    the study has a set for"""
    if args.phases:
        return args.phases.split()
    return [ph for ph in PHASES if study_set(cells, ph, tau, args.collision) in study.SETS]


def main():
    args = arguments()
    table = os.path.join(RESULTS, "pocketForce.csv")
    rows = []
    for tau in args.tau:
        for cells in args.cells:
            for phase in phases_of(args, cells, tau):
                folder = run_folder(cells, phase, tau, args.collision)
                if not args.analyse_only:
                    run_held(cells, phase, tau, args.collision, args.end)
                if not os.path.exists(os.path.join(folder, "held", "particles.csv")):
                    continue
                for fine, f in forces(folder).items():
                    rows.append({"collision": args.collision, "tau": tau, "cells": cells,
                                 "phase": phase, "fine": fine, **f})

    def run_key(r):
        return r["collision"], r["tau"], r["cells"], r["phase"]
    made = {run_key(r) for r in rows}
    rows += [r for r in committed_rows(table) if run_key(r) not in made and not r.get("mirrorOf")]
    rows = with_mirror_images(rows)
    if not rows:
        sys.exit(f"convergence/pocketForce: no results under {RUNS} and no {table}")
    rows.sort(key=lambda r: (r["collision"] != "trt", r["collision"], r["tau"] != 1.0, r["tau"],
                             r["cells"], r["phase"], list(FINE_IDS.values()).index(r["fine"])))
    write(table, rows)
    at_tau1 = [r for r in rows if r["tau"] == 1.0 and r["collision"] == "trt"]
    summary = summary_rows(at_tau1, sorted({r["cells"] for r in at_tau1}))
    write(os.path.join(RESULTS, "pocketForceSummary.csv"), summary)
    taus = tau_rows(rows)
    if taus:
        write(os.path.join(RESULTS, "pocketForceTau.csv"), taus)
    plot(at_tau1, os.path.join(RESULTS, "pocketForce.png"))
    for r in summary:
        print(f"{r['fine']:10s} {r['component']} {r['cells']}: {r['mean_N']:.4g} N, "
              f"std {r['std_N']:.3g} ({100 * r['relStd']:.1f}%), {r['phases']} phases")
    for r in taus:
        print(f"{r['collision']} tau {r['tau']:g} against trt 1, {r['cells']} cells, "
              f"{r['fine']:10s} {r['component']}: "
              f"{100 * r['difference']:+.2f}% (std {100 * r['std_difference']:.2f}%, "
              f"{r['phases']} phases)")


if __name__ == "__main__":
    main()
