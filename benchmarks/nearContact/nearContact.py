"""Near-contact validation of lbmDem and resolvedDemFoam.

Each case drives spheres by constant applied forces or torques (the scene's
per-particle appliedForce / appliedTorque, with lockTranslation /
lockRotation) and measures the resistance the method gives: the
hydrodynamic force (fh) plus the DEM's lubrication force (flub), over the
velocity, as a factor of the Stokes drag 6 pi mu a U (torques: 8 pi mu a^3
Omega). References: references.py.

Cases
  wallNormal    one sphere driven toward the lower wall (z) by a constant force,
                one run sweeping the gaps (quasi-steady: Re about 0.05 at the
                start, smaller near the wall); reference Brenner (1961)
  twoSpheres    two equal spheres driven together along x by +-F, one run
                sweeping the gaps; reference Brenner's free surface at h/2
  wallParallel  a sphere driven along x at a fixed gap, rotation locked, one
                run per gap; reference Chaoui & Feuillebois (2003)
  wallRotation  a sphere turned about y by a torque, translation locked, one
                run per gap; reference Chaoui & Feuillebois (2003)
  sliding       two spheres towed past each other at +-U along x (their
                translation locked at that velocity, so the gap is held), line
                of centres z, rotation locked, one run per gap; reference
                Jeffrey & Onishi (1984)

Box and normalisation: the boxes are small (the machine has 2 cores), so the
measured resistance is normalised by the same sphere's resistance far from the
contact in the same box: measured * reference(far) / measured(far), far = 2 a
(the wall-normal and two-sphere sweeps read it from the same run as it passes
2 a; the parallel, rotation and sliding cases run one more gap at 2 a). That one factor
(the 'calibration' column) takes up the finite box and the hydrodynamic radius
of the discretised sphere; it is reported beside every row. The sliding case
is normalised the same way, by Jeffrey & Onishi's value at 2 a.

Reduced mode (-reduced, the ctest): wallNormal and twoSpheres at 8 cells per
diameter, tau 1, three gaps (0.05, 0.25, 1 a), boxes of 6-8 radii.

resolvedDemFoam (-method resolvedDemFoam) runs the same scenes as OpenFOAM
cases (foamCase.py) on the lattice's cells, at the physical speeds of tau 1
(the lattice's tau sets only the speed and the end time), with a fixed fluid
step of diffusion number -diffusion (nu dt / dx^2, default 4, the detachment
case's) and 4 PISO correctors.
"""

import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import references  # noqa: E402
import foamCase  # noqa: E402

RADIUS = 2e-6          # m
RHO = 1000.0           # kg/m^3
NU = 1e-6              # m^2/s
MU = RHO * NU
RHO_PARTICLE = 2650.0  # kg/m^3
LATTICE_SPEED = 0.002  # start velocity in lattice units (cells per step)
FAR = 2.0              # gap of the normalisation [a]
FULL_GAPS = [0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0]
REDUCED_GAPS = [0.05, 0.25, 1.0]
SWEEPS = ("wallNormal", "twoSpheres")
ALL_CASES = ("wallNormal", "twoSpheres", "wallParallel", "wallRotation", "sliding")
RUN_TIMEOUT = 3600     # s, one method run's default limit (-runTimeout)


def lattice(s):
    """(dx, dt) of the settings s."""
    dx = 2 * RADIUS / s.cpd
    return dx, (s.tau - 0.5) * dx * dx / (3 * NU)


def fluid_section(s):
    dx, _ = lattice(s)
    f = {"density": RHO, "viscosity": NU, "spacing": dx, "tau": s.tau}
    # The TRT keys only when asked for: a build without them rejects them
    if s.collision != "bgk":
        f["collision"] = s.collision
        if s.magic is not None:
            f["magic"] = s.magic
    if s.solidWeighting:
        f["solidWeighting"] = s.solidWeighting
    if s.solidCollision:
        f["solidCollision"] = s.solidCollision
    return f


def collision_label(s):
    """The collision and, when given, the partial-cell weighting;
    resolvedDemFoam: its fluid step as a diffusion number"""
    if s.method == "resolvedDemFoam":
        return f"resolvedDemFoam-D{s.diffusion:g}"
    return s.collision + (f"-{s.solidWeighting}" if s.solidWeighting else "") \
        + (f"-{s.solidCollision}" if s.solidCollision else "")


def tau_label(s):
    """The lattice's tau in file names (resolvedDemFoam has none)"""
    return "" if s.method == "resolvedDemFoam" else f"_tau{s.tau:g}"


def lubrication_section(s):
    dx, _ = lattice(s)
    if s.lubrication == "none":
        return None
    l = {"viscosity": MU}
    if s.lubrication == "paper":
        l["outerRange"] = dx  # eq (23)'s h_N: one cell
    else:
        # the corrected law's cut-offs are in cells of fluid.spacing
        l["model"] = s.lubrication
        if s.normalCutoff is not None:
            l["normalCutoff"] = s.normalCutoff
        if s.tangentialCutoff is not None:
            l["tangentialCutoff"] = s.tangentialCutoff
        if s.pairTangentialCutoff is not None:
            l["pairTangentialCutoff"] = s.pairTangentialCutoff
        if s.normalGapOffset:
            l["normalGapOffset"] = s.normalGapOffset
    return l


def box(lengths, boundaries, s):
    dx, _ = lattice(s)
    # whole cells along every axis
    hi = [round(L / dx) * dx for L in lengths]
    return {"lo": [0, 0, 0], "hi": hi, "boundaries": boundaries}


def stokes_speed(s):
    dx, dt = lattice(s)
    return s.latticeSpeed * dx / dt


def lateral_centre(s, L):
    """The box's middle moved by the grid phase (a fraction of a cell, along
    the two axes across the line of centres or the wall normal): the spheres
    cover other cells, the physics is the same"""
    dx, _ = lattice(s)
    return L / 2 + s.phase * dx


def sphere(pid, position, **keys):
    p = {"id": pid, "radius": RADIUS, "position": position}
    p.update(keys)
    return p


def scene(s, description, the_box, particles, end, outputs=400):
    forces = {"contact": False}
    lub = lubrication_section(s)
    if lub:
        forces["lubrication"] = lub
    return {
        "description": description,
        "box": the_box,
        "material": {"density": RHO_PARTICLE},
        "forces": forces,
        "particles": particles,
        "checks": {"energy": False},
        "time": {"end": end},
        "output": {"interval": end / outputs, "directory": "."},
        "fluid": fluid_section(s),
    }


def sweep_time(reference, start, stop, speed_scale, U0):
    """Time for a quasi-steady approach from gap start to stop [a] under the
    force that gives U0 at start: the integral of lambda(h) dh / (lambda(start) U0)."""
    n = 400
    total = 0.0
    for k in range(n):
        e0 = stop * (start / stop) ** (k / n)
        e1 = stop * (start / stop) ** ((k + 1) / n)
        total += reference(math.sqrt(e0 * e1)) * (e1 - e0)
    return 1.5 * total * RADIUS / (speed_scale * reference(start) * U0)


# ----------------------------------------------------------------------------
# The scenes of the cases
# ----------------------------------------------------------------------------
def wall_normal_scene(s, gap=None):
    a = RADIUS
    start = FAR + 1.0
    L, H = s.lateral * a, (start + 2.0 + s.clearance) * a
    U0 = stokes_speed(s)
    F = 6 * math.pi * MU * a * U0 * references.brenner_wall(start)
    end = sweep_time(references.brenner_wall, start, s.minGap, 1.0, U0)
    return scene(s, "nearContact wallNormal", box([L, L, H], ["periodic", "periodic", "wall"], s),
                 [sphere(0, [lateral_centre(s, L), lateral_centre(s, L), a * (1 + start)],
                         appliedForce=[0, 0, -F],
                         lockRotation=True)], end)


def two_spheres_scene(s, gap=None):
    a = RADIUS
    start = FAR + 1.0
    Lx, L = (start + 4.0 + s.clearance) * a, s.lateral * a
    U0 = stokes_speed(s)
    F = 6 * math.pi * MU * a * U0 * references.two_spheres_approach(start)
    end = sweep_time(references.two_spheres_approach, start, s.minGap, 2.0, U0)
    b = box([Lx, L, L], ["periodic"] * 3, s)
    cx = b["hi"][0] / 2
    offset = a * (1 + start / 2)
    c = lateral_centre(s, L)
    return scene(s, "nearContact twoSpheres", b,
                 [sphere(0, [cx - offset, c, c], appliedForce=[F, 0, 0], lockRotation=True),
                  sphere(1, [cx + offset, c, c], appliedForce=[-F, 0, 0],
                         lockRotation=True)], end)


def steady_end(s, H):
    """Long enough for the box-scale flow: 1.5 H^2 / nu."""
    return 1.5 * H * H / NU


def wall_parallel_scene(s, gap):
    a = RADIUS
    L, H = s.lateral * a, s.lateral * a
    U0 = stokes_speed(s)
    F = 6 * math.pi * MU * a * U0
    return scene(s, f"nearContact wallParallel gap {gap} a",
                 box([L, L, H], ["periodic", "periodic", "wall"], s),
                 [sphere(0, [lateral_centre(s, L), lateral_centre(s, L), a * (1 + gap)],
                         appliedForce=[F, 0, 0],
                         lockRotation=True)], steady_end(s, H), outputs=100)


def wall_rotation_scene(s, gap):
    a = RADIUS
    L, H = s.lateral * a, s.lateral * a
    U0 = stokes_speed(s)
    T = 8 * math.pi * MU * a * a * U0
    return scene(s, f"nearContact wallRotation gap {gap} a",
                 box([L, L, H], ["periodic", "periodic", "wall"], s),
                 [sphere(0, [lateral_centre(s, L), lateral_centre(s, L), a * (1 + gap)],
                         appliedTorque=[0, T, 0],
                         lockTranslation=True)], 0.5 * steady_end(s, H), outputs=100)


def sliding_scene(s, gap):
    """Towed: free spheres sliding at +-F are drawn together across their
    line of centres (the lattice, 8 cells per diameter: 0.15 of the sliding
    speed), so the resistance would not be the nominal gap's. Towed, they
    pass each other's periodic image and are at the nominal gap again at
    alignment_time; the run ends a tenth later"""
    a = RADIUS
    L = s.lateral * a
    U0 = stokes_speed(s)
    b = box([L, L, L + (2 + gap) * a], ["periodic"] * 3, s)
    end = 1.1 * alignment_time(s, b)
    cz, off = b["hi"][2] / 2, a * (1 + gap / 2)
    return scene(s, f"nearContact sliding gap {gap} a", b,
                 [sphere(0, [L / 2, L / 2, cz - off], velocity=[U0, 0, 0], lockTranslation=True,
                         lockRotation=True),
                  sphere(1, [L / 2, L / 2, cz + off], velocity=[-U0, 0, 0], lockTranslation=True,
                         lockRotation=True)],
                 end, outputs=440)


def alignment_time(s, the_box):
    """When the towed spheres, aligned at the start, are aligned again (each
    with the other's periodic image): the box length over the relative
    speed. Both have moved by half the box, a whole number of cells, so the
    grid sees the start's configuration"""
    return the_box["hi"][0] / (2 * stokes_speed(s))


def aligned_value(rows, time_aligned):
    """The sliding pair's resistance at the instant it is aligned again
    (linear in time between the samples around it), and its change over the
    viscous time a^2 / nu on either side (the quasi-steady check)"""
    def at(t):
        for k in range(1, len(rows[0])):
            t0, t1 = rows[0][k - 1]["time_s"], rows[0][k]["time_s"]
            if t0 <= t <= t1:
                v0, v1 = (pair_resistance(rows[0][j], rows[1][j])[1] for j in (k - 1, k))
                return v0 + (t - t0) / (t1 - t0) * (v1 - v0)
        return float("nan")
    viscous = RADIUS * RADIUS / NU
    value = at(time_aligned)
    return value, abs(at(time_aligned + viscous) / at(time_aligned - viscous) - 1.0)


SCENES = {"wallNormal": wall_normal_scene, "twoSpheres": two_spheres_scene,
          "wallParallel": wall_parallel_scene, "wallRotation": wall_rotation_scene,
          "sliding": sliding_scene}


# ----------------------------------------------------------------------------
# Running and reading
# ----------------------------------------------------------------------------
def finished_run(doc, folder):
    """The wall time of a finished run of the same scene in folder, else None:
    a study resumed after an interruption keeps what it has"""
    scene, summary = os.path.join(folder, "scene.json"), os.path.join(folder, "summary.json")
    if not (os.path.exists(scene) and os.path.exists(summary)):
        return None
    with open(scene) as f:
        if json.load(f) != json.loads(json.dumps(doc)):
            return None
    with open(summary) as f:
        done = json.load(f)
    return float(done.get("wallTime_s", float("nan"))) if done.get("completed") else None


def call(command, folder, log_name, timeout=RUN_TIMEOUT):
    with open(os.path.join(folder, log_name), "w") as log:
        try:
            return subprocess.call(command, cwd=folder, stdout=log, stderr=subprocess.STDOUT,
                                   timeout=timeout)
        except subprocess.TimeoutExpired:
            return 124


def run_lbm(doc, folder, s):
    kept = finished_run(doc, folder)
    if kept is not None:
        return 0, kept
    os.makedirs(folder, exist_ok=True)
    json.dump(doc, open(os.path.join(folder, "scene.json"), "w"), indent=1)
    start = time.time()
    rc = call(["lbmDem", "scene.json"], folder, "log.lbmDem", s.runTimeout)
    return rc, time.time() - start


def run_foam(doc, folder, s):
    """The scene as a resolvedDemFoam case in folder; scene.json beside it
    marks what the case holds, summary.json that it finished"""
    kept = finished_run(doc, folder)
    if kept is not None:
        return 0, kept
    dx, _ = lattice(s)
    foamCase.write_case(doc, folder, dx, s.diffusion * dx * dx / NU, 4,
                        round(doc["time"]["end"] / doc["output"]["interval"]))
    json.dump(doc, open(os.path.join(folder, "scene.json"), "w"), indent=1)
    start = time.time()
    rc = call(["blockMesh"], folder, "log.blockMesh") or \
        call(["resolvedDemFoam"], folder, "log.resolvedDemFoam", s.runTimeout)
    wall = time.time() - start
    if rc == 0:
        json.dump({"completed": True, "wallTime_s": wall},
                  open(os.path.join(folder, "summary.json"), "w"))
    return rc, wall


def run_method(doc, folder, s):
    return (run_foam if s.method == "resolvedDemFoam" else run_lbm)(doc, folder, s)


def log_name(s):
    return "log.resolvedDemFoam" if s.method == "resolvedDemFoam" else "log.lbmDem"


def read_rows(folder):
    path = os.path.join(folder, "particles.csv")
    if not os.path.exists(path):
        return {}
    by_id = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            by_id.setdefault(int(float(row["id"])), []).append(
                {k: float(v) for k, v in row.items() if v not in ("", None)})
    return by_id


def drag(row, axis):
    return row["fh" + axis + "_N"] + row["flub" + axis + "_N"]


def sweep_samples(case, rows):
    """(gap [a], resistance) along the sweep, the start transient included."""
    a = RADIUS
    out = []
    if case == "wallNormal":
        for r in rows[0]:
            U = -r["vz_m_s"]
            if U > 0:
                out.append((r["z_m"] / a - 1.0, drag(r, "z") / (6 * math.pi * MU * a * U)))
    else:
        for r0, r1 in zip(rows[0], rows[1]):
            U, resistance = pair_resistance(r0, r1)
            if U > 0:
                out.append(((r1["x_m"] - r0["x_m"]) / a - 2.0, resistance))
    return out


def pair_resistance(r0, r1):
    """Half the pair's relative speed along x and its resistance at one
    sample: half the difference of the two forces over the Stokes drag at
    that speed"""
    U = 0.5 * (r0["vx_m_s"] - r1["vx_m_s"])
    F = 0.5 * (drag(r1, "x") - drag(r0, "x"))
    return U, (F / (6 * math.pi * MU * RADIUS * U) if U else float("nan"))


def interpolate(samples, gap):
    """The resistance at gap from the samples (gap decreasing in time), log-linear."""
    pts = sorted((g, v) for g, v in samples if g > 0)
    for (g0, v0), (g1, v1) in zip(pts, pts[1:]):
        if g0 <= gap <= g1:
            w = math.log(gap / g0) / math.log(g1 / g0)
            return v0 + w * (v1 - v0)
    return float("nan")


def lubrication_torque_balance(doc, s):
    """The applied torque about y, where a lubrication law adds a torque the
    time series does not record; None otherwise"""
    applied = doc["particles"][0].get("appliedTorque")
    return applied[1] if applied and s.lubrication != "none" else None


def steady_value(case, rows, applied_torque=None):
    """Mean resistance over the last fifth of the run, and its relative change
    from the fifth before. The turning sphere's torque is the hydrodynamic
    one, or applied_torque where given: the time series has no lubrication
    torque, and in the steady state the applied torque balances both"""
    a = RADIUS
    def value(rs0, rs1):
        if case == "wallParallel":
            U = sum(r["vx_m_s"] for r in rs0) / len(rs0)
            F = -sum(drag(r, "x") for r in rs0) / len(rs0)
            return F / (6 * math.pi * MU * a * U)
        if case == "wallRotation":
            W = sum(r["wy_rad_s"] for r in rs0) / len(rs0)
            T = (applied_torque if applied_torque is not None
                 else -sum(r["thy_N_m"] for r in rs0) / len(rs0))
            return T / (8 * math.pi * MU * a ** 3 * W)
        U = 0.5 * sum(r0["vx_m_s"] - r1["vx_m_s"] for r0, r1 in zip(rs0, rs1)) / len(rs0)
        F = 0.5 * sum(drag(r1, "x") - drag(r0, "x") for r0, r1 in zip(rs0, rs1)) / len(rs0)
        return F / (6 * math.pi * MU * a * U)
    r0, r1 = rows[0], rows.get(1, rows[0])
    n = len(r0)
    k = max(1, n // 5)
    last = value(r0[-k:], r1[-k:])
    before = value(r0[-2 * k:-k], r1[-2 * k:-k]) if n >= 2 * k + 1 else float("nan")
    return last, abs(last / before - 1.0)


# ----------------------------------------------------------------------------
# One case
# ----------------------------------------------------------------------------
def run_label(s):
    """The suffix of run folders and result files: the grid phase and a
    start speed other than the default"""
    speed = f"_speed{s.latticeSpeed:g}" if s.latticeSpeed != LATTICE_SPEED else ""
    offset = f"_gapOffset{s.normalGapOffset:g}" if s.normalGapOffset else ""
    return (f"_phase{s.phase:g}" if s.phase else "") + speed + offset


def settings_text(s):
    return {"method": s.method, "cellsPerDiameter": s.cpd,
            "tau": "" if s.method == "resolvedDemFoam" else s.tau,
            "collision": collision_label(s), "lubrication": s.lubrication, "box_a": s.lateral,
            "normalGapOffset": s.normalGapOffset}


def run_case(case, s, gaps):
    """Rows of the case's CSV."""
    reference = references.CASES[case]
    tau = "" if s.method == "resolvedDemFoam" else f"_tau{s.tau}"
    base = os.path.join(s.work, f"{case}_cpd{s.cpd}{tau}_{collision_label(s)}_{s.lubrication}"
                        + run_label(s))
    rows = []
    if case in SWEEPS:
        rc, wall = run_method(SCENES[case](s), base, s)
        data = read_rows(base)
        # A run that wrote nothing (a key this build lacks: its log says
        # which) gives NaN rows, not a crash
        samples = sweep_samples(case, data) if data else []
        far = interpolate(samples, FAR)
        calibration = reference(FAR) / far if far == far and far > 0 else float("nan")
        for g in gaps:
            raw = interpolate(samples, g)
            note = "" if data else "no output: see " + os.path.join(base, log_name(s))
            rows.append(result_row(case, s, g, raw, calibration, reference(g), rc, wall, note))
        json.dump(samples, open(os.path.join(base, "samples.json"), "w"))
        return rows, samples
    measured = {}
    for g in sorted(set(gaps) | {FAR}):
        folder = os.path.join(base, f"gap{g}")
        doc = SCENES[case](s, g)
        rc, wall = run_method(doc, folder, s)
        data = read_rows(folder)
        if not data:
            value, change = float("nan"), float("nan")
        elif case == "sliding":
            value, change = aligned_value(data, alignment_time(s, doc["box"]))
        else:
            value, change = steady_value(case, data, lubrication_torque_balance(doc, s))
        measured[g] = (value, change, rc, wall)
    far_ref = reference(FAR)
    calibration = far_ref / measured[FAR][0] if far_ref == far_ref else 1.0
    for g in gaps:
        value, change, rc, wall = measured[g]
        note = f"lastChange {change:.2g}" if value == value else \
            "no output: see " + os.path.join(base, f"gap{g}", log_name(s))
        rows.append(result_row(case, s, g, value, calibration, reference(g), rc, wall, note))
    return rows, [(g, measured[g][0]) for g in sorted(measured)]


def result_row(case, s, gap, raw, calibration, ref, rc, wall, note):
    measured = raw * calibration
    err = measured / ref - 1.0 if ref == ref and measured == measured else float("nan")
    if s.latticeSpeed != LATTICE_SPEED:
        note = (note + "; " if note else "") + f"latticeSpeed {s.latticeSpeed:g}"
    row = {"case": case, "gap_a": gap, "measured": measured, "reference": ref,
           "relError": err, "calibration": calibration, "raw": raw,
           "exitCode": rc, "wall_s": round(wall, 1), "note": note}
    row.update(settings_text(s))
    return row


FIELDS = ["case", "method", "cellsPerDiameter", "tau", "collision", "lubrication", "box_a", "gap_a",
          "measured", "reference", "relError", "calibration", "raw", "exitCode", "wall_s", "note",
          "normalGapOffset"]


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})


def plot(path, case, curves):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    reference = references.CASES[case]
    fig, ax = plt.subplots(figsize=(5, 4))
    g = [0.01 * (300 ** (k / 200)) for k in range(201)]
    ax.plot(g, [reference(x) for x in g], "k-", label="reference")
    for label, pts in curves:
        pts = [(x, y) for x, y in pts if x > 0 and y == y]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], ".", ms=3, label=label)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("gap h / a")
    ax.set_ylabel("resistance / Stokes drag")
    ax.set_title(case)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def parse(argv):
    p = argparse.ArgumentParser(description="near-contact validation study")
    p.add_argument("-reduced", action="store_true")
    p.add_argument("-cases", default=None)
    p.add_argument("-method", default="lbmDem", choices=["lbmDem", "resolvedDemFoam"])
    p.add_argument("-cpd", default=None, help="cells per diameter, comma separated")
    p.add_argument("-tau", type=float, default=1.0)
    p.add_argument("-collision", default="bgk", choices=["bgk", "trt"])
    p.add_argument("-solidWeighting", default=None,
                   choices=["nobleTorczynski", "fixedPermeability", "nobleTorczynskiTau1"],
                   help="fluid.solidWeighting (default: the collision's own)")
    p.add_argument("-solidCollision", default=None,
                   choices=["bounceBackNonEquilibrium", "superposition"],
                   help="fluid.solidCollision (default: the scene's, bounceBackNonEquilibrium)")
    p.add_argument("-magic", type=float, default=None)
    p.add_argument("-lubrication", default="paper", choices=["paper", "corrected", "none"])
    p.add_argument("-normalCutoff", type=float, default=None)
    p.add_argument("-tangentialCutoff", type=float, default=None)
    p.add_argument("-pairTangentialCutoff", type=float, default=None,
                   help="the corrected law's tangential cut-off between two spheres [cells] "
                        "(default: -tangentialCutoff's)")
    p.add_argument("-normalGapOffset", type=float, default=0.0,
                   help="the corrected law's widened-gap form: the widening per sphere "
                        "surface [cells] (normalCutoff is then its range)")
    p.add_argument("-lateral", type=float, default=None, help="box side [a]")
    p.add_argument("-clearance", type=float, default=None, help="space beyond the start [a]")
    p.add_argument("-minGap", type=float, default=0.01, help="smallest gap of a sweep [a]")
    p.add_argument("-gaps", default=None, help="gaps [a], comma separated (default: the full "
                   "or the reduced set)")
    p.add_argument("-phase", type=float, default=0.0,
                   help="the lateral grid phase: the spheres moved by this fraction of a "
                        "cell along the two axes across the line of centres (two spheres) or "
                        "parallel to the wall, in [0, 1)")
    p.add_argument("-latticeSpeed", type=float, default=LATTICE_SPEED,
                   help="start velocity in cells per step (the particle Reynolds number "
                        "scales with it over tau - 1/2: 0.0004 at tau 0.6 is tau 1's 0.002)")
    p.add_argument("-diffusion", type=float, default=4.0,
                   help="resolvedDemFoam: the fluid step as nu dt / dx^2 (at most 16 with its "
                        "4 PISO correctors)")
    p.add_argument("-runTimeout", type=float, default=RUN_TIMEOUT,
                   help="seconds one method run may take before it is stopped (exit 124)")
    p.add_argument("-work", default=None)
    p.add_argument("-results", default=None)
    s = p.parse_args(argv)
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    s.work = os.path.abspath(s.work or os.path.join(root, "build", "nearContact"))
    s.results = os.path.abspath(s.results or os.path.join(here, "results"))
    s.cases = s.cases.split(",") if s.cases else (list(SWEEPS) if s.reduced else list(ALL_CASES))
    try:
        s.gaps = [float(g) for g in s.gaps.split(",")] if s.gaps else None
    except ValueError:
        p.error(f"-gaps '{s.gaps}': expected gaps in radii, comma separated")
    if s.latticeSpeed <= 0 or s.latticeSpeed > 0.1:
        p.error(f"-latticeSpeed {s.latticeSpeed}: expected a start velocity in (0, 0.1] "
                "cells per step")
    if s.gaps and min(s.gaps) <= 0:
        p.error(f"-gaps: every gap must be positive, not {min(s.gaps)}")
    s.cpds = [int(c) for c in s.cpd.split(",")] if s.cpd else ([8] if s.reduced else [8, 16])
    s.lateral = s.lateral or (6.0 if s.reduced else 12.0)
    s.clearance = s.clearance if s.clearance is not None else (2.0 if s.reduced else 4.0)
    for c in s.cases:
        if c not in ALL_CASES:
            p.error(f"unknown case '{c}' (expected one of {', '.join(ALL_CASES)})")
    if not 0.0 <= s.phase < 1.0:
        p.error(f"-phase {s.phase}: expected a fraction of a cell in [0, 1)")
    if s.method == "resolvedDemFoam" and s.tau != 1.0:
        p.error(f"-tau {s.tau:g}: resolvedDemFoam has no tau (its scenes run at tau 1's speeds)")
    if s.runTimeout <= 0:
        p.error(f"-runTimeout {s.runTimeout}: expected a positive time in seconds")
    if not 0 < s.diffusion <= 16:
        p.error(f"-diffusion {s.diffusion}: expected nu dt / dx^2 in (0, 16], the bound of "
                "resolvedDemFoam's 4 PISO correctors with particles")
    return s


def main(argv):
    s = parse(argv)
    gaps = s.gaps or (REDUCED_GAPS if s.reduced else FULL_GAPS)
    os.makedirs(s.work, exist_ok=True)
    os.makedirs(s.results, exist_ok=True)
    suffix = f"_{collision_label(s)}{tau_label(s)}_{s.lubrication}" + run_label(s) + \
        ("_reduced" if s.reduced else "")
    for case in s.cases:
        rows, curves = [], []
        for cpd in s.cpds:
            s.cpd = cpd
            r, pts = run_case(case, s, gaps)
            rows += r
            cal = r[0]["calibration"] if r else 1.0
            curves.append((f"{s.method} {cpd} cells/d", [(g, v * cal) for g, v in pts]))
            for row in r:
                print(f"{case:13s} cpd {cpd:2d} gap {row['gap_a']:5.3f} a: measured "
                      f"{row['measured']:.4g} reference {row['reference']:.4g} error "
                      f"{row['relError']:+.3f} (calibration {row['calibration']:.3f}, exit "
                      f"{row['exitCode']}, {row['wall_s']} s)", flush=True)
        write_csv(os.path.join(s.results, case + suffix + ".csv"), rows)
        plot(os.path.join(s.results, case + suffix + ".png"), case, curves)


if __name__ == "__main__":
    main(sys.argv[1:])
