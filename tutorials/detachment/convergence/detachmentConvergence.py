#!/usr/bin/env python3
"""Convergence study of the detachment (tutorials/detachment): runs the sets
below through ../Allrun, one at a time, and analyses them.

Usage (through ./run): detachmentConvergence.py [-sets "NAME ..."]
    [-runs "attractive noLubrication"] [-end T] [-analyse-only] [-run-only]
    [-list]

The reference is a convergence study, not the other method: the x
displacement of each fine from lbmDem with TRT and the case's corrected
lubrication (the calibrated tangential cut-off, 0.15 cells) at 8, 12, 16
and 20 cells per diameter (N), each N the mean over the grid phases run (the
unshifted set and its -phaseN sets, the lattice moved by a fraction of a
cell). Its three finest levels, fitted phase by phase on 1/N (first order,
the order of the pocket's lift-off resistance that sets x at 2 ms) and
averaged over the phases, give the reference history, x at 0.5, 1 and 2 ms
and the detachment time (when a fine has moved 0.25 um), each with its
uncertainty: the phases' noise plus the largest distance at 2 ms of the
deficit model's estimates (deficitModel.py) from it (reference.csv). The
Richardson value of 8, 12 and 16 (the observed order p from the three,
refinement ratios 1.5 and 4/3, f16 + (f16 - f12) / ((16/12)^p - 1), with
Roache's grid convergence index plus the finest's grid-phase noise) is
written beside it (richardson.csv). Each set's error is taken from the
reference; the goals are those of the near-contact accuracy work: 12
against 16 within 5%, each method's finest within 5% of the reference, and
the tau = 0.6 / tau = 1 spread of the corrected lattice within 5%; a goal
below the grid-phase noise is met by chance and marked not demonstrated.

The fourth level, 20 cells per diameter (FINER_BASE), also tests the
Richardson extrapolation (finer_level_rows): the value 8, 12 and 16 predict
at 20 against the measured one, and the order and Richardson value of 12,
16 and 20.
"""
import argparse
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys

import deficitModel

HERE = os.path.dirname(os.path.abspath(__file__))
TUTORIAL = os.path.dirname(HERE)
RESULTS = os.path.join(HERE, "results")
HISTORIES = os.path.join(RESULTS, "histories")
TIMES = (5e-4, 1e-3, 2e-3)
# The detachment time: when a fine has moved 0.25 um (an eighth of its
# radius) downstream, past the 0.5 ms creep in its pocket and into the
# exponential lift-off. It is the robust measure of "when": x at 2 ms grows
# like exp(t / 0.3 ms) there, so a 5% error in the time is 15% or more in x
DETACHED = 2.5e-7
# Each quantity a family converges (family_converged): its column in
# family_stats' rows, its grid phases' standard deviation, its uncertainty
# and the short name of its comparisons (method_family_rows)
CONVERGED = ([(f"dx_{t * 1e3:g}ms_um", f"std_{t * 1e3:g}ms_um", f"uncertainty_{t * 1e3:g}ms_um",
               f"{t * 1e3:g}ms") for t in TIMES]
             + [("t_detach_ms", "std_t_detach_ms", "uncertainty_t_detach_ms", "tDetach")])
GOAL = 0.05

# name: (method, cells per diameter, tau, collision (bgk, trt with Noble &
# Torczynski's weighting, trtFP with the fixed-permeability weighting, trtNT1
# with Noble and Torczynski's tau-1 cells at every tau (at tau 1 it is
# trt), trtSP trt with the superposition operator),
# lubrication, DEM step factor)
SETS = {
    "lbm-trt-corrected-8": ("lbm", 8, 1.0, "trt", "corrected", 1),
    "lbm-trt-corrected-8-tau0.6": ("lbm", 8, 0.6, "trt", "corrected", 1),
    "lbm-trt-corrected-8-tau1.5": ("lbm", 8, 1.5, "trt", "corrected", 1),
    "lbm-trt-corrected-8-halfDemStep": ("lbm", 8, 1.0, "trt", "corrected", 2),
    "lbm-trtFP-corrected-8": ("lbm", 8, 1.0, "trtFP", "corrected", 1),
    "lbm-trtNT1-corrected-8-tau0.6": ("lbm", 8, 0.6, "trtNT1", "corrected", 1),
    "lbm-trtNT1-corrected-8-tau1.5": ("lbm", 8, 1.5, "trtNT1", "corrected", 1),
    "lbm-bgk-paper-8": ("lbm", 8, 1.0, "bgk", "paper", 1),
    "lbm-bgk-paper-8-tau0.6": ("lbm", 8, 0.6, "bgk", "paper", 1),
    "lbm-bgk-corrected-8": ("lbm", 8, 1.0, "bgk", "corrected", 1),
    "foam-corrected-8": ("foam", 8, 1.0, "bgk", "corrected", 1),
    "lbm-trt-corrected-12": ("lbm", 12, 1.0, "trt", "corrected", 1),
    "lbm-trt-corrected-12-tau0.6": ("lbm", 12, 0.6, "trt", "corrected", 1),
    "foam-corrected-12": ("foam", 12, 1.0, "bgk", "corrected", 1),
    "lbm-trt-corrected-16": ("lbm", 16, 1.0, "trt", "corrected", 1),
    "lbm-trt-corrected-20": ("lbm", 20, 1.0, "trt", "corrected", 1),
    "foam-corrected-16": ("foam", 16, 1.0, "bgk", "corrected", 1),
}
# The grid-phase sets: the family's sets with the lattice moved by a
# fraction of a cell along the periodic x and z (../Allrun -grid-shift), the
# three shifts with the unshifted one a 4 x 4 Latin square of sub-cell phases.
# With them, tau 0.6 and 1.5 at every grid phase of 8 cells per diameter:
# the tau spread paired phase by phase, free of the grid phase's scatter
PHASES = {"phase1": (0.5, 0.5), "phase2": (0.25, 0.75), "phase3": (0.75, 0.25)}
# Four more for the reference family at 8, 12, 16 and 20 cells per diameter: the
# complementary Latin square (the eight phases cover half of the 4 x 4
# sub-cell grid, each x and each z shift twice), halving the variance of the
# phase means that the goals and the Richardson value are built on
MORE_PHASES = {"phase4": (0.25, 0.25), "phase5": (0.75, 0.75), "phase6": (0.5, 0.0),
               "phase7": (0.0, 0.5)}
ALL_PHASES = {**PHASES, **MORE_PHASES}
# The scene is its own mirror image in z about the fines' plane, z = 5 um,
# half the periodic 10 um at every resolution: the lattice moved by s along z
# is the one moved by -s mirrored, so a phase's run gives its mirror image's
# (phase4 (1/4, 1/4) is phase2 (1/4, 3/4) mirrored, phase5 phase3; measured
# equal to 3e-8 at 8 and 12 cells per diameter). mirror_image names it


def mirror_image(name):
    """The set whose lattice is name's mirrored in z (the same x shift, the z
    shift 1 - s): its run stands for name's where name has not run; None
    where name is its own image or is not a grid-phase set"""
    match = re.search(r"-(phase[0-9]+)$", name)
    if match is None or match.group(1) not in ALL_PHASES:
        return None
    base, (sx, sz) = name[:match.start()], ALL_PHASES[match.group(1)]
    image = (sx, (1.0 - sz) % 1.0)
    if image == (sx, sz):
        return None
    return next((f"{base}-{p}" for p, shift in ALL_PHASES.items()
                 if shift == image and f"{base}-{p}" in SETS), None)
for _base in ("lbm-trt-corrected-8", "lbm-trt-corrected-12", "lbm-trt-corrected-16",
              "lbm-trt-corrected-20",
              "lbm-trt-corrected-8-tau0.6", "lbm-trt-corrected-8-tau1.5",
              "lbm-trtNT1-corrected-8-tau0.6", "lbm-trtNT1-corrected-8-tau1.5"):
    for _phase, _shift in PHASES.items():
        SETS[f"{_base}-{_phase}"] = SETS[_base] + (_shift,)
# The corrected law's tangential cut-off calibrated against Chaoui &
# Feuillebois's wall-parallel resistance (benchmarks/nearContact: 0.15 cells
# for TRT at tau 0.6, 1 and 1.5), at every grid phase of the family's
# resolutions
TANGENTIAL_CUTOFF = {}
CALIBRATED_BASES = tuple(f"{base}-tangential0.15" for base in
                         ("lbm-trt-corrected-8", "lbm-trt-corrected-12", "lbm-trt-corrected-16"))
# A fourth, finer level of the same family: it tests the order and the
# Richardson value that 8, 12 and 16 give
FINER_BASE = "lbm-trt-corrected-20-tangential0.15"
for _base in CALIBRATED_BASES + (FINER_BASE,):
    SETS[_base] = SETS[_base.replace("-tangential0.15", "")]
    TANGENTIAL_CUTOFF[_base] = 0.15
    for _phase, _shift in ALL_PHASES.items():
        SETS[f"{_base}-{_phase}"] = SETS[_base] + (_shift,)
        TANGENTIAL_CUTOFF[f"{_base}-{_phase}"] = 0.15
# resolvedDemFoam with the case's law, compared with the reference
FOAM_CALIBRATED = ("foam-corrected-8-tangential0.15",)
for _name in FOAM_CALIBRATED:
    SETS[_name] = SETS[_name.replace("-tangential0.15", "")]
    TANGENTIAL_CUTOFF[_name] = 0.15
# The corrected law's widened-gap normal form (src/colloid/lubrication.h):
# 0.4 cells per sphere surface within a range of 8 cells, calibrated on the
# approach of a sphere to a wall and of two spheres (benchmarks/nearContact:
# 3% over 0.01-2 a at 8 cells per diameter, where the case's cut-off of 1.1
# cells is 14% off), with the calibrated tangential cut-off, at every grid
# phase of 8 and 12 cells per diameter
WIDENED_GAP = {}
WIDENED_BASES = ("lbm-trt-corrected-8-widened0.4", "lbm-trt-corrected-12-widened0.4")
for _base in WIDENED_BASES:
    for _suffix in [""] + [f"-{p}" for p in PHASES]:
        SETS[_base + _suffix] = SETS[_base.replace("-widened0.4", "") + _suffix]
        TANGENTIAL_CUTOFF[_base + _suffix] = 0.15
        WIDENED_GAP[_base + _suffix] = (8.0, 0.4)
# The tangential cut-off the towed sliding pair wants (benchmarks/nearContact:
# 0.30 cells against Jeffrey & Onishi, where the wall wants 0.15), with the
# widened-gap normal form, at every grid phase of 8 cells per diameter and
# unshifted at 12: the pair's sliding resistance as the suspect of the
# 8-cell run's lead over the converged value, paired with the widened-gap
# sets. The fines' only contacts within the cut-off are the bed's spheres,
# so this is also the law with 0.30 between spheres and 0.15 at the walls
# (pairTangentialCutoff)
PAIR_TANGENTIAL_BASES = ("lbm-trt-corrected-8-widened0.4-tangential0.3",
                         "lbm-trt-corrected-12-widened0.4-tangential0.3")
PAIR_TANGENTIAL = PAIR_TANGENTIAL_BASES + tuple(
    f"{PAIR_TANGENTIAL_BASES[0]}-{p}" for p in PHASES)
# resolvedDemFoam with its own calibration of the same law (benchmarks/
# nearContact/results/resolvedDemFoam: the widened-gap form at 0.3 cells per
# sphere surface within 8 cells, 4.9% at the wall and 7.7% for two spheres
# over 0.01-2 a; the tangential cut-off 0.15 cells, predicted 6.7%), at
# every grid phase of 8 cells per diameter and unshifted at 12
FOAM_WIDENED_BASES = ("foam-corrected-8-widened0.3", "foam-corrected-12-widened0.3",
                      "foam-corrected-16-widened0.3")
FOAM_WIDENED = FOAM_WIDENED_BASES + tuple(f"{FOAM_WIDENED_BASES[0]}-{p}" for p in PHASES)
# Each widened-gap variant: the method and resolution of the set its name
# starts with, the grid phase its -phaseN suffix names
for _names, _tangential, _widened in ((PAIR_TANGENTIAL, 0.3, (8.0, 0.4)),
                                      (FOAM_WIDENED, 0.15, (8.0, 0.3))):
    for _name in _names:
        _source, _, _variant = _name.partition("-widened")
        _phase = re.search(r"-(phase[0-9]+)$", _variant)
        SETS[_name] = SETS[_source] + ((PHASES[_phase.group(1)],) if _phase else ())
        TANGENTIAL_CUTOFF[_name] = _tangential
        WIDENED_GAP[_name] = _widened
# resolvedDemFoam's step, its own calibration at 8 cells per diameter,
# unshifted: the case's 1 us (nu dt/dx^2 = 4) against 2 and 4 us with the
# case's 4 PISO correctors (4 us is the solver's diffusion bound, min(n^2,
# 5 n) = 16) and 10 us with 8 correctors (bound 40): ../Allrun -foam-step,
# -piso-correctors. name: (base set, step, correctors)
FOAM_STEP_SETS = {f"{base}-step{step:g}" + (f"-piso{n}" if n != 4 else ""): (base, step, n)
                  for base, step, n in ((FOAM_WIDENED_BASES[0], 2e-6, 4),
                                        (FOAM_WIDENED_BASES[0], 4e-6, 4),
                                        (FOAM_WIDENED_BASES[0], 1e-5, 8))}
for _name, (_base, _step, _n) in FOAM_STEP_SETS.items():
    SETS[_name] = SETS[_base]
    TANGENTIAL_CUTOFF[_name] = TANGENTIAL_CUTOFF[_base]
    WIDENED_GAP[_name] = WIDENED_GAP[_base]
# No more inertia than the scene needs: the reference family's 8-cell level,
# unshifted, with every density times k and nu divided by k (../Allrun
# -inertia-scale; the lattice step k times longer, the forces kept), and
# resolvedDemFoam's own calibration (paired with its 4 us step) with k = 2
# and 4 at a step k times longer (its diffusion bound moves with nu; maxCo
# 0.5 holds 16 us to about 1e-5 s) and at 4 us. name: (base, k,
# resolvedDemFoam's step or None)
INERTIA_SETS = {f"{CALIBRATED_BASES[0]}-inertia{k:g}": (CALIBRATED_BASES[0], k, None)
                for k in (2, 4, 8, 16, 25)}
INERTIA_SETS.update({f"{FOAM_WIDENED_BASES[0]}-inertia{k:g}-step{step:g}":
                     (f"{FOAM_WIDENED_BASES[0]}-step4e-06", k, step)
                     for k, step in ((2, 8e-6), (4, 1.6e-5), (2, 4e-6), (4, 4e-6))})
for _name, (_base, _k, _step) in INERTIA_SETS.items():
    SETS[_name] = SETS[_base]
    TANGENTIAL_CUTOFF[_name] = TANGENTIAL_CUTOFF[_base]
    if _base in WIDENED_GAP:
        WIDENED_GAP[_name] = WIDENED_GAP[_base]
    if _step is not None:
        FOAM_STEP_SETS[_name] = (_base, _step, 4)
# The partial cells' superposition operator (trtSP: ../Allrun
# -solid-collision superposition, in place of the bounce-back of the
# non-equilibrium part) with the reference family's law at the pocket study's
# grid phases (the held fines at every phase of 8 cells per diameter, the
# lifted ones at 8, 12 and 16), and with its own calibration of the law
# (benchmarks/nearContact/results/superposition: the widened-gap form at 0.45
# cells per sphere surface within 8 cells, the tangential cut-off 0.30 cells)
SUPERPOSITION_BASES = tuple(f"lbm-trtSP-corrected-{n}-tangential0.15" for n in (8, 12, 16))
SUPERPOSITION_CALIBRATED = tuple(f"lbm-trtSP-corrected-{n}-widened0.45-tangential0.3"
                                 for n in (8, 12, 16))
for _cells, _base, _calibrated in zip((8, 12, 16), SUPERPOSITION_BASES,
                                      SUPERPOSITION_CALIBRATED):
    SETS[_base] = SETS[_calibrated] = ("lbm", _cells, 1.0, "trtSP", "corrected", 1)
    TANGENTIAL_CUTOFF[_base], TANGENTIAL_CUTOFF[_calibrated] = 0.15, 0.3
    WIDENED_GAP[_calibrated] = (8.0, 0.45)
for _phase, _shift in ALL_PHASES.items():
    SETS[f"{SUPERPOSITION_BASES[0]}-{_phase}"] = SETS[SUPERPOSITION_BASES[0]] + (_shift,)
    TANGENTIAL_CUTOFF[f"{SUPERPOSITION_BASES[0]}-{_phase}"] = 0.15
# The reference family with the corrected law's pocket term between spheres
# (../Allrun -pocket-deficit: 17.3 cells within 8, src/colloid/lubrication.h),
# fitted on the fines lifted off their pockets (convergence/liftOff): it
# makes their resistance the same at 8, 12, 16 and 20 cells per diameter
# (0.7% worst over the four gaps, where the family spreads by 8-12%), the
# test of whether the pocket's normal resistance is what moves x at 2 ms
# with the resolution. Its sets at every grid phase of 8, 12 and 16 cells
# per diameter (the study ran all eight at 8 and 12, phase 0 at 16)
POCKET_LENGTH = 17.3
POCKET_RANGE = 8.0
POCKET_DEFICIT = {}
POCKET_CELLS = (8, 12, 16, 20)
POCKET_BASES = tuple(f"lbm-trt-corrected-{n}-pocket{POCKET_LENGTH:g}" for n in POCKET_CELLS)
for _cells, _base in zip(POCKET_CELLS, POCKET_BASES):
    for _suffix in [""] + [f"-{p}" for p in ALL_PHASES]:
        SETS[_base + _suffix] = SETS[f"lbm-trt-corrected-{_cells}-tangential0.15{_suffix}"]
        TANGENTIAL_CUTOFF[_base + _suffix] = 0.15
        POCKET_DEFICIT[_base + _suffix] = POCKET_LENGTH
# resolvedDemFoam's settings the goals compare with the converged value:
# the case's law, its own calibration's phase mean at 8 cells per diameter
# and its 12- and 16-cell runs
FOAM_SETS = (FOAM_CALIBRATED + (FOAM_WIDENED_BASES[0] + "-phaseMean",)
             + FOAM_WIDENED_BASES[1:])
# Each method's own convergence study of the detachment: the lattice's
# reference family, resolvedDemFoam's own calibration, the lattice with
# the superposition operator and its own calibration, and the reference
# family with the pocket term
METHOD_FAMILIES = {"lbm": CALIBRATED_BASES, "foam": FOAM_WIDENED_BASES,
                   "lbmSuperposition": SUPERPOSITION_CALIBRATED, "lbmPocket": POCKET_BASES}
# The families whose law is fitted on this scene (the pocket term on its
# lift-off): charted, never advised for a scene's moving contact
SCENE_FITTED = ("lbmPocket",)
# The tangential cut-off of every other set with the corrected law: the 1/2
# cell the case had when the family was run (the case now has the
# calibrated 0.15), passed explicitly so that the sets keep their meaning
HALF_CELL = 0.5
# The lattice keys of each collision name (../Allrun options)
COLLISION_ARGS = {"bgk": [],
                  "trt": ["-collision", "trt", "-solid-weighting", "nobleTorczynski"],
                  "trtFP": ["-collision", "trt", "-solid-weighting", "fixedPermeability"],
                  "trtNT1": ["-collision", "trt", "-solid-weighting", "nobleTorczynskiTau1"],
                  "trtSP": ["-collision", "trt", "-solid-weighting", "nobleTorczynski",
                            "-solid-collision", "superposition"]}
# The family run with waLBerla's tangential cut-off of 1/2 cell, compared
# with the calibrated one pair by pair (tangential_rows)
HALF_CELL_BASES = ("lbm-trt-corrected-8", "lbm-trt-corrected-12", "lbm-trt-corrected-16")
# The family of the convergence study, the case's lubrication law (the
# calibrated tangential cut-off): at each resolution the mean over the
# grid phases run (the unshifted set and its -phaseN sets)
BASES = CALIBRATED_BASES
MEAN = "-phaseMean"
FAMILY = tuple(base + MEAN for base in BASES)
FAMILIES = (HALF_CELL_BASES + CALIBRATED_BASES + WIDENED_BASES + FOAM_WIDENED_BASES[:1]
            + SUPERPOSITION_BASES[:1] + POCKET_BASES + (FINER_BASE,))
PAPER = "lbm-bgk-paper-8"
FINES = ("upstream", "downstream")
CSV_FILE = {"lbm": "displacement_lbm.csv", "foam": "displacement_foam.csv"}


def set_settings(name):
    if name.endswith(MEAN):
        return {**set_settings(name[:-len(MEAN)]), "shiftX": None, "shiftZ": None}
    method, cells, tau, collision, lubrication, demFactor = SETS[name][:6]
    shift = SETS[name][6] if len(SETS[name]) > 6 else (0.0, 0.0)
    return {"method": method, "cells": cells, "tau": tau, "collision": collision,
            "lubrication": lubrication, "demFactor": demFactor,
            "shiftX": shift[0], "shiftZ": shift[1],
            "tangentialCutoff": TANGENTIAL_CUTOFF.get(
                name, HALF_CELL if lubrication == "corrected" else None),
            "normalGapOffset": WIDENED_GAP.get(name, (None, None))[1],
            "pocketDeficit": POCKET_DEFICIT.get(name),
            "foamStep": FOAM_STEP_SETS.get(name, (None, None, None))[1],
            "pisoCorrectors": FOAM_STEP_SETS.get(name, (None, None, None))[2],
            "inertiaScale": INERTIA_SETS.get(name, (None, 1, None))[1]}


def dem_substeps(name, run):
    """Sub-steps of the same set at the normal DEM step, times the factor"""
    s = set_settings(name)
    if s["demFactor"] == 1:
        return None
    base = name.replace("-halfDemStep", "")
    path = os.path.join(RESULTS, base, run, "case", "lbmDem", "summary.json")
    if not os.path.exists(path):
        sys.exit(f"detachmentConvergence: {name} needs {base} first ({path})")
    with open(path) as f:
        return s["demFactor"] * int(json.load(f)["demSubSteps"])


def allrun_args(name, run, end, output):
    """../Allrun's command line for one run of the set name to end, its
    output in the folder output"""
    s = set_settings(name)
    args = ["./Allrun", "-end", str(end), "-method", s["method"], "-cells", str(s["cells"]),
            "-tau", str(s["tau"]), "-lubrication", s["lubrication"], "-runs", run,
            "-output", os.path.relpath(output, TUTORIAL)]
    if s["method"] == "lbm":
        args += COLLISION_ARGS[s["collision"]]
    if s["tangentialCutoff"] is not None:
        args += ["-tangential-cutoff", f"{s['tangentialCutoff']:g}"]
    if s["shiftX"] or s["shiftZ"]:
        args += ["-grid-shift", f"{s['shiftX']:g} {s['shiftZ']:g}"]
    if name in WIDENED_GAP:
        cutoff, offset = WIDENED_GAP[name]
        args += ["-normal-cutoff", f"{cutoff:g}", "-normal-gap-offset", f"{offset:g}"]
    if s["pocketDeficit"] is not None:
        args += ["-pocket-deficit", f"{s['pocketDeficit']:g}", "-pocket-range",
                 f"{POCKET_RANGE:g}"]
    if s["foamStep"] is not None:
        args += ["-foam-step", f"{s['foamStep']:g}", "-piso-correctors",
                 str(s["pisoCorrectors"])]
    if s["inertiaScale"] != 1:
        args += ["-inertia-scale", f"{s['inertiaScale']:g}"]
    return args


def run_set(name, runs, end, processes=1):
    s = set_settings(name)
    output = os.path.join(RESULTS, name)
    if all(os.path.exists(os.path.join(output, r, CSV_FILE[s["method"]])) for r in runs):
        print(f"{name}: kept (results exist)")
        return
    for run in runs:
        args = allrun_args(name, run, end, os.path.join(output, run + ".tmp"))
        n = dem_substeps(name, run)
        if n:
            args += ["-dem-substeps", str(n)]
        if s["method"] == "foam" and processes > 1:
            args += ["-np", str(processes)]
        print(f"{name}/{run}: {' '.join(args)}", flush=True)
        subprocess.run(args, cwd=TUTORIAL, check=True)
        tmp = os.path.join(output, run + ".tmp")
        os.makedirs(output, exist_ok=True)
        subprocess.run(["rm", "-rf", os.path.join(output, run)], check=True)
        os.rename(os.path.join(tmp, run), os.path.join(output, run))
        os.rename(os.path.join(tmp, "summary.json"), os.path.join(output, run, "summary.json"))
        subprocess.run(["rm", "-rf", tmp], check=True)
        archive(name, run)


def archive(name, run):
    """Keeps a set's history and summary (the fines' ids, its wall time) in
    results/histories/<set>/<run>/, which is committed: the run folders are
    not, and the analysis then runs from a fresh clone"""
    source = os.path.join(RESULTS, name, run)
    history = os.path.join(source, CSV_FILE[set_settings(name)["method"]])
    if not os.path.exists(history):
        return
    target = os.path.join(HISTORIES, name, run)
    os.makedirs(target, exist_ok=True)
    shutil.copyfile(history, os.path.join(target, os.path.basename(history)))
    with open(os.path.join(source, "summary.json")) as f:
        summary = json.load(f)
    summary["wallTime_s"] = wall_time(name, run)
    with open(os.path.join(target, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
        f.write("\n")


def set_file(name, run, filename):
    """A file of a set's run: in its run folder, else in its archive
    (archive); None where neither has it"""
    for folder in (os.path.join(RESULTS, name, run), os.path.join(HISTORIES, name, run)):
        path = os.path.join(folder, filename)
        if os.path.exists(path):
            return path
    return None


def own_or_mirrored(name, run, filename):
    """set_file of name, else of its mirror image (mirror_image), with the
    set whose file it is"""
    path = set_file(name, run, filename)
    image = mirror_image(name)
    if path is None and image is not None:
        return set_file(image, run, filename), image
    return path, name


def read_history(name, run):
    path, source = own_or_mirrored(name, run, CSV_FILE[set_settings(name)["method"]])
    if path is None:
        return None
    with open(path) as f:
        rows = list(csv.DictReader(f))
    t = [float(r["time_s"]) for r in rows]
    return {"time": t, "mirrorOf": source if source != name else None,
            **{fine: [float(r[f"{fine}_dx_m"]) for r in rows] for fine in FINES}}


def mean_std(values):
    """The mean and the sample standard deviation (None for one value)"""
    m = sum(values) / len(values)
    if len(values) < 2:
        return m, None
    return m, math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1))


def phase_mean(histories, base, run):
    """The mean x history over the grid phases of base that ran, on the
    unshifted set's samples, with the phases' standard deviation (std_<fine>)
    and their count; None without the unshifted set"""
    first = histories.get((base, run))
    if first is None:
        return None
    members = [first] + [histories[(f"{base}-{p}", run)] for p in ALL_PHASES
                         if (f"{base}-{p}", run) in histories]
    mean = {"time": [], "count": len(members), **{f: [] for f in FINES},
            **{"std_" + f: [] for f in FINES}}
    for time in first["time"]:
        values = {f: [at(h, f, time) for h in members] for f in FINES}
        if any(v is None for f in FINES for v in values[f]):
            break
        mean["time"].append(time)
        for f in FINES:
            m, std = mean_std(values[f])
            mean[f].append(m)
            mean["std_" + f].append(std or 0.0)
    return mean


def at(history, fine, time):
    """Linear interpolation of a fine's x displacement; None past the end (within
    a millionth: the lattice's time steps do not end exactly on a sample)"""
    t, x = history["time"], history[fine]
    if time > t[-1] * (1 + 1e-6):
        return None
    for k in range(1, len(t)):
        if t[k] >= time:
            w = (time - t[k - 1]) / (t[k] - t[k - 1])
            return x[k - 1] + w * (x[k] - x[k - 1])
    return x[-1]


def relative_l2(history, reference, fine):
    """Relative L2 of a fine's x history against the reference's, over the
    reference's samples up to the shorter end"""
    num = den = 0.0
    for time, ref in zip(reference["time"], reference[fine]):
        value = at(history, fine, time)
        if value is None:
            break
        num += (value - ref) ** 2
        den += ref ** 2
    return math.sqrt(num / den) if den > 0 else float("nan")


def wall_time(name, run):
    if name.endswith(MEAN):
        return float("nan")
    case = os.path.join(RESULTS, name, run, "case")
    _, source = own_or_mirrored(name, run, CSV_FILE[set_settings(name)["method"]])
    if source != name:
        return wall_time(source, run)
    if not os.path.isdir(case):
        archived = set_file(name, run, "summary.json")
        if archived is None:
            return float("nan")
        with open(archived) as f:
            return float(json.load(f).get("wallTime_s", "nan"))
    summary = os.path.join(case, "lbmDem", "summary.json")
    if os.path.exists(summary):
        with open(summary) as f:
            return float(json.load(f)["wallTime_s"])
    log = os.path.join(case, "log.resolvedDemFoam")
    if os.path.exists(log):
        with open(log) as f:
            text = f.read()
        # A serial run's CPU time is its wall time; a parallel run waits on
        # its processes' exchanges, which only the clock counts
        clock = "ClockTime" if re.search(r"^nProcs : (?!1\b)[0-9]+", text, re.M) else "ExecutionTime"
        times = re.findall(clock + r" = ([0-9.eE+-]+) s", text)
        if times:
            return float(times[-1])
    return float("nan")


def observed_order(f8, f12, f16, cells=(8, 12, 16)):
    """p with (f8 - f12) / (f12 - f16) = (8^-p - 12^-p) / (12^-p - 16^-p), by
    bisection on [0.05, 10]; None when the three do not converge
    monotonically. The three values may be those of other resolutions
    (cells, coarse to fine)"""
    if f12 == f16 or (f8 - f12) / (f12 - f16) <= 0:
        return None
    ratio = (f8 - f12) / (f12 - f16)
    n0, n1, n2 = (float(n) for n in cells)

    def g(p):
        return (n0 ** -p - n1 ** -p) / (n1 ** -p - n2 ** -p) - ratio

    lo, hi = 0.05, 10.0
    if g(lo) * g(hi) > 0:
        return None
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if g(lo) * g(mid) <= 0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def extrapolate(f8, f12, f16, p, cells=(8, 12, 16)):
    """The converged value and its uncertainty at order p: the Richardson
    value and the GCI of the finest; without an order (oscillatory or no
    convergence) the finest value with the range of the three as its
    uncertainty, twice the bound Stern et al. (2001) give for oscillatory
    convergence"""
    if p is None:
        return f16, max(f8, f12, f16) - min(f8, f12, f16)
    factor = (cells[2] / cells[1]) ** p - 1.0
    return f16 + (f16 - f12) / factor, 1.25 * abs(f16 - f12) / factor


def richardson(f8, f12, f16, cells=(8, 12, 16)):
    """Observed order, converged value and its uncertainty (extrapolate)"""
    p = observed_order(f8, f12, f16, cells)
    return (p, *extrapolate(f8, f12, f16, p, cells))


def crossing_time(history, fine, level=DETACHED):
    """The first time a fine's x displacement reaches level (linear between
    samples); None if it never does"""
    t, x = history["time"], history[fine]
    for k in range(1, len(t)):
        if x[k] >= level > x[k - 1]:
            return t[k - 1] + (level - x[k - 1]) / (x[k] - x[k - 1]) * (t[k] - t[k - 1])
    return None


def detachment_time_rows(histories, runs):
    """Each set's detachment time per fine, each resolution's mean over its
    grid phases with their standard deviation, and the family's order and
    converged value (extrapolate)"""
    rows = []
    for (name, run), h in sorted(histories.items()):
        if not name.endswith(MEAN):
            for fine in FINES:
                t = crossing_time(h, fine)
                rows.append({"set": name, "run": run, "fine": fine, "phases": 1,
                             "t_detach_ms": None if t is None else round(t * 1e3, 5)})
    for run in runs:
        for fine in FINES:
            means, stds, counts = [], [], []
            for base in BASES:
                members = [n for n in [base] + [f"{base}-{p}" for p in ALL_PHASES]
                           if (n, run) in histories]
                times = [crossing_time(histories[(n, run)], fine) for n in members]
                if not members or any(t is None for t in times):
                    means.append(None)
                    continue
                m, std = mean_std(times)
                means.append(m)
                stds.append(std)
                counts.append(len(times))
                rows.append({"set": base + MEAN, "run": run, "fine": fine,
                             "phases": len(times), "t_detach_ms": round(m * 1e3, 5),
                             "phaseStd_ms": None if std is None else round(std * 1e3, 5)})
            if len(means) == 3 and all(m is not None for m in means):
                p, value, uncertainty = richardson(*means)
                noise = finest_noise(stds, counts)
                rows.append({"set": "converged", "run": run, "fine": fine,
                             "t_detach_ms": round(value * 1e3, 5),
                             "phaseNoise_ms": round(noise * 1e3, 5),
                             "uncertainty_ms": round((uncertainty + noise) * 1e3, 5),
                             "order": p})
    return rows


def relative(value, reference):
    return abs(value - reference) / abs(reference) if reference else float("nan")


def displacement_rows(histories, runs):
    rows = []
    for (name, run), h in sorted(histories.items()):
        s = set_settings(name)
        finest = histories.get((FAMILY[-1], run))
        for fine in FINES:
            row = {"set": name, "run": run, **s, "fine": fine,
                   "wall_s": round(wall_time(name, run), 1), "mirrorOf": h.get("mirrorOf")}
            for time in TIMES:
                value = at(h, fine, time)
                row[f"dx_{time * 1e3:g}ms_um"] = None if value is None else round(value * 1e6, 5)
            row["L2_vs_16"] = (round(relative_l2(h, finest, fine), 4)
                               if finest is not None and name != FAMILY[-1] else None)
            row["L2_against"] = FAMILY[-1] if row["L2_vs_16"] is not None else None
            row["phases"] = h.get("count", 1)
            row["phaseStd_2ms_um"] = (round(at({"time": h["time"], fine: h["std_" + fine]},
                                               fine, TIMES[-1]) * 1e6, 5)
                                      if "std_" + fine in h and at(h, fine, TIMES[-1]) is not None
                                      else None)
            rows.append(row)
    return rows


def finest_noise(stds, counts):
    """Twice the standard error of the finest phase mean, from each
    resolution's phase standard deviation and count (coarse to fine): its
    own over the root of its count; with one phase, the standard deviation
    of the next coarser resolution with several (the scatter one phase run
    has), 0 without any"""
    for k in reversed(range(len(counts))):
        if counts[k] > 1 and stds[k] is not None:
            return 2.0 * stds[k] / (math.sqrt(counts[k]) if k == len(counts) - 1 else 1.0)
    return 0.0


def phase_noise(family, fine, time):
    """finest_noise of the family's x displacement at time"""
    stds = [at({"time": h["time"], fine: h["std_" + fine]}, fine, time)
            if h.get("count", 1) > 1 else None for h in family]
    return finest_noise(stds, [h.get("count", 1) for h in family])


def richardson_rows(histories, runs):
    """At 0.5, 1 and 2 ms per fine: the family's phase means, the order, the
    converged value and its uncertainty: extrapolate's plus the finest's grid
    phase noise (phase_noise)"""
    rows = []
    for run in runs:
        family = [histories.get((name, run)) for name in FAMILY]
        if any(h is None for h in family):
            continue
        for fine in FINES:
            for time in TIMES:
                values = [at(h, fine, time) for h in family]
                if any(v is None for v in values):
                    continue
                p, extrapolated, uncertainty = richardson(*values)
                noise = phase_noise(family, fine, time)
                row = {"run": run, "fine": fine, "time_ms": time * 1e3,
                       **{f"dx{n}_um": v * 1e6 for n, v in zip((8, 12, 16), values)},
                       **{f"phases{n}": h.get("count", 1) for n, h in zip((8, 12, 16), family)},
                       "order": p, "extrapolated_um": extrapolated * 1e6,
                       "phaseNoise_um": noise * 1e6,
                       "uncertainty_um": (uncertainty + noise) * 1e6}
                paper = histories.get((PAPER, run))
                if paper is not None and at(paper, fine, time) is not None:
                    row["paperSetting_um"] = at(paper, fine, time) * 1e6
                    row["paperSettingError"] = relative(at(paper, fine, time), extrapolated)
                rows.append(row)
    return rows


def extrapolated_at_end(convergedRows, run, fine):
    """The extrapolated value at 2 ms (richardson_rows' or reference_rows');
    None where the family has no order there (the finest is then the
    converged value, and no error can be taken from it for the finest
    itself)"""
    for r in convergedRows:
        if (r["run"] == run and r["fine"] == fine and r["time_ms"] == TIMES[-1] * 1e3
                and r["order"]):
            return r["extrapolated_um"] * 1e-6
    return None


def goals(histories, richardsonRows, referenceRows, detachRows, pairedRows, runs):
    """Each goal with its measured value (worst over runs and fines): the
    issue's, on x at 2 ms and the history, and the same on the detachment
    time, against the reference (referenceRows, reference_rows; its
    detachment time detachRows' set "reference"); the noise of a step from
    12 to 16 cells is the 16-cell phase mean's (richardsonRows, the
    Richardson rows), that of a distance from the reference the
    reference's; the tau spread's from the paired table (tau_goals)"""
    end = TIMES[-1]
    out = {}

    def worst(key, values, noise=None):
        """noise: the relative grid-phase noise of the finest (one phase at
        16 cells): a goal below it is met by chance, not shown"""
        values = [v for v in values if v is not None and not math.isnan(v)]
        if values:
            out[key] = {"measured": max(values), "goal": GOAL, "met": max(values) <= GOAL}
            if noise is not None:
                out[key]["phaseNoise"] = noise
                out[key]["demonstrated"] = max(values) <= GOAL and noise <= GOAL

    def pair(a, b, run, fine, l2=False):
        ha, hb = histories.get((a, run)), histories.get((b, run))
        if ha is None or hb is None:
            return None
        if l2:
            return relative_l2(ha, hb, fine)
        va, vb = at(ha, fine, end), at(hb, fine, end)
        return None if va is None or vb is None else relative(va, vb)

    combos = [(run, fine) for run in runs for fine in FINES]
    def relative_noise(rows):
        return max((float(r["phaseNoise_um"]) / float(r["extrapolated_um"]) for r in rows
                    if float(r["time_ms"]) == end * 1e3), default=None)

    xNoise, referenceNoise = relative_noise(richardsonRows), relative_noise(referenceRows)
    worst("12 vs 16, x at 2 ms", [pair(FAMILY[1], FAMILY[2], r, f) for r, f in combos], xNoise)
    worst("12 vs 16, history L2", [pair(FAMILY[1], FAMILY[2], r, f, True) for r, f in combos],
          xNoise)
    for finest in (FAMILY[-1],) + FOAM_SETS:
        values = []
        for run, fine in combos:
            h, ref = histories.get((finest, run)), extrapolated_at_end(referenceRows, run, fine)
            if h is not None and ref is not None and at(h, fine, end) is not None:
                values.append(relative(at(h, fine, end), ref))
        worst(f"{finest} vs extrapolated, x at 2 ms", values, referenceNoise)

    def detach(name, run, fine):
        """The set's detachment time (a committed row's too), None if none;
        a phase mean without its own row: the mean over its phases'"""
        value = next((r["t_detach_ms"] for r in detachRows if r["set"] == name
                      and r["run"] == run and r["fine"] == fine), None)
        if value is None and name.endswith(MEAN):
            base = name[:-len(MEAN)]
            times = [detach(n, run, fine) for n in [base] + [f"{base}-{p}" for p in ALL_PHASES]
                     if (n, run) in histories]
            return None if not times or None in times else sum(times) / len(times)
        return None if value in (None, "") else float(value)

    def detach_pair(a, b, run, fine):
        ta, tb = detach(a, run, fine), detach(b, run, fine)
        return None if ta is None or tb is None else relative(ta, tb)

    def relative_time_noise(kind):
        return max((float(r["phaseNoise_ms"]) / float(r["t_detach_ms"]) for r in detachRows
                    if r["set"] == kind), default=None)

    tNoise, tReferenceNoise = relative_time_noise("converged"), relative_time_noise("reference")
    worst("12 vs 16, detachment time", [detach_pair(FAMILY[1], FAMILY[2], r, f)
                                        for r, f in combos], tNoise)
    ordered = [(r["run"], r["fine"]) for r in detachRows
               if r["set"] == "reference" and r.get("order")]
    worst(f"{FAMILY[-1]} vs extrapolated, detachment time",
          [detach_pair(FAMILY[2], "reference", r, f) for r, f in ordered])
    for foam in FOAM_SETS:
        worst(f"{foam} vs converged, detachment time",
              [detach_pair(foam, "reference", r, f) for r, f in combos], tReferenceNoise)
    out.update(tau_goals(pairedRows))
    return out


def fine_ids(name, run):
    """The particle ids of the upstream and downstream fine (analyseDetachment)"""
    with open(set_file(name, run, "summary.json")) as f:
        r = json.load(f)["runs"][run][set_settings(name)["method"]]
    return {"upstream": r["upstreamId"], "downstream": r["downstreamId"]}


def reference_history(histories, modelForm, run):
    """The reference x history of each fine (phase_first_order of the
    finest levels' histories) at the 16-cell unshifted set's samples (the
    finer lattice's time step ends its samples a round-off short), with its
    uncertainty: the phases' noise plus modelForm's share of the value; []
    without the levels' histories"""
    finest = histories.get((BASES[2], run))
    if finest is None:
        return []
    ids = fine_ids(BASES[2], run)

    def mirrored(name):
        return histories[(name, run)].get("mirrorOf")

    rows = []
    for fine in FINES:
        for time in finest["time"]:
            fit = phase_first_order(
                lambda name: at(histories[(name, run)], fine, time)
                if (name, run) in histories else None, mirrored)
            if fit is None:
                break
            rows.append({"time_s": time, "id": ids[fine], "fine": fine, "dx_m": fit["limit"],
                         "uncertainty_m": fit["noise"] + modelForm * fit["limit"],
                         "kind": "firstOrder", "order": REFERENCE_ORDER})
    return rows


def write_csv(path, rows):
    """rows to path, the columns in the order of the file's header where it
    exists (new columns after them), so that a regenerated table diffs by row"""
    keys = []
    if os.path.exists(path):
        with open(path) as f:
            keys = next(csv.reader(f), [])
    keys = [k for k in keys if any(k in r for r in rows)]
    for r in rows:
        keys += [k for k in r if k not in keys]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)


def plot(histories, history, path, run="attractive"):
    """The reference history (reference_history's rows, the upstream fine)
    with its band, against the reference family's and the pocket family's
    phase means at each level (a level's unshifted set where it has one
    phase), resolvedDemFoam's finest and the paper's setting"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(9.5, 5.0))
    ref = [r for r in history if r["fine"] == "upstream"]
    t = [r["time_s"] * 1e3 for r in ref]
    x = [r["dx_m"] * 1e6 for r in ref]
    band = [r["uncertainty_m"] * 1e6 for r in ref]
    ax.fill_between(t, [v - e for v, e in zip(x, band)], [v + e for v, e in zip(x, band)],
                    color="0.8", lw=0, label="the reference's uncertainty")
    ax.plot(t, x, "k-", lw=2.5, label="the reference (first order over 12, 16, 20 cells)")
    curves = ([(b, "-", plt.cm.Blues, "case's law") for b in CALIBRATED_BASES + (FINER_BASE,)]
              + [(b, "--", plt.cm.Oranges, "pocket term") for b in POCKET_BASES])
    for k, (base, style, cmap, what) in enumerate(curves):
        h = histories.get((base + MEAN, run)) or histories.get((base, run))
        if h is None:
            continue
        count = h.get("count", 1)
        shade = 0.35 + 0.65 * (k % 4 if cmap is plt.cm.Blues else k - 4) / 3.0
        ax.plot([v * 1e3 for v in h["time"]], [v * 1e6 for v in h["upstream"]], style,
                color=cmap(min(shade, 1.0)),
                label=f"lbmDem, {what}, {set_settings(base)['cells']} cells "
                      f"({count} phase{'s' if count > 1 else ''})")
    for name, style, colour in ((FOAM_WIDENED_BASES[-1], ":", "C2"), (PAPER, "-.", "C3")):
        h = histories.get((name, run))
        if h is not None:
            ax.plot([v * 1e3 for v in h["time"]], [v * 1e6 for v in h["upstream"]], style,
                    color=colour, label=name)
    ax.set_ylim(0.0, 1.5)
    ax.set_title("Detachment (attractive): x displacement of the upstream fine")
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("x displacement [um]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def phase_scatter(scatter, cells):
    """The phase scatter at a resolution, else at the finest coarser one
    measured (the scatter falls little with resolution), else 0"""
    known = [n for n in scatter if n <= cells]
    return scatter[max(known)] if known else 0.0


def reaching_families(families, value, uncertainty):
    """The sets of each method family (METHOD_FAMILIES) whose own converged
    x at 2 ms (families: method_family_rows) reaches the reference's value
    within the two uncertainties, but for a law fitted on this scene
    (SCENE_FITTED), which another scene need not share"""
    out = set()
    for r in families:
        if (r["set"] == "converged" and r["method"] not in SCENE_FITTED
                and r.get("dx_2ms_um") is not None
                and r.get("uncertainty_2ms_um") is not None
                and abs(r["dx_2ms_um"] - value) <= r["uncertainty_2ms_um"] + uncertainty):
            out.update(METHOD_FAMILIES[r["method"]])
    return out


def speed_accuracy_rows(rows, referenceRows, methodRows, run):
    """Each setting's error of the x displacement at 2 ms from the reference
    (the mean over the fines; the worst over the grid phases run of it)
    against its wall time (the mean over them), with the reference's
    relative uncertainty (errors below it are not resolved), for a setting
    run at one phase the phase scatter at its resolution, and whether
    sceneCheck advises it (the reference's own law, or a family that
    reaches the reference: reaching_families). rows: the displacement table
    (displacement_rows with the committed rows carried), so a set run
    before histories were kept still counts; methodRows: method_family_rows"""
    refs = {f: next((r for r in referenceRows if r["run"] == run and r["fine"] == f
                     and float(r["time_ms"]) == TIMES[-1] * 1e3), None) for f in FINES}
    if any(r is None for r in refs.values()):
        return []
    converged = {f: float(refs[f]["extrapolated_um"]) for f in FINES}
    uncertainty = max(float(refs[f]["uncertainty_um"]) / converged[f] for f in FINES)
    errors, walls = {}, {}
    for r in rows:
        if (r["run"] != run or r["set"].endswith(MEAN) or r["fine"] not in FINES
                or r["dx_2ms_um"] in (None, "")):
            continue
        errors.setdefault(r["set"], {})[r["fine"]] = relative(float(r["dx_2ms_um"]),
                                                              converged[r["fine"]])
        walls[r["set"]] = float(r["wall_s"])
    settings = {}
    for name, e in sorted(errors.items()):
        if len(e) == len(FINES):
            base = re.sub(r"-phase[0-9]+$", "", name)
            settings.setdefault(base, []).append((sum(e.values()) / len(e), walls[name]))
    # A setting run at one phase scatters as its method's family does at its
    # resolution (twice the relative standard deviation there): the
    # lattice's reference family, resolvedDemFoam's own-calibration phases
    families = {method: tuple(base + MEAN for base in bases)
                for method, bases in METHOD_FAMILIES.items()}
    scatter = {method: {} for method in families}
    for r in rows:
        if (r["run"] == run and r["fine"] == FINES[0] and r["set"] in families[r["method"]]
                and int(r["phases"]) > 1 and r["phaseStd_2ms_um"] not in (None, "")):
            scatter[r["method"]][int(r["cells"])] = \
                2.0 * float(r["phaseStd_2ms_um"]) / float(r["dx_2ms_um"])
    # The reference's own law (or a model without the cut-off), or a family
    # whose own convergence reaches the reference, at the scene's own
    # inertia: another setting is charted, but sceneCheck does not advise
    # it, since its error may be one bias cancelling another (a scaled
    # inertia's delayed start shortens x at 2 ms, which the 8-cell lattice
    # overestimates)
    law = set_settings(BASES[0])["tangentialCutoff"]
    reaching = reaching_families(methodRows, converged[FINES[0]],
                                 float(refs[FINES[0]]["uncertainty_um"]))
    out = []
    for base, runs_ in settings.items():
        s = {k: v for k, v in set_settings(base).items() if not k.startswith("shift")}
        out.append({"set": base, "run": run, **s, "phases": len(runs_),
                    "advised": int(s["inertiaScale"] == 1 and (
                        base in reaching or (s["tangentialCutoff"] in (None, law)
                                             and s["normalGapOffset"] is None
                                             and s["pocketDeficit"] is None))),
                    "wall_s": round(sum(w for _, w in runs_) / len(runs_), 1),
                    "error_2ms": round(max(e for e, _ in runs_), 4),
                    "phaseNoise": round(phase_scatter(scatter[s["method"]], s["cells"])
                                        if len(runs_) == 1 else 0.0, 4),
                    "referenceUncertainty": round(uncertainty, 4)})
    return out


def plot_speed_accuracy(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7.5, 5))
    marker = {"trt": "o", "bgk": "s", "trtFP": "^", "trtSP": "v"}
    for r in rows:
        widened = r.get("normalGapOffset") not in (None, "") and r["collision"] == "trt"
        scaled = float(r.get("inertiaScale") or 1) != 1
        colour = "C1" if r["method"] == "foam" else ("C0" if r["lubrication"] == "corrected"
                                                     else "C3")
        ax.errorbar(r["wall_s"], max(r["error_2ms"], 1e-3), yerr=[[0.0], [r["phaseNoise"]]],
                    fmt="*" if scaled else "D" if widened else marker.get(r["collision"], "o"),
                    color=colour,
                    ms=7, capsize=2, lw=0.8, mfc=colour if r["advised"] else "none")
        ax.annotate(r["set"], (r["wall_s"], max(r["error_2ms"], 1e-3)), fontsize=6,
                    xytext=(4, 3), textcoords="offset points")
    if rows:
        ax.axhspan(1e-3, rows[0]["referenceUncertainty"], color="0.85",
                   label="below the reference's uncertainty")
    for target in (0.1, 0.05, 0.02):
        ax.axhline(target, color="0.5", lw=0.6, ls=":")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time, 2 ms of the detachment on 2 cores [s]")
    ax.set_ylabel("|x(2 ms) - reference| / reference")
    ax.set_title("Detachment (attractive): error against cost\n"
                 "o TRT, s BGK, ^ TRT fixed permeability, D TRT widened-gap normal form, "
                 "v TRT superposition, * inertia scale k > 1;\nblue corrected, red eq (23), orange resolvedDemFoam; "
                 "bar: a one-phase run's grid-phase scatter;\nhollow: not advised (another "
                 "law whose family does not reach the reference, or one fitted on this scene)",
                 fontsize=8)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def read_committed(filename):
    """The rows of a committed table (strings), [] where there is none"""
    path = os.path.join(RESULTS, filename)
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def carried(rows, committed, order=lambda r: (r["set"], r["run"])):
    """rows with the committed rows of each set and run they lack added: a
    set whose history is not here (run before the histories were kept), or
    a run not analysed this time, keeps its committed figures instead of
    leaving the tables"""
    have = {(r["set"], r["run"]) for r in rows}
    kept = [r for r in committed if (r["set"], r["run"]) not in have]
    for r in rows:
        keep_uncomputed(r, committed)
    for r in kept:
        if "tangentialCutoff" in r and (r["set"].endswith(MEAN) or r["set"] in SETS):
            r["tangentialCutoff"] = set_settings(r["set"])["tangentialCutoff"]
    for r in rows + kept:
        # A committed L2 without the set it was taken against is the 1/2-cell
        # family's: the study's family before the calibrated cut-off
        if r.get("L2_vs_16") not in (None, "") and not r.get("L2_against"):
            r["L2_against"] = HALF_CELL_BASES[-1] + MEAN
    return sorted(rows + kept, key=order)


def keep_uncomputed(row, committed):
    """Fills a fresh row's figures that cannot be computed here (a history
    against a family whose histories are not here: L2_vs_16) from its
    committed row, where that row is of the same run (its x at 0.5, 1 and 2 ms
    equal to the digits written)"""
    old = next((c for c in committed if (c["set"], c["run"], c.get("fine"))
                == (row["set"], row["run"], row.get("fine"))), None)
    keys = [f"dx_{t * 1e3:g}ms_um" for t in TIMES]
    if old is None or any(k not in row or str(row[k]) != old.get(k) for k in keys):
        return
    for key, value in row.items():
        if value is None and old.get(key) not in (None, ""):
            row[key] = old[key]


def table_order(row):
    """detachment_time_rows' order: each set's rows by name, then the
    phase means and the converged values by run, fine and resolution"""
    if row["set"] == "converged" or row["set"].endswith(MEAN):
        mean = row["set"].endswith(MEAN)
        return (1, row["run"], FINES.index(row["fine"]),
                FAMILIES.index(row["set"][:-len(MEAN)]) if mean else len(FAMILIES))
    return (0, row["set"], row["run"])


def complete_phases(histories, committed, base, run):
    """True where every grid phase of base the committed table names (and
    the unshifted set) has its history here: a phase mean of fewer members
    would replace the committed one with a different mean"""
    names = {r["set"] for r in committed if r["run"] == run}
    members = [base] + [f"{base}-{p}" for p in ALL_PHASES if f"{base}-{p}" in names]
    return all((n, run) in histories for n in members)


def family_stats(rows, detachRows, bases, fine="upstream", phases=None, phaseReference=None):
    """Per resolution of a family (bases, coarse to fine): the grid phases
    run (those named in phases only, "" the unshifted one, where given), the
    mean and sample standard deviation of the fine's x at 0.5, 1 and 2 ms and
    of its detachment time, from each set's own row (committed or fresh).
    phaseReference ({cells: base}): a family whose level ran fewer phases
    than the reference's has its x means carried to the reference's phases
    (phase_carried)"""
    out = []
    for base in bases:
        members = [base + suffix for suffix in [""] + [f"-{p}" for p in ALL_PHASES]
                   if phases is None or suffix.lstrip("-") in phases]
        points = [r for r in rows if r["set"] in members and r["run"] == "attractive"
                  and r["fine"] == fine]
        times = [float(r["t_detach_ms"]) for r in detachRows if r["set"] in members
                 and r["run"] == "attractive" and r["fine"] == fine and r.get("t_detach_ms")]
        if not points:
            continue
        cells = set_settings(base)["cells"]
        row = {"set": base, "cells": cells,
               "tangentialCutoff": set_settings(base)["tangentialCutoff"],
               "phases": len(points)}
        for time in TIMES:
            key = f"dx_{time * 1e3:g}ms_um"
            m, std = mean_std([float(r[key]) for r in points])
            if phaseReference and cells in phaseReference:
                m *= phase_carried(rows, points, base, phaseReference[cells], key, fine)
            row[key], row[key.replace("dx_", "std_")] = round(m, 5), std and round(std, 5)
        if len(times) == len(points):
            m, std = mean_std(times)
            row["t_detach_ms"], row["std_t_detach_ms"] = round(m, 5), std and round(std, 5)
        out.append(row)
    return out


def phase_carried(rows, points, base, referenceBase, key, fine="upstream"):
    """deficitModel.phase_carried of key's mean over points (the rows of
    base's grid phases that ran)"""
    x = {r["set"]: float(r[key]) for r in rows if r["run"] == "attractive"
         and r["fine"] == fine and r.get(key) not in ("", None)}
    return deficitModel.phase_carried(x, [r["set"][len(base):] for r in points], referenceBase,
                                      [""] + [f"-{p}" for p in ALL_PHASES])


def family_converged(stats):
    """The Richardson value of a family's phase means at its three finest
    resolutions (family_stats; 8, 12 and 16 cells per diameter but for a
    family with a fourth), x at 0.5, 1 and 2 ms and the detachment time,
    each with its uncertainty: the GCI plus the finest's grid-phase noise
    (finest_noise); [] without three"""
    if len(stats) < 3:
        return []
    stats = stats[-3:]
    cells = tuple(r["cells"] for r in stats)
    row = {"set": "converged", "cells": None, "tangentialCutoff": stats[0]["tangentialCutoff"],
           "phases": "/".join(str(r["phases"]) for r in stats)}
    for key, std, uncertaintyKey, _ in CONVERGED:
        if any(r.get(key) is None for r in stats):
            continue
        p, value, uncertainty = richardson(*[r[key] for r in stats], cells=cells)
        noise = finest_noise([r.get(std) for r in stats], [r["phases"] for r in stats])
        row[key] = round(value, 5)
        row[uncertaintyKey] = round(uncertainty + noise, 5)
        row["order_" + key] = p and round(p, 3)
    return [row]


def richardson_curve(limit, f16, p, cells):
    """The value the Richardson fit of order p through the 16-cell value f16
    gives at cells per diameter: limit + (f16 - limit) (16/cells)^p"""
    return limit + (f16 - limit) * (16.0 / cells) ** p


def resolved_order(f12, f16, f20, noise16, noise20, cells=(12, 16, 20)):
    """observed_order of the three where they converge monotonically and the
    finest step is larger than its noise, that of the difference of the two
    finest phase means (noise16, noise20: twice the standard error of each);
    None otherwise (a step inside the noise sets no order: its ratio to the
    step before can be anything the noise allows)"""
    if abs(f20 - f16) <= math.hypot(noise16, noise20):
        return None
    return observed_order(f12, f16, f20, cells)


def finer_level_rows(stats):
    """The fourth level's test of the family's extrapolation (family_stats
    of the family and FINER_BASE: 8, 12, 16 and 20 cells per diameter), per
    converged quantity: the value 8, 12 and 16 predict at 20 cells (their
    Richardson value plus the 16-cell error scaled by (16/20)^p), the 20-cell
    phase mean with its grid-phase noise (finest_noise), the order and
    Richardson value of 12, 16 and 20 with their uncertainty (resolved_order;
    otherwise the finest, and no distance from it),
    and the 16 against the 20-cell value; [] without the four levels"""
    if [r["cells"] for r in stats] != [8, 12, 16, 20]:
        return []
    out = []
    for key, std, _, label in CONVERGED:
        values = [r.get(key) for r in stats]
        if None in values:
            continue
        p, limit, _ = richardson(*values[:3])
        stds, counts = [r.get(std) for r in stats], [r["phases"] for r in stats]
        noise = finest_noise(stds, counts)
        q = resolved_order(*values[1:], finest_noise(stds[:3], counts[:3]), noise)
        limit20, gci = extrapolate(*values[1:], q, cells=(12, 16, 20))
        predicted = None if p is None else richardson_curve(limit, values[2], p, 20.0)
        out.append({"quantity": label, "value8": values[0], "value12": values[1],
                    "value16": values[2], "value20": values[3], "phases20": stats[3]["phases"],
                    "phaseNoise20": round(noise, 5), "order_8_12_16": p and round(p, 3),
                    "predicted20": predicted and round(predicted, 5),
                    "measuredMinusPredicted": predicted and round(values[3] - predicted, 5),
                    "order_12_16_20": q and round(q, 3), "extrapolated_12_16_20": round(limit20, 5),
                    "uncertainty_12_16_20": round(gci + noise, 5),
                    "relative_16_vs_20": round(relative(values[2], values[3]), 4),
                    "relative_20_vs_extrapolated":
                        q and round(relative(values[3], limit20), 4)})
    return out


# The reference: the reference family's three finest levels (12, 16 and 20
# cells per diameter) fitted at first order on 1/cells, grid phase by grid
# phase, and averaged over the phases. First order is the order of what
# sets x at 2 ms as the cell shrinks: the pocket's lift-off resistance
# (liftOff.py: order 1.06 from 8, 12 and 16 cells per diameter), to whose
# -3.6th power x at 2 ms answers (deficitModel.py). The Richardson value of
# 8, 12 and 16 (richardson.csv, order 2.1) takes for the asymptote the
# coarse levels' curvature, where the held drag's deficit (order 1.8, x as
# its 3.9th power) still weighs as much as the resistance's; it lies above
# every level estimate of the deficit model, which lie about the
# first-order limit.
# The reference's uncertainty is the phases' noise plus the largest
# distance of those estimates from it (model_form)
FINEST_BASES = CALIBRATED_BASES[1:] + (FINER_BASE,)
REFERENCE_ORDER = 1.0


def first_order_limit(values, cells):
    """The least-squares line of values on 1/cells: its value at 1/cells = 0
    and its largest residual"""
    xs = [1.0 / c for c in cells]
    mx, my = sum(xs) / len(xs), sum(values) / len(values)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, values)) / \
        sum((x - mx) ** 2 for x in xs)
    limit = my - slope * mx
    return limit, max(abs(limit + slope * x - y) for x, y in zip(xs, values))


def phase_first_order(value, mirrored):
    """first_order_limit over FINEST_BASES at each grid phase all three
    have (value(name): the set's quantity, None where it has none): the mean
    of the phases' limits, its noise (twice the standard error over the
    distinct phases: a mirror image's run, mirrored(name), is not a second
    sample), the largest residual of the phase means' line and the counts;
    None without two distinct phases"""
    cells = [set_settings(b)["cells"] for b in FINEST_BASES]
    limits, distinct, means = [], [], [[] for _ in cells]
    for suffix in [""] + [f"-{p}" for p in ALL_PHASES]:
        names = [b + suffix for b in FINEST_BASES]
        values = [value(n) for n in names]
        if None in values:
            continue
        limit, _ = first_order_limit(values, cells)
        limits.append(limit)
        if not any(mirrored(n) for n in names):
            distinct.append(limit)
        for k, v in enumerate(values):
            means[k].append(v)
    if len(distinct) < 2:
        return None
    _, std = mean_std(distinct)
    _, residual = first_order_limit([sum(m) / len(m) for m in means], cells)
    return {"limit": sum(limits) / len(limits),
            "noise": 2.0 * std / math.sqrt(len(distinct)), "largestResidual": residual,
            "phases": len(limits), "distinctPhases": len(distinct)}


def first_order_rows(rows, detachRows, reference, fine="upstream"):
    """Per converged quantity (CONVERGED) of a fine: phase_first_order of
    its table values, and the Richardson value of 8, 12 and 16 (reference,
    family_converged's row) with the distance from it"""
    cells = [set_settings(b)["cells"] for b in FINEST_BASES]
    mirrored = {r["set"] for r in rows if r.get("mirrorOf")}
    out = []
    for key, _, uncertaintyKey, label in CONVERGED:
        source = detachRows if key == "t_detach_ms" else rows
        value = {r["set"]: float(r[key]) for r in source if r["run"] == "attractive"
                 and r["fine"] == fine and r.get(key) not in (None, "")}
        fit = phase_first_order(value.get, mirrored.__contains__)
        if fit is None:
            continue
        row = {"quantity": label, "fine": fine, "cells": "/".join(str(c) for c in cells),
               "phases": fit["phases"], "distinctPhases": fit["distinctPhases"],
               "limit": round(fit["limit"], 5), "noise": round(fit["noise"], 5),
               "largestResidual": round(fit["largestResidual"], 5)}
        if reference and reference.get(key) is not None:
            ref, unc = reference[key], reference[uncertaintyKey]
            row.update({"richardson": ref, "richardsonUncertainty": unc,
                        "distanceFromRichardson": round(relative(fit["limit"], ref), 4),
                        "withinRichardson": abs(fit["limit"] - ref) <= unc})
        out.append(row)
    return out


def model_form(firstOrder, deficits):
    """The first-order limit's model uncertainty, relative to it: the
    largest distance of the deficit model's level estimates (deficitModel's
    rows of the levels with several grid phases, each an estimate of the
    converged x at 2 ms from other measurements: the pocket's lift-off
    resistance and its held drag) from the upstream fine's limit at 2 ms;
    None without either"""
    limit = next((r["limit"] for r in firstOrder
                  if r["quantity"] == "2ms" and r["fine"] == "upstream"), None)
    estimates = [float(r["converged_2ms_um"]) for r in deficits
                 if r["family"] != "model" and int(r["phases"]) > 1]
    if limit is None or not estimates:
        return None
    return max(abs(e - limit) for e in estimates) / limit


def time_model_form(history, fine, modelForm):
    """What modelForm's share of x moves the detachment time by, in s: half
    the time between the crossings of the detachment level by the reference
    history (reference_history's rows) scaled by 1 - modelForm and by
    1 + modelForm; None where either does not cross"""
    points = [(r["time_s"], r["dx_m"]) for r in history if r["fine"] == fine]
    crossings = [crossing_time({"time": [t for t, _ in points],
                                fine: [scale * x for _, x in points]}, fine)
                 for scale in (1.0 - modelForm, 1.0 + modelForm)]
    return None if None in crossings else 0.5 * (crossings[0] - crossings[1])


def reference_rows(firstOrder, modelForm, rows, history):
    """The study's reference, the first-order limits (first_order_rows, each
    fine): x at 0.5, 1 and 2 ms shaped as richardson_rows' (extrapolated_um,
    order, phaseNoise_um, uncertainty_um: the noise plus modelForm's share
    of the value) with the paper's setting's error beside, and the
    detachment time as detachment_time_rows' (set "reference"; the noise
    plus what modelForm moves the reference history's crossing by,
    time_model_form)"""
    paper = {(r["fine"], key): float(r[key]) for r in rows if r["set"] == PAPER
             and r["run"] == "attractive" for key, *_ in CONVERGED[:-1]
             if r.get(key) not in (None, "")}
    xRows, tRows = [], []
    for r in firstOrder:
        common = {"run": "attractive", "fine": r["fine"], "cells": r["cells"],
                  "phases": r["phases"], "order": REFERENCE_ORDER}
        band = r["noise"] + modelForm * r["limit"]
        if r["quantity"] == "tDetach":
            shift = time_model_form(history, r["fine"], modelForm)
            tRows.append({"set": "reference", **common, "t_detach_ms": r["limit"],
                          "phaseNoise_ms": r["noise"],
                          "modelForm_ms": None if shift is None else round(shift * 1e3, 5),
                          "uncertainty_ms": None if shift is None
                          else round(r["noise"] + shift * 1e3, 5)})
            continue
        key = f"dx_{r['quantity']}_um"
        row = {**common, "time_ms": float(r["quantity"][:-2]), "extrapolated_um": r["limit"],
               "phaseNoise_um": r["noise"], "modelForm_um": round(modelForm * r["limit"], 5),
               "uncertainty_um": round(band, 5), "largestResidual_um": r["largestResidual"],
               "distinctPhases": r["distinctPhases"], "richardson_um": r.get("richardson"),
               "richardsonUncertainty_um": r.get("richardsonUncertainty")}
        if (r["fine"], key) in paper:
            row["paperSetting_um"] = paper[(r["fine"], key)]
            row["paperSettingError"] = round(relative(paper[(r["fine"], key)], r["limit"]), 4)
        xRows.append(row)
    return xRows, tRows


def paired_step(rows, coarse, fine_base, run="attractive", fine="upstream"):
    """x at 2 ms of the base coarse against fine_base phase by phase
    (convergence.csv's rows): the mean relative difference over the phases
    both have (as the phase means weight them) and its noise, twice the
    standard error over the distinct phases (a mirror image's run is not a
    second sample); None without two distinct phases"""
    by_set = {r["set"]: r for r in rows if r["run"] == run and r["fine"] == fine
              and r["dx_2ms_um"] not in ("", None)}
    diffs, distinct = [], []
    for suffix in [""] + [f"-{phase}" for phase in ALL_PHASES]:
        a, b = by_set.get(coarse + suffix), by_set.get(fine_base + suffix)
        if a is None or b is None:
            continue
        diff = float(a["dx_2ms_um"]) / float(b["dx_2ms_um"]) - 1.0
        diffs.append(diff)
        if not b.get("mirrorOf"):
            distinct.append(diff)
    if len(distinct) < 2:
        return None
    _, std = mean_std(distinct)
    return sum(diffs) / len(diffs), 2.0 * std / math.sqrt(len(distinct))


def paired_goal_fields(rows):
    """The resolution steps of the goals on x at 2 ms, phase by phase
    (paired_step): the grid phase's scatter cancels where the phases'
    pattern repeats from level to level, so the step's noise is that of the
    differences, not of the two means"""
    out = {}
    for key, coarse, fine_base in (("12 vs 16, x at 2 ms", BASES[1], BASES[2]),
                                   ("16 vs 20, x at 2 ms", BASES[2], FINER_BASE)):
        step = paired_step(rows, coarse, fine_base)
        if step is not None:
            out[key] = {"pairedMean": round(step[0], 4), "pairedNoise": round(step[1], 4),
                        "pairedResolved": abs(step[0]) > step[1]}
    return out


def with_paired_steps(goalsDict, rows):
    """goalsDict with paired_goal_fields added to its entries"""
    for key, fields in paired_goal_fields(rows).items():
        if key in goalsDict:
            goalsDict[key].update(fields)
    return goalsDict


def finer_goals(finerRows):
    """The goals the fourth level measures (finer_level_rows): 16 against 20
    cells and 20 against the Richardson value of 12, 16 and 20, on x at 2 ms
    and the detachment time, each with the 20-cell phase mean's relative
    grid-phase noise"""
    out = {}
    for row in finerRows:
        if row["quantity"] not in ("2ms", "tDetach"):
            continue
        name = "x at 2 ms" if row["quantity"] == "2ms" else "detachment time"
        noise = row["phaseNoise20"] / row["value20"]
        for key, column in ((f"16 vs 20, {name}", "relative_16_vs_20"),
                            (f"20 vs extrapolated (12, 16, 20), {name}",
                             "relative_20_vs_extrapolated")):
            measured = row[column]
            if measured is None:
                # No order from 12, 16 and 20: no extrapolated value to be near
                continue
            out[key] = {"measured": measured, "goal": GOAL, "met": measured <= GOAL,
                        "phaseNoise": round(noise, 4),
                        "demonstrated": measured <= GOAL and noise <= GOAL}
    return out


def plot_finer_level(stats, path):
    """x at 2 ms and the detachment time against 1/N: the four levels'
    phase means with their phases' scatter, and the Richardson curve of 8,
    12 and 16 continued to 20 cells and to the limit"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    converged = family_converged(stats[:3])[0]
    for ax, (key, std, uncertaintyKey, label) in zip(axes, (CONVERGED[2], CONVERGED[3])):
        cells = [r["cells"] for r in stats]
        values = [r[key] for r in stats]
        # One phase: the scatter of the next coarser level's phases
        errors = [r.get(std) or (stats[k - 1].get(std) or 0.0 if k else 0.0)
                  for k, r in enumerate(stats)]
        several = [r["phases"] > 1 for r in stats]
        for kind, marker, text in ((True, "o", "phase mean, +- one phase's standard deviation"),
                                   (False, "s", "one phase, +- the coarser level's")):
            pick = [k for k in range(len(stats)) if several[k] == kind]
            if pick:
                ax.errorbar([1.0 / cells[k] for k in pick], [values[k] for k in pick],
                            yerr=[errors[k] for k in pick], fmt=marker, capsize=3, label=text)
        if converged.get(key) is not None:
            ax.errorbar([0.0], [converged[key]], yerr=[converged[uncertaintyKey]], fmt="*",
                        color="k", capsize=3, label="the Richardson value (8, 12, 16)")
        p, limit, _ = richardson(*values[:3])
        if p is not None:
            n = [8.0 + 0.25 * k for k in range(4 * 48 + 1)]
            ax.plot([1.0 / m for m in n] + [0.0],
                    [richardson_curve(limit, values[2], p, m) for m in n] + [limit],
                    "-", label=f"8, 12, 16: Richardson, order {p:.2f}")
        ax.set_xlim(left=-0.005)
        ax.set_xlabel("1 / cells per diameter")
        ax.set_ylabel("x at 2 ms [um]" if label == "2ms" else "detachment time [ms]")
        ax.legend(fontsize=8)
    fig.suptitle("Detachment (attractive, upstream fine), lbmDem TRT, corrected lubrication: "
                 "the fourth level", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def paired_difference(rows, changed, base, key="dx_2ms_um", fine="upstream"):
    """The set changed against the set base at the same grid phase (the
    unshifted sets and each -phaseK both have), relative to base: the mean
    and sample standard deviation over the pairs. A pair shares its cells'
    coverage, so the grid-phase scatter, which is most of a single run's
    uncertainty, largely cancels in it"""
    def value(name):
        return next((float(r[key]) for r in rows if r["set"] == name and r["run"] == "attractive"
                     and r["fine"] == fine and r.get(key) not in (None, "")), None)
    diffs = []
    for suffix in [""] + [f"-{p}" for p in ALL_PHASES]:
        a, b = value(changed + suffix), value(base + suffix)
        if a is not None and b is not None:
            diffs.append((a - b) / b)
    if not diffs:
        return {}
    m, std = mean_std(diffs)
    return {"pairs": len(diffs), "pairedDifference": round(m, 4),
            "std_pairedDifference": std and round(std, 4),
            "worstPairedDifference": round(max(diffs, key=abs), 4)}


#: The settings compared pair by pair (paired_difference): each changed set
#: against its base, at 2 ms and on the detachment time
PAIRS = ([(c, c.replace("-tangential0.15", "")) for c in CALIBRATED_BASES]
         + [("lbm-trt-corrected-8-tau0.6", "lbm-trt-corrected-8"),
            ("lbm-trt-corrected-8-tau1.5", "lbm-trt-corrected-8"),
            ("lbm-trtNT1-corrected-8-tau0.6", "lbm-trt-corrected-8"),
            ("lbm-trtNT1-corrected-8-tau1.5", "lbm-trt-corrected-8"),
            ("lbm-bgk-corrected-8", "lbm-trt-corrected-8"),
            ("lbm-bgk-paper-8", "lbm-trt-corrected-8"),
            ("lbm-trt-corrected-8-widened0.4", "lbm-trt-corrected-8-tangential0.15"),
            ("lbm-trt-corrected-12-widened0.4", "lbm-trt-corrected-12-tangential0.15")]
         + [(c, c.replace("-tangential0.15", "")) for c in FOAM_CALIBRATED]
         + [(FOAM_WIDENED[0], "foam-corrected-8-tangential0.15")]
         + [(c, base) for c, (base, _, _) in FOAM_STEP_SETS.items()]
         + [(c, base) for c, (base, _, step) in INERTIA_SETS.items() if step is None]
         + [(c, c.replace("-tangential0.3", "")) for c in PAIR_TANGENTIAL_BASES])


def paired_rows(rows, detachRows):
    """paired_difference of each PAIRS entry on x at 2 ms and on the
    detachment time"""
    out = []
    for changed, base in PAIRS:
        x = paired_difference(rows, changed, base)
        t = paired_difference(detachRows, changed, base, key="t_detach_ms")
        if x:
            out.append({"set": changed, "base": base, "pairs": x["pairs"],
                        "difference_2ms": x["pairedDifference"],
                        "std_difference_2ms": x["std_pairedDifference"],
                        "worst_difference_2ms": x["worstPairedDifference"],
                        "difference_tDetach": t.get("pairedDifference"),
                        "std_difference_tDetach": t.get("std_pairedDifference"),
                        "worst_difference_tDetach": t.get("worstPairedDifference")})
    return out


#: The tau spread's goal, per partial-cell weighting: tau 0.6 (and 1.5)
#: against tau 1 at 8 cells per diameter, pair by pair (the grid phase's
#: scatter, 12% of a single run, would otherwise hide a 5% goal)
TAU_PAIRS = {"lbm-trt-corrected-8-tau0.6": ("0.6", "Noble and Torczynski's weighting"),
             "lbm-trtNT1-corrected-8-tau0.6": ("0.6", "Noble and Torczynski's tau-1 cells"),
             "lbm-trtNT1-corrected-8-tau1.5": ("1.5", "Noble and Torczynski's tau-1 cells")}


def tau_goals(pairedRows):
    """The tau spread's goals from the paired table (paired_rows): the worst
    pair's difference on x at 2 ms and on the detachment time"""
    out = {}
    for row in pairedRows:
        tau, label = TAU_PAIRS.get(row["set"], (None, None))
        for key, column in (("x at 2 ms", "worst_difference_2ms"),
                            ("detachment time", "worst_difference_tDetach")):
            if label is None or row.get(column) in (None, ""):
                continue
            worst = abs(float(row[column]))
            out[f"tau {tau} vs 1 at 8 cells, {label}, {key}"] = {
                "measured": worst, "goal": GOAL, "met": worst <= GOAL,
                "pairs": int(row["pairs"])}
    return out


def carried_goals(pairedRows):
    """The committed goals.json with its tau entries from the paired table:
    those need no family histories"""
    path = os.path.join(RESULTS, "goals.json")
    committed = {}
    if os.path.exists(path):
        with open(path) as f:
            committed = {k: v for k, v in json.load(f).items() if not k.startswith("tau ")}
    return {**committed, **tau_goals(pairedRows)}


def tangential_rows(rows, detachRows, referenceRows, pairedRows):
    """The 0.5-cell family against the calibrated tangential cut-off's
    (CALIBRATED_BASES, the study's family) at each resolution, each with its
    error at 2 ms from the study's reference (referenceRows) and
    the calibrated sets' paired difference (pairedRows, paired_rows)"""
    ref = next((r for r in referenceRows if r["run"] == "attractive"
                and r["fine"] == "upstream" and float(r["time_ms"]) == TIMES[-1] * 1e3), None)
    out = []
    for bases in (HALF_CELL_BASES, CALIBRATED_BASES):
        stats = family_stats(rows, detachRows, bases)
        out += stats + family_converged(stats)
    for row in out:
        pair = next((p for p in pairedRows if p["set"] == row["set"]), None)
        if row["set"] in CALIBRATED_BASES and pair is not None:
            row.update({"pairs": pair["pairs"], "pairedDifference_2ms": pair["difference_2ms"],
                        "std_pairedDifference_2ms": pair["std_difference_2ms"]})
    paired = [r.get("pairedDifference_2ms") for r in out if r["set"] in CALIBRATED_BASES]
    converged = next((r for r in out if r["set"] == "converged"
                      and r["tangentialCutoff"] == 0.15), None)
    if converged is not None and len(paired) == 3 and None not in paired:
        # Do the two families meet as the cell shrinks? The paired
        # difference's own Richardson value (0 where they do)
        p, value, uncertainty = richardson(*paired)
        converged.update({"pairedDifference_2ms": round(value, 4),
                          "uncertainty_pairedDifference_2ms": round(uncertainty, 4),
                          "order_pairedDifference_2ms": p and round(p, 3)})
    for row in out:
        if ref is not None:
            value = float(ref["extrapolated_um"])
            row["reference_2ms_um"] = round(value, 5)
            row["referenceUncertainty_2ms_um"] = round(float(ref["uncertainty_um"]), 5)
            row["error_2ms"] = round((row["dx_2ms_um"] - value) / value, 4)
    return out


def method_family_rows(rows, detachRows):
    """Each method's family (METHOD_FAMILIES) resolution by resolution
    (family_stats, the upstream fine) with its own Richardson value
    (family_converged); resolvedDemFoam's converged row also carries its
    difference from the lattice's, relative to the lattice's, with the two
    uncertainties' sum: two discretisations converging to one answer (or
    not); so does the superposition operator's"""
    out = []
    referenceLevels = {set_settings(b)["cells"]: b for b in CALIBRATED_BASES + (FINER_BASE,)}
    for method, bases in METHOD_FAMILIES.items():
        stats = family_stats(rows, detachRows, bases, phaseReference=(
            referenceLevels if method in SCENE_FITTED else None))
        out += [{"method": method, **r} for r in stats + family_converged(stats)]
    converged = {r["method"]: r for r in out if r["set"] == "converged"}
    lbm = converged.get("lbm")
    for other in (r for method, r in converged.items() if lbm and method != "lbm"):
        for key, _, uncertainty, name in CONVERGED:
            if key in lbm and key in other:
                other["differenceFromLbm_" + name] = round((other[key] - lbm[key]) / lbm[key], 4)
                other["combinedUncertainty_" + name] = round(
                    (other[uncertainty] + lbm[uncertainty]) / lbm[key], 4)
    return out


def reference_bands(referenceRows, detachRows):
    """The upstream fine's reference x at 2 ms and detachment time, each as
    (value, uncertainty); None where the table has none"""
    x = next(((r["extrapolated_um"], r["uncertainty_um"]) for r in referenceRows
              if r["fine"] == "upstream" and float(r["time_ms"]) == TIMES[-1] * 1e3), None)
    t = next(((float(r["t_detach_ms"]), float(r["uncertainty_ms"])) for r in detachRows
              if r["set"] == "reference" and r["fine"] == "upstream"
              and r.get("uncertainty_ms") not in (None, "")), None)
    return x, t


def plot_method_families(rows, reference, path):
    """x at 2 ms and the detachment time against resolution for each
    method's own family, with each one's converged value and uncertainty,
    and the reference's (reference: (value, uncertainty) of each, None
    where it has none)"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.3))
    labels = {"lbm": "lbmDem, TRT, the case's law (the reference family)",
              "foam": "resolvedDemFoam, its own calibration",
              "lbmSuperposition": "lbmDem superposition, its own calibration",
              "lbmPocket": "lbmDem with the pocket term, the case's law"}
    for (method, label), colour, offset in zip(labels.items(), ("C0", "C3", "C2", "C4"),
                                               (-0.1, 0.1, 0.2, -0.2)):
        family = [r for r in rows if r["method"] == method and r["cells"]]
        converged = next((r for r in rows if r["method"] == method and r["set"] == "converged"),
                         None)
        for ax, (key, std, uncertainty, _) in zip(axes, (CONVERGED[-2], CONVERGED[-1])):
            pts = [r for r in family if r.get(key) is not None]
            ax.errorbar([r["cells"] + offset for r in pts], [r[key] for r in pts],
                        yerr=[r.get(std) or 0.0 for r in pts], fmt="o-", color=colour,
                        capsize=3, label=f"{label} "
                                         f"({'/'.join(str(r['phases']) for r in pts)} phases)")
            if converged is not None and converged.get(key) is not None:
                value, err = converged[key], converged[uncertainty]
                ax.axhspan(value - err, value + err, color=colour, alpha=0.15,
                           label=f"{label.split(',')[0]}'s Richardson value "
                                 f"{value:.3g} +- {err:.2g}")
    for ax, band in zip(axes, reference):
        if band is not None:
            for edge in (band[0] - band[1], band[0] + band[1]):
                ax.axhline(edge, color="k", ls="--", lw=0.8)
            ax.axhline(band[0], color="k", lw=1.2,
                       label=f"the reference (first order, 12/16/20) {band[0]:.3g} +- {band[1]:.2g}")
    save_resolution_panels(fig, axes, "Detachment (attractive): each method's own convergence, "
                           "grid-phase mean +- standard deviation", path)


def save_resolution_panels(fig, axes, title, path):
    """The two panels over resolution, x at 2 ms and the detachment time,
    labelled, and the figure written to path"""
    axes[0].set_ylabel("upstream fine's x at 2 ms [um]")
    axes[1].set_ylabel("detachment time (x = 0.25 um) [ms]")
    for ax in axes:
        ax.set_xlabel("cells per diameter")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def plot_paired(ax, rows):
    """The calibrated cut-off against 1/2 cell at the same grid phases, per
    resolution, with its Richardson value"""
    pts = [r for r in rows if r["set"] in CALIBRATED_BASES and "pairedDifference_2ms" in r]
    ax.errorbar([r["cells"] for r in pts], [100 * r["pairedDifference_2ms"] for r in pts],
                yerr=[100 * (r.get("std_pairedDifference_2ms") or 0.0) for r in pts],
                fmt="o-", color="C1", capsize=3,
                label="0.15 against 1/2 cell, same grid phases (" +
                      "/".join(str(r["pairs"]) for r in pts) + " pairs)")
    converged = next((r for r in rows if r["set"] == "converged"
                      and "uncertainty_pairedDifference_2ms" in r), None)
    if converged is not None:
        value, err = (100 * converged[k] for k in ("pairedDifference_2ms",
                                                   "uncertainty_pairedDifference_2ms"))
        ax.axhspan(value - err, value + err, color="C1", alpha=0.2,
                   label=f"Richardson: {value:+.1f} +- {err:.1f}%")
    ax.axhline(0.0, color="0.5", lw=0.6)
    ax.set_xlabel("cells per diameter")
    ax.set_ylabel("paired difference of x at 2 ms [%]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)


def plot_tangential(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.3))
    plot_paired(axes[2], rows)
    axes = axes[:2]
    for cutoff, colour, offset in ((0.5, "C0", -0.1), (0.15, "C1", 0.1)):
        family = [r for r in rows if r["tangentialCutoff"] == cutoff and r["cells"]]
        for ax, key, std in zip(axes, ("dx_2ms_um", "t_detach_ms"),
                                ("std_2ms_um", "std_t_detach_ms")):
            pts = [r for r in family if r.get(key) is not None]
            ax.errorbar([r["cells"] + offset for r in pts], [r[key] for r in pts],
                        yerr=[r.get(std) or 0.0 for r in pts],
                        fmt="o-", color=colour, capsize=3,
                        label=f"tangential cut-off {cutoff:g} cells "
                              f"({'/'.join(str(r['phases']) for r in pts)} phases)")
    if rows and "reference_2ms_um" in rows[0]:
        ref, err = rows[0]["reference_2ms_um"], rows[0]["referenceUncertainty_2ms_um"]
        axes[0].axhspan(ref - err, ref + err, color="0.85",
                        label="the reference (first order over 12, 16 and 20 cells)")
    save_resolution_panels(fig, axes, "Detachment (TRT, corrected lubrication, tau 1): phase mean "
                           "+- standard deviation", path)


def read_histories(runs):
    histories = {}
    for name in SETS:
        for run in runs:
            h = read_history(name, run)
            if h is not None:
                histories[(name, run)] = h
    return histories


def reference(rows, detachRows, deficits, histories, run="attractive"):
    """The study's reference (reference_rows: its x rows and its detachment
    time rows), its history (reference_history) and its relative model
    uncertainty (model_form, 0 without the deficit model's table)"""
    firstOrder = []
    for fine in FINES:
        richardson = family_converged(family_stats(rows, detachRows, CALIBRATED_BASES, fine))
        firstOrder += first_order_rows(rows, detachRows, richardson[0] if richardson else None,
                                       fine)
    modelForm = model_form(firstOrder, deficits)
    if modelForm is None:
        print("detachmentConvergence: no deficit model (deficitModel.csv); the reference's "
              "uncertainty is its phases' noise alone")
    history = reference_history(histories, modelForm or 0.0, run)
    return reference_rows(firstOrder, modelForm or 0.0, rows, history), history


def analyse(runs):
    histories = read_histories(runs)
    for name, run in list(histories):
        if os.path.isdir(os.path.join(RESULTS, name, run)):
            archive(name, run)
    committed = {f: read_committed(f) for f in ("convergence.csv", "detachmentTime.csv",
                                                "richardson.csv")}
    if not histories and not committed["convergence.csv"]:
        sys.exit("detachmentConvergence: no results under " + RESULTS)
    for base in FAMILIES:
        for run in runs:
            mean = phase_mean(histories, base, run)
            if mean is not None and complete_phases(histories, committed["convergence.csv"],
                                                    base, run):
                histories[(base + MEAN, run)] = mean
    rRows = richardson_rows(histories, runs)
    rows = carried(displacement_rows(histories, runs), committed["convergence.csv"])
    write_csv(os.path.join(RESULTS, "convergence.csv"), rows)
    detachRows = [r for r in carried(detachment_time_rows(histories, runs),
                                     committed["detachmentTime.csv"], table_order)
                  if r["set"] != "reference"]
    deficits = deficitModel.deficit_rows(
        rows, RESULTS, {set_settings(b)["cells"]: b for b in CALIBRATED_BASES + (FINER_BASE,)},
        {set_settings(b)["cells"]: b for b in POCKET_BASES},
        [""] + [f"-{p}" for p in ALL_PHASES])
    if deficits:
        write_csv(os.path.join(RESULTS, "deficitModel.csv"), deficits)
    referenceRows, history = reference(rows, detachRows, deficits, histories)
    write_csv(os.path.join(RESULTS, "reference.csv"), referenceRows[0])
    detachRows += referenceRows[1]
    write_csv(os.path.join(RESULTS, "detachmentTime.csv"), detachRows)
    referenceRows = referenceRows[0]
    paired = paired_rows(rows, detachRows)
    write_csv(os.path.join(RESULTS, "pairedDifference.csv"), paired)
    tangential = tangential_rows(rows, detachRows, referenceRows, paired)
    write_csv(os.path.join(RESULTS, "tangentialCutoff.csv"), tangential)
    plot_tangential(tangential, os.path.join(RESULTS, "tangentialCutoff.png"))
    families = method_family_rows(rows, detachRows)
    write_csv(os.path.join(RESULTS, "methodConvergence.csv"), families)
    plot_method_families(families, reference_bands(referenceRows, detachRows),
                         os.path.join(RESULTS, "methodConvergence.png"))
    # Every level at the grid phases the fourth has (a phase mean over other
    # phases would differ by the phases' scatter, not by the resolution)
    finest = {r["set"][len(FINER_BASE):].lstrip("-") for r in rows
              if r["set"] == FINER_BASE or r["set"].startswith(FINER_BASE + "-phase")}
    finerStats = family_stats(rows, detachRows, CALIBRATED_BASES + (FINER_BASE,), phases=finest)
    finer = finer_level_rows(finerStats)
    if finer:
        write_csv(os.path.join(RESULTS, "finerLevel.csv"), finer)
        plot_finer_level(finerStats, os.path.join(RESULTS, "finerLevel.png"))
    if not rRows:
        print("detachmentConvergence: the family's histories are not all here; its "
              "converged values (richardson.csv, reference_*.csv, goals.json but its "
              "tau entries, speedAccuracy.*, convergence.png) are kept as committed")
        write_goals(with_paired_steps({**carried_goals(paired), **finer_goals(finer)}, rows))
        print("Results: " + RESULTS)
        return
    write_csv(os.path.join(RESULTS, "richardson.csv"), rRows)
    if history:
        write_csv(os.path.join(RESULTS, "reference_attractive.csv"), history)
    speed = speed_accuracy_rows(rows, referenceRows, families, "attractive")
    if speed:
        write_csv(os.path.join(RESULTS, "speedAccuracy.csv"), speed)
        plot_speed_accuracy(speed, os.path.join(RESULTS, "speedAccuracy.png"))
    write_goals(with_paired_steps({**goals(histories, rRows, referenceRows, detachRows, paired,
                                           runs), **finer_goals(finer)}, rows))
    plot(histories, history, os.path.join(RESULTS, "convergence.png"))
    print("Results: " + RESULTS)


def write_goals(g):
    """goals.json, and each goal on the terminal"""
    with open(os.path.join(RESULTS, "goals.json"), "w") as f:
        json.dump(g, f, indent=2)
    for key, v in g.items():
        shown = ""
        if "demonstrated" in v and v["met"] and not v["demonstrated"]:
            shown = f", not shown: below the finest's grid-phase noise {v['phaseNoise']:.3f}"
        if "pairedMean" in v:
            shown += (f"; phase by phase {v['pairedMean']:+.4f} +- {v['pairedNoise']:.4f}"
                      f"{'' if v['pairedResolved'] else ' (inside its noise)'}")
        print(f"{key}: {v['measured']:.4f} (goal {v['goal']}) "
              f"{'met' if v['met'] else 'NOT met'}{shown}")


def main():
    parser = argparse.ArgumentParser(prog="convergence/run", description=__doc__.split("\n")[0])
    parser.add_argument("-sets", default=" ".join(SETS))
    parser.add_argument("-runs", default="attractive noLubrication")
    parser.add_argument("-end", type=float, default=2e-3)
    parser.add_argument("-analyse-only", action="store_true")
    parser.add_argument("-run-only", action="store_true",
                        help="run the sets and leave the analysis to a later -analyse-only")
    parser.add_argument("-np", type=int, default=1,
                        help="processes of each resolvedDemFoam run (lbmDem takes its threads "
                             "from OMP_NUM_THREADS)")
    parser.add_argument("-list", action="store_true")
    args = parser.parse_args()
    if args.list:
        for name, s in SETS.items():
            print(name, s)
        return
    sets, runs = args.sets.split(), args.runs.split()
    for name in sets:
        if name not in SETS:
            sys.exit(f"convergence/run: -sets: unknown set '{name}' (-list gives them)")
    os.makedirs(RESULTS, exist_ok=True)
    if not args.analyse_only:
        for name in sets:
            run_set(name, runs, args.end, args.np)
    if not args.run_only:
        analyse(runs)


if __name__ == "__main__":
    main()
