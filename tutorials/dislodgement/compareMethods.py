#!/usr/bin/python3
"""The dislodgement scene (paper 4.1) run by both methods from one OpenFOAM case.

The case template openfoam/ is the lattice Boltzmann tutorial's fixed-top-
particle scene (makeScenes.py) as an OpenFOAM case. For each resolution this
script copies it to OUT/d<N>/, sets the cells per diameter (and the pressure
difference), and runs

    blockMesh                                  log.blockMesh
    caseToScene      -> scene.json             log.caseToScene
    lbmDem scene.json   (lattice Boltzmann)    log.lbmDem, lbmDem/particles.csv
    resolvedDemFoam     (finite volume)        log.resolvedDemFoam, particles.csv

(resolvedDemFoam only where the executable is found, and not with --lbm-only).
Before any run it checks that scene.json is the tutorial's own scene
(makeScenes.scene for the same dP, tau and lattice spacing): the same box,
physics, particles and fluid, value for value, keys the tutorial leaves out at
their documented defaults (src/dem/sceneFormat.md). The top particle has id 0
in both methods (constant/demParticles, as makeScenes.py numbers it).

Drag and lift are the hydrodynamic force on the top particle along the flow
(fhx) and across it, away from the bed (fhy), at the last output (the end
time, steady: the case's endTime is six viscous times of the channel).

Writes OUT/comparison.csv, OUT/comparison.md (drag, lift, their relative
differences, wall time, cells, time steps per method and resolution) and
OUT/comparison.png (the drag and lift histories).

Usage: compareMethods.py [--cells N [N ...]] [--dp PA] [--out FOLDER]
                         [--end SECONDS] [--lbm-only]
  --cells    cells per particle diameter, 8 and/or 16 (default: 8 16)
  --dp       pressure difference over the box length [Pa] (default 1)
  --out      output folder (default results/compare next to this script)
  --end      end time [s] instead of the case's (a short smoke run); the
             outputs then come every end/12
  --lbm-only run the lattice Boltzmann side only
Exit status 1 when a run fails or the scene is not the tutorial's.
"""
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
PROJECT = os.path.dirname(os.path.dirname(HERE))
TEMPLATE = os.path.join(HERE, "openfoam")
TOP_ID = 0

sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(PROJECT, "bin"))
import makeScenes as tutorial  # noqa: E402  (the scene's one definition)
from caseEdit import set_entry  # noqa: E402  (bin/caseEdit.py)
import loggedRun  # noqa: E402  (bin/loggedRun.py)


def foam_environment():
    """The environment of etc/bashrc (OpenFOAM and the project's binaries)."""
    out = subprocess.run(
        ["bash", "-c", '. "$0/etc/bashrc" >/dev/null 2>&1; env -0', PROJECT],
        check=True, stdout=subprocess.PIPE).stdout.decode()
    return dict(item.split("=", 1) for item in out.split("\0") if "=" in item)


def run(app, case, env, args=(), cwd=None):
    """Run an application with its log in the case (log.<app>) and its progress
    lines on the terminal; wall time [s]."""
    start = time.time()
    rc = loggedRun.run([app, *args], os.path.join(case, f"log.{app}"),
                       f"{os.path.basename(case)}: {app}", cwd=cwd or case, env=env)
    wall = time.time() - start
    if rc:
        tail = open(os.path.join(case, f"log.{app}")).read().splitlines()[-15:]
        raise RuntimeError(f"{app} failed (exit {rc}) in {case}:\n  " + "\n  ".join(tail))
    return wall


# Keys of the scene format (src/dem/sceneFormat.md) that caseToScene writes and
# the tutorial's scene leaves to their defaults: key -> default given the scene
DEFAULTS = {
    "forces/damping/translational": lambda s: 0,
    "forces/damping/rotational": lambda s: 0,
    "forces/dlvo/edlModel": lambda s: "zhang",
    "forces/dlvo/relativePermittivity": lambda s: 78.5,
    "forces/dlvo/wallPotential": lambda s: s["forces"]["dlvo"]["particlePotential"],
    "material/tangentialStiffness": lambda s: 2 / 7 * s["material"]["normalStiffness"],
    "lockRotation": lambda s: False,
    "neighbourSkin": lambda s: 0.25 * min(p["radius"] for p in s["particles"]),
    "time/lambda": lambda s: 0.1,
    "time/allowStepAboveBound": lambda s: False,
    "fluid/driveOnParticles": lambda s: True,
    "fluid/solidCollision": lambda s: "bounceBackNonEquilibrium",
    "fluid/maxMach": lambda s: 0.1,
}
# Not physics: what is written where and when
IGNORED = ("description", "output")


def flatten(value, prefix=""):
    if isinstance(value, dict):
        out = {}
        for k, v in value.items():
            out.update(flatten(v, f"{prefix}/{k}" if prefix else k))
        return out
    if isinstance(value, list):
        out = {}
        for i, v in enumerate(value):
            out.update(flatten(v, f"{prefix}/{i}"))
        return out
    return {prefix: value}


def scene_differences(case_scene, reference):
    """Where the case's scene is not the reference scene (empty: the same)."""
    a, b = flatten(case_scene), flatten(reference)
    differences = []
    for key in sorted(set(a) | set(b)):
        if key.split("/")[0] in IGNORED:
            continue
        if key not in b and key in DEFAULTS:
            expected = DEFAULTS[key](reference)
            # a default computed here (2/7 k_n) may differ in the last bit
            same = math.isclose(a[key], expected, rel_tol=1e-15) \
                if isinstance(expected, float) else a[key] == expected
            if not same:
                differences.append(f"{key}: case {a[key]!r}, tutorial default {expected!r}")
        elif a.get(key) != b.get(key):
            differences.append(f"{key}: case {a.get(key, 'absent')!r}, "
                               f"tutorial {b.get(key, 'absent')!r}")
    return differences


def top_series(path):
    """Time, drag and lift of the top particle from a particles.csv."""
    with open(path) as f:
        rows = [r for r in csv.DictReader(f) if int(float(r["id"])) == TOP_ID]
    if not rows:
        raise RuntimeError(f"{path}: no particle with id {TOP_ID}")
    return ([float(r["time_s"]) for r in rows], [float(r["fhx_N"]) for r in rows],
            [float(r["fhy_N"]) for r in rows])


def result(method, cells_per_diameter, series, wall, cells, steps, dt):
    t, drag, lift = series
    change = abs(drag[-1] / drag[-2] - 1) if len(drag) > 1 and drag[-2] else float("nan")
    return {"cellsPerDiameter": cells_per_diameter, "method": method, "time_s": t[-1],
            "drag_N": drag[-1], "lift_N": lift[-1], "dragLastChange": change,
            "cells": cells, "timeSteps": steps, "timeStep_s": dt, "wallTime_s": wall,
            "series": series}


def foam_steps(log_path):
    """Time steps and the last deltaT of a solver log."""
    text = open(log_path).read()
    steps = len(re.findall(r"^Time = ", text, flags=re.M))
    dts = re.findall(r"^deltaT = (\S+)", text, flags=re.M)
    return steps, float(dts[-1]) if dts else float("nan")


def run_resolution(n, dp, out, end, lbm_only, env):
    case = os.path.join(out, f"d{n}")
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(TEMPLATE, case, ignore=shutil.ignore_patterns(
        "polyMesh", "lbmDem", "log.*", "scene.json", "particles.csv", "lagrangian", "uniform",
        "[1-9]*", "0.*"))
    set_entry(os.path.join(case, "system/blockMeshDict"), "cellsPerDiameter", n)
    g = dp / (tutorial.RHO_FLUID * tutorial.LENGTH)  # the tutorial's body force
    set_entry(os.path.join(case, "constant/fvOptions"), "U", f"(({g!r} 0 0) 0)")
    if end is not None:
        set_entry(os.path.join(case, "system/controlDict"), "endTime", repr(end))
        set_entry(os.path.join(case, "system/controlDict"), "writeInterval", repr(end / 12))

    run("blockMesh", case, env)
    run("caseToScene", case, env)
    scene = json.load(open(os.path.join(case, "scene.json")))
    fluid = scene["fluid"]
    # The tutorial's steady end time, unless a short run was asked for
    reference = tutorial.scene(dp, True, fluid["tau"], fluid["spacing"],
                               tutorial.STEADY_TIME if end is None else end,
                               scene["output"]["interval"])
    differences = scene_differences(scene, reference)
    if differences:
        raise RuntimeError(f"{case}/scene.json is not the lbmDem tutorial's scene "
                           f"(makeScenes.scene):\n  " + "\n  ".join(differences))
    print(f"d{n}: scene.json is the tutorial's scene (dP = {dp:g} Pa, tau = {fluid['tau']:g},"
          f" dx = {fluid['spacing']:g} m)", flush=True)

    cells = 1
    for lo, hi in zip(scene["box"]["lo"], scene["box"]["hi"]):
        cells *= round((hi - lo) / fluid["spacing"])
    results = []

    print(f"d{n}: lbmDem ...", flush=True)
    wall = run("lbmDem", case, env, ["scene.json"])
    summary = json.load(open(os.path.join(case, "lbmDem/summary.json")))
    results.append(result("lbmDem", n, top_series(os.path.join(case, "lbmDem/particles.csv")),
                          wall, cells, summary["steps"], summary["timeStep_s"]))

    if lbm_only:
        return results, None
    if not shutil.which("resolvedDemFoam", path=env.get("PATH")):
        return results, "resolvedDemFoam not found (build applications/solvers/resolvedDemFoam)"
    print(f"d{n}: resolvedDemFoam ...", flush=True)
    try:
        wall = run("resolvedDemFoam", case, env)
    except RuntimeError as e:
        return results, str(e)
    steps, dt = foam_steps(os.path.join(case, "log.resolvedDemFoam"))
    results.append(result("resolvedDemFoam", n, top_series(os.path.join(case, "particles.csv")),
                          wall, cells, steps, dt))
    return results, None


def relative(a, b):
    return a / b - 1 if b else float("nan")


def write_outputs(out, dp, results, failures):
    by = {(r["method"], r["cellsPerDiameter"]): r for r in results}
    finest = max((r["cellsPerDiameter"] for r in results if r["method"] == "lbmDem"), default=None)
    for r in results:
        same = by.get(("lbmDem", r["cellsPerDiameter"]))
        fine = by.get(("lbmDem", finest))
        r["dragDiffLbmSameGrid"] = relative(r["drag_N"], same["drag_N"]) if same else float("nan")
        r["liftDiffLbmSameGrid"] = relative(r["lift_N"], same["lift_N"]) if same else float("nan")
        r["dragDiffLbmFinest"] = relative(r["drag_N"], fine["drag_N"]) if fine else float("nan")
        r["liftDiffLbmFinest"] = relative(r["lift_N"], fine["lift_N"]) if fine else float("nan")

    columns = ["cellsPerDiameter", "method", "time_s", "drag_N", "lift_N", "dragLastChange",
               "dragDiffLbmSameGrid", "liftDiffLbmSameGrid", "dragDiffLbmFinest",
               "liftDiffLbmFinest", "cells", "timeSteps", "timeStep_s", "wallTime_s"]
    with open(os.path.join(out, "comparison.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for r in results:
            w.writerow([r[c] for c in columns])

    def pct(x):
        return "" if x != x else f"{100 * x:+.2f}%"

    lines = [
        "# Dislodgement scene (paper 4.1): lbmDem and resolvedDemFoam on one case",
        "",
        f"Fixed top particle (id {TOP_ID}), dP = {dp:g} Pa over 30 um, tau = 0.6 for the lattice;"
        " drag = fhx, lift = fhy of the top particle at the last output. One OpenFOAM case"
        " (`tutorials/dislodgement/openfoam`) per resolution; the lattice runs its scene.json"
        " (caseToScene), checked equal to the tutorial's `makeScenes.py` scene. The lbmDem"
        " tutorial's own value (README, 8 cells per diameter, 1 Pa): drag 1.432e-11 N,"
        " lift 7.7e-17 N.",
        "",
        f"Relative differences against lbmDem on the same grid and against lbmDem at the"
        f" finest grid run ({finest} cells per diameter). 'last change': the drag's relative"
        " change over the last output interval (steadiness).",
        "",
        "| cells per diameter | method | drag [N] | lift [N] | drag vs lbmDem same grid |"
        " lift vs lbmDem same grid | drag vs lbmDem finest | lift vs lbmDem finest |"
        " last change | cells | time steps | time step [s] | wall time [s] |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for r in results:
        lines.append(
            f"| {r['cellsPerDiameter']} | {r['method']} | {r['drag_N']:.5e} | {r['lift_N']:.4e} |"
            f" {pct(r['dragDiffLbmSameGrid'])} | {pct(r['liftDiffLbmSameGrid'])} |"
            f" {pct(r['dragDiffLbmFinest'])} | {pct(r['liftDiffLbmFinest'])} |"
            f" {r['dragLastChange']:.1e} | {r['cells']} | {r['timeSteps']} |"
            f" {r['timeStep_s']:.3g} | {r['wallTime_s']:.1f} |")
    for f in failures:
        lines += ["", f"Not run or failed: {f}"]
    open(os.path.join(out, "comparison.md"), "w").write("\n".join(lines) + "\n")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for r in results:
        t, drag, lift = r["series"]
        style = "-" if r["method"] == "lbmDem" else "--"
        marker = "o" if r["cellsPerDiameter"] == 8 else "s"
        label = f"{r['method']}, {r['cellsPerDiameter']} cells per diameter"
        a.plot([1e6 * x for x in t], [1e12 * x for x in drag], style, marker=marker, ms=4,
               label=label)
        b.plot([1e6 * x for x in t], [1e17 * x for x in lift], style, marker=marker, ms=4,
               label=label)
    a.set(xlabel="time [us]", ylabel="drag on the top particle [pN]",
          title=f"Drag (fhx), dP = {dp:g} Pa")
    b.set(xlabel="time [us]", ylabel="lift on the top particle [1e-17 N]",
          title="Lift (fhy), away from the bed")
    # The lift is 5 orders below the drag: the start-up transient hides it
    lifts = [x for r in results for x in r["series"][2][len(r["series"][2]) // 2:]]
    if lifts:
        b.set_ylim(0, 1.5e17 * max(lifts))
    for ax in (a, b):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "comparison.png"), dpi=120)


def main(argv):
    cells, dp, out, end, lbm_only = [8, 16], 1.0, os.path.join(HERE, "results", "compare"), \
        None, False
    i = 0
    try:
        while i < len(argv):
            arg = argv[i]
            i += 1
            if arg == "--cells":
                cells = []
                while i < len(argv) and not argv[i].startswith("--"):
                    cells.append(int(argv[i]))
                    i += 1
            elif arg in ("--dp", "--out", "--end"):
                value = argv[i]
                i += 1
                if arg == "--dp":
                    dp = float(value)
                elif arg == "--out":
                    out = os.path.abspath(value)
                else:
                    end = float(value)
            elif arg == "--lbm-only":
                lbm_only = True
            else:
                raise ValueError(arg)
    except (IndexError, ValueError):
        sys.exit(__doc__)
    if not cells or any(n not in (8, 16) for n in cells):
        sys.exit("--cells: 8 and/or 16 cells per diameter (the box is a whole number of cells"
                 " only for those)\n" + __doc__)

    env = foam_environment()
    os.makedirs(out, exist_ok=True)
    results, failures = [], []
    for n in cells:
        try:
            r, failure = run_resolution(n, dp, out, end, lbm_only, env)
        except RuntimeError as e:
            print(f"d{n}: {e}", file=sys.stderr)
            failures.append(f"d{n}: {e}")
            continue
        results += r
        if failure:
            print(f"d{n}: {failure}", file=sys.stderr)
            failures.append(f"d{n}: {failure}")
        for x in r:
            print(f"d{n}: {x['method']:16s} drag {x['drag_N']:.5e} N  lift {x['lift_N']:.4e} N"
                  f"  ({x['wallTime_s']:.1f} s, {x['timeSteps']} steps)", flush=True)
    if results:
        write_outputs(out, dp, results, failures)
        print(f"Wrote {out}/comparison.csv, comparison.md, comparison.png")
    return 1 if failures or not results else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
