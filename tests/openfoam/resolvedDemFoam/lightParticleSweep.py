"""Where resolvedDemFoam breaks for light particles: a free sphere in a
periodic box (the settling-sphere case, 6 cells per diameter, phi = 0.064,
12^3 cells) started at V0 = 1 mm/s under gravity with its buoyancy, swept over
the particle-to-fluid density ratio rho_p/rho_f and the fixed fluid step
against the Stokes relaxation time tau_p = m_p / (6 pi mu a) =
2 rho_p a^2 / (9 mu).

A run is 'broken' when the solver stops with an error, a particle or field
value is not finite, or the particle's speed exceeds 10 times the larger of V0
and its terminal velocity (a bounded run decays from V0 towards the terminal
velocity, which is about V0 / 10 here). With the run-time detectors of
resolvedDemFoam on, the detector that stopped the run is recorded too
(FatalError text); `--noDetector` switches the light-particle bound and the
explicit-drag detector off (controlDict lightParticleDensityRatio 0,
explicitDragStepCoeff 0) to see the raw behaviour;
`--explicitDrag` sets coupling { implicitDrag false; }.

Usage: lightParticleSweep.py WORKDIR [--ratios 2,1,0.5,0.1,0.01]
       [--steps-over-tau 0.1,0.3,1,3,10] [--steps 200] [--noDetector]
       [--cpd 6] [--penaltyCap 1000] [--explicitDrag] [--csv FILE]
Prints one line per run: ratio, dt/tau_p, D = nu dt/h^2, outcome, max |V|/V0,
the step of failure and the first line of the fatal error.
"""
import csv
import math
import os
import re
import shutil
import subprocess
import sys

from foamFields import particle_rows
from zickHomsy import set_entry, HERE

NU, RHO, DIAMETER, PHI, V0, GRAVITY = 1e-6, 1000.0, 4e-6, 0.064, 1e-3, 30.0
CELLS_PER_DIAMETER, K = 6, 2.810


def option(argv, name, default):
    return argv[argv.index(name) + 1] if name in argv else default


def run_one(workdir, ratio, dt_over_tau, steps, detector, cpd=CELLS_PER_DIAMETER,
            penalty_cap=None, explicit_drag=False):
    h = DIAMETER / cpd
    n = round(cpd * (math.pi / (6 * PHI)) ** (1 / 3))
    L = n * h
    a = L * (3 * PHI / (4 * math.pi)) ** (1 / 3)
    V = 4 / 3 * math.pi * a**3
    rho_p = ratio * RHO
    tau = 2 * rho_p * a * a / (9 * RHO * NU)
    dt = dt_over_tau * tau
    W = (rho_p - RHO) * V * GRAVITY
    terminal = abs(W) / (6 * math.pi * RHO * NU * a * K)
    case = os.path.join(workdir, f"light_r{ratio:g}_s{dt_over_tau:g}_d{cpd}"
                        + (f"_cap{penalty_cap:g}" if penalty_cap else "")
                        + ("_explicit" if explicit_drag else ""))
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(HERE, "settlingSphere"), case)
    set_entry(case, "system/blockMeshDict", "L", f"{L * 1e6:.12g}")
    set_entry(case, "system/blockMeshDict", "n", str(n))
    # the fluid carries the balancing body force of the suspension
    set_entry(case, "constant/fvOptions", "U", f"((0 0 {W / (RHO * L**3):.12g}) 0)")
    set_entry(case, "constant/demCloudProperties", "gravity          { acceleration",
              f"(0 0 {-GRAVITY:g})")
    for key, value in (("adjustTimeStep", "no"), ("deltaT", f"{dt:.12g}"),
                       ("maxDeltaT", f"{dt:.12g}"), ("endTime", f"{steps * dt:.12g}"),
                       ("writeControl", "timeStep"), ("writeInterval", "10")):
        set_entry(case, "system/controlDict", key, value)
    if not detector:
        with open(os.path.join(case, "system/controlDict"), "a") as f:
            f.write("\nlightParticleDensityRatio 0;\nexplicitDragStepCoeff 0;\n")
    set_entry(case, "system/fvSolution", "nCorrectors", "8")
    coupling = (f"penaltyCap {penalty_cap:g}; " if penalty_cap else "") \
        + ("implicitDrag false; " if explicit_drag else "")
    if coupling:
        with open(os.path.join(case, "constant/demCloudProperties"), "a") as f:
            f.write(f"\ncoupling {{ {coupling}}}\n")
    with open(os.path.join(case, "constant/demParticles"), "a") as f:
        f.write(f"radius ({a:.15g});\nposition (({L/2:.15g} {L/2:.15g} {L/2:.15g}));\n"
                f"velocity ((0 0 {V0:g}));\ndensity ({rho_p:.12g});\n")
    subprocess.run(["blockMesh", "-case", case], stdout=subprocess.DEVNULL,
                   stderr=subprocess.STDOUT, check=True)
    with open(os.path.join(case, "log.resolvedDemFoam"), "w") as log:
        status = subprocess.run(["resolvedDemFoam", "-case", case], stdout=log,
                                stderr=subprocess.STDOUT).returncode
    text = open(os.path.join(case, "log.resolvedDemFoam")).read()
    fatal = ""
    match = re.search(r"FOAM FATAL (?:IO )?ERROR:?[^\n]*\n(?:[^\n]*\n)*?\s*([^\n]*\S[^\n]*)", text)
    if match:
        fatal = match.group(1).strip()
    try:
        rows = particle_rows(case)
        speeds = [math.sqrt(r["vx_m_s"]**2 + r["vy_m_s"]**2 + r["vz_m_s"]**2) for r in rows]
    except (ValueError, OSError):
        speeds = [float("nan")]
    peak = max(speeds) if all(math.isfinite(s) for s in speeds) else float("inf")
    scale = max(V0, terminal)
    broken = status != 0 or not math.isfinite(peak) or peak > 10 * scale
    last_step = len(re.findall(r"^Time = ", text, flags=re.M))
    return {
        "ratio": ratio, "cells_per_diameter": cpd, "penalty_cap": penalty_cap or 1000,
        "implicit_drag": not explicit_drag, "dt_over_tau": dt_over_tau, "dt_s": dt, "tau_s": tau,
        "diffusion_number": NU * dt / h**2, "outcome": "broken" if broken else "ok",
        "exit_status": status, "peak_speed_over_V0": peak / V0, "steps_run": last_step,
        "fatal": fatal,
    }


def main(argv):
    workdir = argv[0]
    ratios = [float(v) for v in option(argv, "--ratios", "2,1,0.5,0.1,0.01").split(",")]
    scales = [float(v) for v in option(argv, "--steps-over-tau", "0.1,0.3,1,3,10").split(",")]
    steps = int(option(argv, "--steps", "200"))
    detector = "--noDetector" not in argv
    cpd = int(option(argv, "--cpd", str(CELLS_PER_DIAMETER)))
    cap = option(argv, "--penaltyCap", None)
    cap = float(cap) if cap else None
    os.makedirs(workdir, exist_ok=True)
    results = []
    for ratio in ratios:
        for s in scales:
            r = run_one(workdir, ratio, s, steps, detector, cpd, cap,
                        "--explicitDrag" in argv)
            results.append(r)
            print(f"d/h {cpd}  cap {r['penalty_cap']:g}"
                  f"  {'implicit' if r['implicit_drag'] else 'explicit'} drag  rho_p/rho_f {ratio:g}  dt/tau_p {s:g}  dt {r['dt_s']:.3g} s"
                  f"  D {r['diffusion_number']:.3g}  {r['outcome']:6s}"
                  f"  max|V|/V0 {r['peak_speed_over_V0']:.3g}  steps {r['steps_run']}"
                  f"  {r['fatal'][:150]}", flush=True)
    path = option(argv, "--csv", None)
    if path:
        with open(path, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(results[0]))
            writer.writeheader()
            writer.writerows(results)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
