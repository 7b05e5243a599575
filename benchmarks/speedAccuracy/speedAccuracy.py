#!/usr/bin/python3
"""Speed against accuracy of the two methods.

Runs the lattice Boltzmann reference (lbmDem) and the resolved CFD-DEM solver
(resolvedDemFoam) on two fixed-particle cases, each over its settings, and
resolvedDemFoam on a free particle for its DEM sub-steps, and writes the error
and the cost of every run:

  zickHomsy     one fixed sphere in a periodic cube, the simple cubic array at
                solid fraction phi = 0.125, driven by a uniform acceleration g:
                K = rho g L^3 / (6 pi mu a U) (U the superficial velocity, the
                mean over the whole cube) against Zick & Homsy (1982), Table 2,
                K = 4.292 (the value tests/lbm/testImmersedBoundary.cpp and
                tests/openfoam/resolvedDemFoam/zickHomsy.py check against).
  dislodgement  the fixed top particle of the dislodgement scene (paper 4.1,
                tutorials/dislodgement/makeScenes.py, dP = 1 Pa): its drag
                (fhx) and lift (fhy, away from the bed) at the steady end time,
                against the Richardson extrapolation of the reference's finest
                runs (lbmDem, tau = 0.6, bounce-back non-equilibrium, 8/12/16
                cells per diameter; the observed order from the three).
  dislodgementFree  the same with the top particle free (resolvedDemFoam, 8
                cells per diameter): its displacement over 6e-5 s against the
                Richardson extrapolation in the DEM step (lambda of eq (14)
                0.3, 0.1, 0.03, 0.01), the DEM sub-steps' own error.

Settings swept:
  lbmDem           cells per diameter 4, 6, 8, 12, 16 (6 not for dislodgement:
                   its 7 um depth is not a whole number of 0.667 um cells);
                   tau 0.6, 0.8, 1.0, 1.5; the solid collision operator
                   (bounceBackNonEquilibrium, superposition).
  resolvedDemFoam  cells per diameter; the fluid step, as the diffusion number
                   nu dt / dx^2 (the Courant limit maxCo never binds in these
                   creeping flows: the maximum Courant number is recorded per
                   run); the PISO correctors nCorrectors; the DEM sub-steps
                   (through lambda of eq (14)).

Times: every solver runs on one thread (OMP_NUM_THREADS=1). Per run the CSV
holds the CPU time of the solver process (user + system, from getrusage:
the same measure for both methods, and the one the chart uses, because it
hardly changes with the load of a shared machine), the wall time measured
here, and the solver's own figure (lbmDem's summary.json wallTime_s,
resolvedDemFoam's last ExecutionTime). Meshing (blockMesh) is not counted.

Usage: speedAccuracy.py [-quick | -full] [-work DIR] [-results DIR] [-plot]
  (default)  the default set: 95 runs, about 6 min of solver CPU on one core
             (20 min of wall time on a loaded 2-core machine)
  -quick     a smoke set: 11 runs, a few seconds of CPU
  -full      everything: also resolvedDemFoam on the dislodgement case at 16
             cells per diameter (three steps) and lbmDem's superposition
             operator there
  -work      run folders (default build/speedAccuracy under the project)
  -results   output folder (default results/ next to this script)
  -plot      only re-make the chart and summary from results/speedAccuracy.csv
Writes RESULTS/speedAccuracy.csv, speedAccuracy.png, summary.md.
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
sys.path.insert(0, os.path.join(PROJECT, "tutorials", "dislodgement"))
sys.path.insert(0, os.path.join(PROJECT, "tests", "openfoam", "resolvedDemFoam"))
sys.path.insert(0, os.path.join(PROJECT, "bin"))
import makeScenes as dislodgement  # noqa: E402  (the dislodgement scene's one definition)
from caseEdit import set_entry  # noqa: E402  (bin/caseEdit.py)
from foamFields import internal_field, latest_time  # noqa: E402

# Zick & Homsy (1982), Table 2, simple cubic array (as in
# tests/lbm/testImmersedBoundary.cpp and tests/openfoam/resolvedDemFoam/zickHomsy.py)
ZH_PHI, ZH_K = 0.125, 4.292
NU, RHO, RHO_PARTICLE = 1e-6, 1000.0, 2650.0
DIAMETER = 4e-6       # nominal particle diameter [m]: dx = DIAMETER / cells per diameter
ZH_VELOCITY = 1e-4    # target superficial velocity [m/s]: Re = 2 a U / nu = 4e-4
DISLODGEMENT_DP = 1.0  # Pa, the OpenFOAM template's drive (and the tutorials' grid check)
TOP_ID = 0
# DEM sub-step sweep with the top particle free: lambda of eq (14)
FREE_LAMBDAS = (0.3, 0.1, 0.03, 0.01)
PAPER = {"method": "lbmDem", "solidCollision": "bounceBackNonEquilibrium",
         "cellsPerDiameter": 8, "tau": 1.0}
RUN_TIMEOUT = 1200  # s of wall time per run


# ----------------------------------------------------------------------------
# The sets of runs
# ----------------------------------------------------------------------------
def lbm(case, cpd, tau, op="bounceBackNonEquilibrium"):
    return {"case": case, "method": "lbmDem", "solidCollision": op, "cellsPerDiameter": cpd,
            "tau": tau}


def piso_bound(correctors):
    """resolvedDemFoam's diffusion bound of the PISO loop with particles,
    nu dt/dx^2 <= min(n^2, 5 n) for n correctors (its diffusionLimit.H, measured
    on the dislodgement case): the step its adjustTimeStep holds to."""
    return min(correctors**2, 5 * correctors)


def foam(case, cpd, diffusion=None, correctors=4, lam=0.1):
    """diffusion: nu dt/dx^2 of the fixed step; None: the case's default, for
    zickHomsy the solver's own bound for the correctors, for dislodgement the
    template's dt = 1e-6 s (nu dt/dx^2 = 4 at 8 cells per diameter)."""
    if diffusion is None:
        if case == "zickHomsy":
            diffusion = piso_bound(correctors)
        elif case == "dislodgementFree":
            diffusion = NU * 1e-6 / (DIAMETER / cpd)**2  # the template's dt = 1e-6 s
        else:
            diffusion = NU * 1e-6 / (DIAMETER / cpd)**2
    return {"case": case, "method": "resolvedDemFoam", "solidCollision": "", "cellsPerDiameter":
            cpd, "diffusionNumber": diffusion, "nCorrectors": correctors, "lambda": lam}


def run_set(mode):
    taus = [0.6, 0.8, 1.0, 1.5]
    ops = ["bounceBackNonEquilibrium", "superposition"]
    runs = []
    if mode == "quick":
        for cpd in (4, 6):
            runs += [lbm("zickHomsy", cpd, t) for t in (0.6, 1.0)]
            runs.append(lbm("zickHomsy", cpd, 1.0, "superposition"))
            runs.append(foam("zickHomsy", cpd))
        runs += [lbm("dislodgement", cpd, 1.0) for cpd in (4, 8)]
        runs.append(foam("dislodgement", 4))
        runs += [foam("dislodgementFree", 4, lam=lam) for lam in (0.3, 0.1)]
        return runs
    for cpd in (4, 6, 8, 12, 16):
        runs.append(foam("zickHomsy", cpd))
    # At 8 cells per diameter: steps below, at and above the solver's bound
    # min(n^2, 5 n) for n = 2, 4, 8 correctors (4, 16, 40)
    for d in (4, 16, 100, 400):
        for n in (2, 4, 8):
            if (d, n) != (16, 4):  # the default, above
                runs.append(foam("zickHomsy", 8, d, n))
    # 16 cells per diameter only in -full: 80 s of CPU, 5 min of a loaded machine
    for cpd in (4, 8, 12) + ((16,) if mode == "full" else ()):
        runs.append(foam("dislodgement", cpd))
    # At 8 cells per diameter: nu dt/dx^2 = 4, 16, 40 (dt = 1e-6, 4e-6, 1e-5 s)
    for d, n in ((4, 2), (4, 8), (16, 2), (16, 4), (16, 8), (40, 4), (40, 8)):
        runs.append(foam("dislodgement", 8, d, n))
    if mode == "full":
        for d, n in ((4, 4), (16, 8), (40, 8)):  # the default at 16 (dt = 1e-6 s) is D = 16
            runs.append(foam("dislodgement", 16, d, n))
    # DEM sub-steps: lambda of eq (14) 100 times smaller (with every particle
    # fixed the DEM has no step bound: one sub-step whatever lambda)
    runs.append(foam("dislodgement", 8, lam=0.001))
    # ... and with the top particle free, in contact with its pocket (the DEM
    # sub-steps follow eq (14): 8-240 of them per fluid step of 1e-6 s)
    for lam in FREE_LAMBDAS:
        runs.append(foam("dislodgementFree", 8, lam=lam))
    # The lattice last: its dislodgement runs at 16 cells per diameter are
    # the longest of the set
    for op in ops:
        for cpd in (4, 6, 8, 12, 16):
            runs += [lbm("zickHomsy", cpd, t, op) for t in taus]
    for cpd in (4, 8, 12, 16):
        runs += [lbm("dislodgement", cpd, t) for t in taus]
        if cpd < 16 or mode == "full":
            runs += [lbm("dislodgement", cpd, t, "superposition") for t in taus]
    return runs


def run_name(r):
    if r["method"] == "lbmDem":
        op = "bbne" if r["solidCollision"] == "bounceBackNonEquilibrium" else "sup"
        return f"{r['case']}_lbm_{op}_c{r['cellsPerDiameter']}_tau{r['tau']:g}"
    return (f"{r['case']}_foam_c{r['cellsPerDiameter']}_D{r['diffusionNumber']:g}"
            f"_n{r['nCorrectors']}_lambda{r['lambda']:g}")


# ----------------------------------------------------------------------------
# Running one process, timed
# ----------------------------------------------------------------------------
def timed(args, cwd, log, env):
    """Run args in cwd with output to log; (return code, CPU s, wall s)."""
    start = time.time()
    with open(log, "w") as out:
        p = subprocess.Popen(args, cwd=cwd, env=env, stdout=out, stderr=subprocess.STDOUT)
        deadline = start + RUN_TIMEOUT
        while True:
            pid, status, usage = os.wait4(p.pid, os.WNOHANG)
            if pid:
                break
            if time.time() > deadline:
                p.kill()
                pid, status, usage = os.wait4(p.pid, 0)
                break
            time.sleep(0.05)
    wall = time.time() - start
    rc = os.waitstatus_to_exitcode(status)
    return rc, usage.ru_utime + usage.ru_stime, wall


def log_tail(path, n=3):
    try:
        lines = [l for l in open(path, errors="replace").read().splitlines() if l.strip()]
    except OSError:
        return ""
    return " | ".join(lines[-n:])


# ----------------------------------------------------------------------------
# Zick & Homsy geometry
# ----------------------------------------------------------------------------
def zh_geometry(cpd):
    """Cube of n cells per edge, sphere radius a giving phi exactly, body force g
    for the target velocity, and the slowest relaxation time k/nu of the flux
    (k = L^3/(6 pi a K) the array's permeability)."""
    h = DIAMETER / cpd
    n = round(cpd * (math.pi / (6 * ZH_PHI)) ** (1 / 3))
    L = n * h
    a = L * (3 * ZH_PHI / (4 * math.pi)) ** (1 / 3)
    g = 6 * math.pi * RHO * NU * a * ZH_K * ZH_VELOCITY / (RHO * L**3)
    relax = L**3 / (6 * math.pi * a * ZH_K) / NU
    return h, n, L, a, g, relax


def superficial_velocity_vti(path, g, dt):
    """The superficial velocity of an lbmDem .vti file: its mass-weighted
    mean x velocity over every cell, those inside the sphere included, less
    g dt/2, as in tests/lbm/testImmersedBoundary.cpp. The mass flux through a
    cross-section is the mean momentum of the populations; the velocity
    written is Guo's mid-step one, which adds g dt/2 in every cell without
    taking off the covered cells' half-step of friction."""
    import numpy as np
    data = open(path, "rb").read()
    head = data[:data.index(b"<AppendedData")].decode()
    names = re.findall(r'Name="(\w+)" NumberOfComponents="(\d+)" format="appended" '
                       r'offset="(\d+)"', head)
    base = data.index(b"_", data.index(b"<AppendedData")) + 1
    arrays = {}
    for name, comps, offset in names:
        start = base + int(offset)
        size = int(np.frombuffer(data[start:start + 8], dtype="<u8")[0])
        arrays[name] = np.frombuffer(data[start + 8:start + 8 + size], dtype="<f8").reshape(
            -1, int(comps))
    rho, u = arrays["density"][:, 0], arrays["velocity"][:, 0]
    return float((rho * u).sum() / rho.sum()) - 0.5 * g * dt


# ----------------------------------------------------------------------------
# The four kinds of run
# ----------------------------------------------------------------------------
def run_lbm_zick_homsy(r, folder, env):
    h, n, L, a, g, relax = zh_geometry(r["cellsPerDiameter"])
    end = 20 * relax  # e^-20 of the start-up left (measured: lastChange below)
    scene = {
        "description": f"Zick & Homsy simple cubic array, phi = {ZH_PHI}, speedAccuracy",
        "box": {"lo": [0, 0, 0], "hi": [L, L, L],
                "boundaries": ["periodic", "periodic", "periodic"]},
        "material": {"density": RHO_PARTICLE},
        "forces": {"contact": False},
        "particles": [{"id": 0, "radius": a, "position": [L / 2] * 3, "fixed": True}],
        "time": {"end": end},
        "output": {"interval": end / 4, "directory": "."},
        "fluid": {"density": RHO, "viscosity": NU, "spacing": h, "tau": r["tau"],
                  "bodyForce": [g, 0, 0], "vtkInterval": end / 4,
                  "solidCollision": r["solidCollision"]},
    }
    json.dump(scene, open(os.path.join(folder, "scene.json"), "w"), indent=1)
    rc, cpu, wall = timed(["lbmDem", "scene.json"], folder, os.path.join(folder, "log.lbmDem"),
                          env)
    out = lbm_summary(folder, rc, cpu, wall)
    out["cells"] = n**3
    if out["status"] != "ok":
        return out
    vti = sorted(f for f in os.listdir(folder) if f.endswith(".vti"))
    dt = out["timeStep_s"]
    U = superficial_velocity_vti(os.path.join(folder, vti[-1]), g, dt)
    previous = superficial_velocity_vti(os.path.join(folder, vti[-2]), g, dt)
    for f in vti[:-1]:
        os.remove(os.path.join(folder, f))
    out["values"] = {"drag": RHO * g * L**3 / (6 * math.pi * RHO * NU * a * U)}
    out["lastChange"] = abs(U / previous - 1)
    return out


def lbm_summary(folder, rc, cpu, wall):
    out = {"cpu_s": cpu, "wall_s": wall, "status": "ok" if rc == 0 else "failed"}
    path = os.path.join(folder, "summary.json")
    if os.path.exists(path):
        s = json.load(open(path))
        out.update(solverTime_s=s.get("wallTime_s"), steps=s.get("steps"),
                   timeStep_s=s.get("timeStep_s"), demSubSteps=s.get("demSubSteps"),
                   cells=s.get("cells"))
        if not s.get("completed", rc == 0):
            out["status"] = "failed"
            out["failure"] = str(s.get("failure", ""))[:200]
    if out["status"] != "ok" and "failure" not in out:
        out["failure"] = f"exit {rc}: " + log_tail(os.path.join(folder, "log.lbmDem"))
    return out


def top_particle(csv_path):
    """(drag, lift, relative change of the drag over the last output interval)."""
    with open(csv_path) as f:
        rows = [row for row in csv.DictReader(f) if int(float(row["id"])) == TOP_ID]
    drag = [float(row["fhx_N"]) for row in rows]
    lift = [float(row["fhy_N"]) for row in rows]
    return drag[-1], lift[-1], abs(drag[-1] / drag[-2] - 1)


def run_lbm_dislodgement(r, folder, env):
    h = DIAMETER / r["cellsPerDiameter"]
    end = dislodgement.STEADY_TIME
    scene = dislodgement.scene(DISLODGEMENT_DP, True, r["tau"], h, end, end / 12)
    scene["fluid"]["solidCollision"] = r["solidCollision"]
    scene["output"]["progressInterval"] = 600
    json.dump(scene, open(os.path.join(folder, "scene.json"), "w"), indent=1)
    rc, cpu, wall = timed(["lbmDem", "scene.json"], folder, os.path.join(folder, "log.lbmDem"),
                          env)
    out = lbm_summary(folder, rc, cpu, wall)
    if out["status"] == "ok":
        drag, lift, change = top_particle(os.path.join(folder, "particles.csv"))
        out["values"] = {"drag": drag, "lift": lift}
        out["lastChange"] = change
    return out


def foam_log(path):
    """Steps, last deltaT, the largest maximum Courant number, the DEM sub-steps
    and the last ExecutionTime of a resolvedDemFoam log."""
    text = open(path, errors="replace").read()
    steps = len(re.findall(r"^Time = ", text, flags=re.M))
    dts = re.findall(r"^deltaT = (\S+)", text, flags=re.M)
    co = [float(x) for x in re.findall(r"^Courant Number mean: \S+ max: (\S+)", text, flags=re.M)]
    sub = re.findall(r"^demCloud: (\d+) DEM sub-steps", text, flags=re.M)
    exe = re.findall(r"^ExecutionTime = (\S+) s", text, flags=re.M)
    return {"steps": steps, "timeStep_s": float(dts[-1]) if dts else None,
            "maxCourant": max(co) if co else None,
            "demSubSteps": int(sub[-1]) if sub else None,
            "solverTime_s": float(exe[-1]) if exe else None}


def foam_case(r, folder, template):
    shutil.rmtree(folder, ignore_errors=True)
    shutil.copytree(os.path.join(HERE, "cases", template), folder)
    cpd = r["cellsPerDiameter"]
    h = DIAMETER / cpd
    dt = r["diffusionNumber"] * h**2 / NU
    set_entry(os.path.join(folder, "system/fvSolution"), "nCorrectors", r["nCorrectors"])
    control = os.path.join(folder, "system/controlDict")
    # A fixed step (the swept one): resolvedDemFoam's adjustTimeStep would
    # hold it to its PISO bound (piso_bound); the Courant number of these
    # creeping flows is far below maxCo (recorded per run)
    set_entry(control, "adjustTimeStep", "no")
    set_entry(control, "writeControl", "runTime")
    set_entry(control, "deltaT", f"{dt:.12g}")
    set_entry(control, "maxDeltaT", f"{dt:.12g}")
    if r["lambda"] != 0.1:
        with open(os.path.join(folder, "constant/demCloudProperties"), "a") as f:
            f.write(f"\nsolution {{ lambda {r['lambda']}; }}\n")
    return h, dt, control


def run_foam(r, folder, env, h, dt):
    out = {"cpu_s": None, "wall_s": None, "status": "ok"}
    rc, _, _ = timed(["blockMesh"], folder, os.path.join(folder, "log.blockMesh"), env)
    if rc:
        out.update(status="failed", failure="blockMesh: " + log_tail(
            os.path.join(folder, "log.blockMesh")))
        return out
    rc, cpu, wall = timed(["resolvedDemFoam"], folder, os.path.join(folder, "log.resolvedDemFoam"),
                          env)
    out.update(cpu_s=cpu, wall_s=wall)
    out.update(foam_log(os.path.join(folder, "log.resolvedDemFoam")))
    if rc:
        out.update(status="failed", failure=f"exit {rc}: " + fatal_error(
            os.path.join(folder, "log.resolvedDemFoam")))
    return out


def fatal_error(log):
    """The first line of a FOAM FATAL ERROR's message (what failed, where,
    when), else the log's last lines."""
    lines = open(log, errors="replace").read().splitlines()
    for i, line in enumerate(lines):
        if "FOAM FATAL" in line:
            rest = [l.strip() for l in lines[i + 1:i + 4] if l.strip()]
            return rest[0] if rest else line
    return log_tail(log, 4)


def run_foam_zick_homsy(r, folder, env):
    h, n, L, a, g, relax = zh_geometry(r["cellsPerDiameter"])
    h, dt, control = foam_case(r, folder, "zickHomsy")
    # Run to 20 relaxation times, and for at least 10 steps (implicit Euler
    # leaves (1 + dt/T)^-N of the start-up after N steps)
    steps = max(10, math.ceil(20 * relax / dt))
    steps += -steps % 5
    end = steps * dt
    set_entry(control, "endTime", f"{end:.12g}")
    set_entry(control, "writeInterval", f"{end / 5:.12g}")
    set_entry(os.path.join(folder, "system/blockMeshDict"), "L", f"{L * 1e6:.12g}")
    set_entry(os.path.join(folder, "system/blockMeshDict"), "n", str(n))
    set_entry(os.path.join(folder, "constant/fvOptions"), "U", f"(({g:.12g} 0 0) 0)")
    with open(os.path.join(folder, "constant/demParticles"), "a") as f:
        f.write(f"radius ({a:.15g});\nposition (({L/2:.15g} {L/2:.15g} {L/2:.15g}));\n")
    out = run_foam(r, folder, env, h, dt)
    out["cells"] = n**3
    out["timeStep_s"] = out.get("timeStep_s") or dt  # a fixed step prints no "deltaT ="
    if out["status"] != "ok":
        return out
    U = internal_field(os.path.join(folder, latest_time(folder), "U"))
    mean = sum(u[0] for u in U) / len(U)
    with open(os.path.join(folder, "particles.csv")) as f:
        fx = [float(row["fhx_N"]) for row in csv.DictReader(f)]
    out["values"] = {"drag": RHO * g * L**3 / (6 * math.pi * RHO * NU * a * mean)}
    out["lastChange"] = abs(fx[-1] / fx[-2] - 1) if fx[-2] else float("nan")
    out["forceBalance"] = fx[-1] / (RHO * g * L**3)
    return out


def run_foam_dislodgement(r, folder, env):
    cpd = r["cellsPerDiameter"]
    h, dt, control = foam_case(r, folder, "dislodgement")
    block = os.path.join(folder, "system/blockMeshDict")
    for entry, length in (("nx", dislodgement.LENGTH), ("ny", dislodgement.HEIGHT),
                          ("nz", dislodgement.DEPTH)):
        count = length / h
        if abs(count - round(count)) > 1e-9:
            raise RuntimeError(f"dislodgement: {length} m is not a whole number of {h} m cells")
        set_entry(block, entry, str(round(count)))
    set_entry(control, "writeInterval", f"{dislodgement.STEADY_TIME / 12:.12g}")
    out = run_foam(r, folder, env, h, dt)
    out["timeStep_s"] = out.get("timeStep_s") or dt  # a fixed step prints no "deltaT ="
    out["cells"] = round(dislodgement.LENGTH / h) * round(dislodgement.HEIGHT / h) * round(
        dislodgement.DEPTH / h)
    if out["status"] == "ok":
        drag, lift, change = top_particle(os.path.join(folder, "particles.csv"))
        out["values"] = {"drag": drag, "lift": lift}
        out["lastChange"] = change
    return out


def run_foam_dislodgement_free(r, folder, env):
    """The dislodgement case with the top particle free: it slides and rolls in
    its pocket, in contact (Hooke, k_n 0.5 N/m) at the DLVO cut-off; the value
    is its displacement over the template's 6e-5 s."""
    particles = os.path.join(folder, "constant/demParticles")
    r_fixed = dict(r, case="dislodgement")
    out = None
    # The same case and mesh as run_foam_dislodgement, the top particle freed
    # (fixed flags: bed ids 1-6, then the top particle, id 0) before the run
    h, dt, control = foam_case(r_fixed, folder, "dislodgement")
    with open(particles) as f:
        text = f.read()
    if "fixed   (1 1 1 1 1 1 1);" not in text:
        raise RuntimeError(f"{particles}: the fixed flags are not the template's")
    with open(particles, "w") as f:
        f.write(text.replace("fixed   (1 1 1 1 1 1 1);", "fixed   (1 1 1 1 1 1 0);"))
    block = os.path.join(folder, "system/blockMeshDict")
    for entry, length in (("nx", dislodgement.LENGTH), ("ny", dislodgement.HEIGHT),
                          ("nz", dislodgement.DEPTH)):
        set_entry(block, entry, str(round(length / h)))
    set_entry(control, "writeInterval", f"{dislodgement.STEADY_TIME / 12:.12g}")
    out = run_foam(r, folder, env, h, dt)
    out["timeStep_s"] = out.get("timeStep_s") or dt
    out["cells"] = round(dislodgement.LENGTH / h) * round(dislodgement.HEIGHT / h) * round(
        dislodgement.DEPTH / h)
    if out["status"] == "ok":
        with open(os.path.join(folder, "particles.csv")) as f:
            rows = [row for row in csv.DictReader(f) if int(float(row["id"])) == TOP_ID]
        start, end = rows[0], rows[-1]
        d = [float(end[k]) - float(start[k]) for k in ("x_m", "y_m", "z_m")]
        out["values"] = {"displacement": math.sqrt(sum(x * x for x in d))}
        out["lastChange"] = ""
    return out


RUNNERS = {("zickHomsy", "lbmDem"): run_lbm_zick_homsy,
           ("dislodgementFree", "resolvedDemFoam"): run_foam_dislodgement_free,
           ("dislodgement", "lbmDem"): run_lbm_dislodgement,
           ("zickHomsy", "resolvedDemFoam"): run_foam_zick_homsy,
           ("dislodgement", "resolvedDemFoam"): run_foam_dislodgement}


# ----------------------------------------------------------------------------
# References and errors
# ----------------------------------------------------------------------------
def richardson(points):
    """Extrapolate f(h) = f0 + C h^p to h = 0 from [(cells per diameter, f)]:
    with three or more, the observed order p from the three finest (a
    solution of (f1 - f2)/(f2 - f3) = (h1^p - h2^p)/(h2^p - h3^p) in
    [0.25, 6]); with two, or no such p, p = 1 (the immersed boundary's
    order). Returns (f0, p, how)."""
    points = sorted(points)[-3:]
    if len(points) < 2:
        return None, None, "fewer than two resolutions"
    hs = [1.0 / c for c, _ in points]
    fs = [f for _, f in points]
    p, how = 1.0, "p = 1 assumed (two resolutions)"
    if len(points) == 3 and fs[1] != fs[2]:
        ratio = (fs[0] - fs[1]) / (fs[1] - fs[2])

        def g(q):
            return (hs[0]**q - hs[1]**q) / (hs[1]**q - hs[2]**q) - ratio
        lo, hi = 0.25, 6.0
        if g(lo) * g(hi) < 0:
            for _ in range(100):
                mid = 0.5 * (lo + hi)
                lo, hi = (mid, hi) if g(lo) * g(mid) > 0 else (lo, mid)
            p, how = 0.5 * (lo + hi), "observed order from three resolutions"
        else:
            how = "p = 1 assumed (no order in [0.25, 6] fits the three)"
    f0 = fs[-1] + (fs[-1] - fs[-2]) / ((hs[-2] / hs[-1])**p - 1)
    return f0, p, how


def references(rows):
    """Reference value per (case, quantity) from the rows of the table (one per
    run and quantity), with a note on where it comes from."""
    refs = {("zickHomsy", "K"): (ZH_K, f"Zick & Homsy (1982) Table 2, K({ZH_PHI}) = {ZH_K}")}
    notes = {}

    def series(quantity, method, keep):
        return {int(r["cellsPerDiameter"]): r["value"] for r in rows
                if r["case"] == "dislodgement" and r["quantity"] == quantity
                and r["method"] == method and r["runStatus"] == "ok" and keep(r)}

    def lattice(tau):
        return lambda r: r["solidCollision"] == "bounceBackNonEquilibrium" and r["tau"] == tau

    def foam_default(r):  # the template's dt = 1e-6 s, 4 correctors, lambda 0.1
        return (r["nCorrectors"] == 4 and r["timeStep_s"] != ""
                and abs(r["timeStep_s"] - 1e-6) < 1e-12 and r["lambda"] == 0.1)

    for q in ("drag", "lift"):
        tau = 0.6
        lbm_pts = series(q, "lbmDem", lattice(tau))
        if len(lbm_pts) < 2:  # the quick set: tau = 1
            tau = 1.0
            lbm_pts = series(q, "lbmDem", lattice(tau))
        foam_pts = series(q, "resolvedDemFoam", foam_default)
        f0, p, how = richardson(list(lbm_pts.items()))
        g0, pg, howg = richardson(list(foam_pts.items()))
        if f0 is None:
            continue
        note = (f"Richardson extrapolation of lbmDem (bounceBackNonEquilibrium, tau = {tau:g}) at"
                f" {', '.join(str(c) for c in sorted(lbm_pts)[-3:])} cells per diameter:"
                f" {f0:.6e} N, order p = {p:.2f} ({how})")
        if g0 is not None:
            note += (f"; the same extrapolation of resolvedDemFoam (dt = 1e-6 s, 4 correctors) at"
                     f" {', '.join(str(c) for c in sorted(foam_pts)[-3:])}: {g0:.6e} N"
                     f" (p = {pg:.2f}, {howg}), {100 * (g0 / f0 - 1):+.2f}% from it")
        # The extrapolation's own step from the finest run: the reference's
        # uncertainty (errors below it are not resolved)
        step = abs(f0 / lbm_pts[max(lbm_pts)] - 1)
        note += f"; the extrapolation moves the finest lattice value by {100 * step:.2f}%"
        refs[("dislodgement", q)] = (f0, note)
        notes[q] = {"lbm": f0, "p": p, "foam": g0, "pFoam": pg, "uncertainty": step}
    # The free top particle: the DEM step's own convergence, Richardson in
    # lambda (velocity Verlet: second order) over the finest three
    free = {}
    for r in rows:
        if (r["case"] == "dislodgementFree" and r["quantity"] == "displacement"
                and r["runStatus"] == "ok"):
            free.setdefault(int(r["cellsPerDiameter"]), {})[1.0 / r["lambda"]] = r["value"]
    if free:
        cpd = max(free, key=lambda c: len(free[c]))
        f0, p, how = richardson(list(free[cpd].items()))
        if f0 is not None:
            finest = free[cpd][max(free[cpd])]
            step = abs(f0 / finest - 1)
            refs[("dislodgementFree", "displacement")] = (
                f0, f"Richardson extrapolation of resolvedDemFoam ({cpd} cells per diameter) in"
                    f" the DEM step, lambda = {', '.join(f'{1 / x:g}' for x in sorted(free[cpd])[-3:])}:"
                    f" {f0:.6e} m, order p = {p:.2f} ({how}); it moves the finest run by"
                    f" {100 * step:.2g}%")
            notes["displacement"] = {"foam": f0, "p": p, "uncertainty": step}
    return refs, notes


COLUMNS = ["case", "quantity", "method", "solidCollision", "cellsPerDiameter", "tau",
           "diffusionNumber", "nCorrectors", "lambda", "timeStep_s", "maxCourant",
           "demSubSteps", "steps", "cells", "status", "runStatus", "value", "reference",
           "error", "lastChange", "forceBalance", "cpu_s", "wall_s", "solverTime_s", "run",
           "failure"]


def table_rows(runs):
    """One row per run and measured quantity; reference and error come later
    (with_errors)."""
    out = []
    for r in runs:
        quantities = {"zickHomsy": ["drag"], "dislodgementFree": ["displacement"]}
        for q in quantities.get(r["case"], ["drag", "lift"]):
            row = {k: r.get(k, "") for k in COLUMNS}
            row["quantity"] = "K" if r["case"] == "zickHomsy" else q
            row["runStatus"] = r["status"]
            row["value"] = r["values"][q] if r["status"] == "ok" else ""
            out.append(row)
    return out


def with_errors(rows):
    """Fill reference, error and status (ok, failed, or unstable: ran to the
    end with a drag off by more than itself) from the rows' own references."""
    refs, notes = references(rows)
    drag_error = {}
    for row in rows:
        row["reference"], row["error"] = "", ""
        ref = refs.get((row["case"], row["quantity"]))
        if row["runStatus"] == "ok" and ref:
            row["reference"] = ref[0]
            row["error"] = row["value"] / ref[0] - 1
            if row["quantity"] in ("K", "drag", "displacement"):
                drag_error[row["run"]] = row["error"]
    for row in rows:
        e = drag_error.get(row["run"])
        row["status"] = row["runStatus"]
        if row["runStatus"] == "ok" and e is not None and not (math.isfinite(e) and abs(e) <= 1):
            row["status"] = "unstable"
    return rows, refs, notes


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for row in rows:
            w.writerow({k: ("" if row.get(k) is None else row.get(k)) for k in COLUMNS})


def read_csv(path):
    def num(v):
        try:
            return float(v)
        except ValueError:
            return v
    with open(path) as f:
        return [{k: (num(v) if v != "" else "") for k, v in row.items()}
                for row in csv.DictReader(f)]


def write_outputs(rows, planned, mode, wall, results, chart):
    import plotSpeedAccuracy
    rows, refs, richardson_notes = with_errors(rows)
    write_csv(os.path.join(results, "speedAccuracy.csv"), rows)
    notes = {"mode": mode, "runs": len({r["run"] for r in rows}), "planned": planned,
             "references": {f"{c}/{q}": {"value": v, "note": n}
                            for (c, q), (v, n) in refs.items()},
             "richardson": richardson_notes, "totalWall_s": wall}
    json.dump(notes, open(os.path.join(results, "references.json"), "w"), indent=1)
    if chart:
        plotSpeedAccuracy.make(read_csv(os.path.join(results, "speedAccuracy.csv")), notes,
                               results)


# ----------------------------------------------------------------------------
# Main
# ----------------------------------------------------------------------------
def main(argv):
    mode, work, results, plot_only = "default", os.path.join(PROJECT, "build", "speedAccuracy"), \
        os.path.join(HERE, "results"), False
    it = iter(argv)
    for arg in it:
        if arg in ("-quick", "-full"):
            mode = arg[1:]
        elif arg == "-work":
            work = os.path.abspath(next(it))
        elif arg == "-results":
            results = os.path.abspath(next(it))
        elif arg == "-plot":
            plot_only = True
        else:
            sys.exit(__doc__)
    os.makedirs(results, exist_ok=True)
    csv_path = os.path.join(results, "speedAccuracy.csv")
    if plot_only:
        # References, errors, chart and summary again from the table's values
        rows = read_csv(csv_path)
        old = json.load(open(os.path.join(results, "references.json")))
        write_outputs(rows, old.get("planned"), old.get("mode"), old.get("totalWall_s"),
                      results, chart=True)
        return 0

    env = dict(os.environ, OMP_NUM_THREADS="1")
    os.makedirs(work, exist_ok=True)
    runs = run_set(mode)
    start = time.time()
    done = []
    for i, r in enumerate(runs, 1):
        r = dict(r, run=run_name(r))
        folder = os.path.join(work, r["run"])
        shutil.rmtree(folder, ignore_errors=True)
        os.makedirs(folder)
        try:
            r.update(RUNNERS[(r["case"], r["method"])](r, folder, env))
        except (RuntimeError, OSError, ValueError, IndexError, KeyError) as e:
            r.update(status="failed", failure=f"{type(e).__name__}: {e}")
        if r["method"] == "resolvedDemFoam" and r.get("timeStep_s"):
            r["diffusionNumber"] = NU * r["timeStep_s"] / (DIAMETER / r["cellsPerDiameter"])**2
        value = "  ".join(f"{q} {v:.5g}" for q, v in r.get("values", {}).items())
        cpu = f"{r['cpu_s']:.1f}" if r.get("cpu_s") is not None else "-"
        print(f"[{i}/{len(runs)}, {time.time() - start:.0f} s] {r['run']}: {r['status']}"
              f"  {value}  cpu {cpu} s"
              + (f"  ({r['failure']})" if r.get("failure") else ""), flush=True)
        done.append(r)
        # The table so far after every run, the chart every ten: an
        # interrupted run leaves what it did
        write_outputs(table_rows(done), len(runs), mode, time.time() - start, results,
                      chart=(i % 10 == 0 or i == len(runs)))
    print(f"Wrote {csv_path}, speedAccuracy.png and summary.md in {results}")
    return 0


if __name__ == "__main__":
    sys.path.insert(0, HERE)
    sys.exit(main(sys.argv[1:]))
