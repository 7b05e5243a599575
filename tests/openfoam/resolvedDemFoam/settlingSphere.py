"""A sphere settling in a periodic box with resolvedDemFoam: the terminal
velocity against the simple cubic array of Zick & Homsy (1982).

One free sphere (rho_p / rho_f = 2, 8 cells per diameter, phi = 0.064) in a
periodic cube of 16^3 cells under gravity g (the DEM's gravity law with the
fluid's buoyancy, weight W = (rho_p - rho_f) V_p g). The fluid gets the force
density -W / L^3 that balances it (Ladd 1994): the mean pressure gradient of
the suspension, which the solver passes to the sphere's volume too. At
terminal velocity the total hydrodynamic force balances W, and in the
sphere's frame the flow is that of a fixed array under that gradient:
W = 6 pi mu a K U_rel, U_rel = V_p - q, q the mean velocity over the cube
(the volumetric flux, solid included). Checks U_rel against W / (6 pi mu a K)
within the tolerance and that the velocity is steady.

With --inertiaScale K the case's transportProperties get inertiaScale K: every
density times K and nu divided by K, the forces kept. The terminal velocity, a
Stokes-flow answer (Re 0.02), stays; the relaxation times grow K times, so the
run lasts K times as long. The solver's summary.json must report K.

Usage: settlingSphere.py WORKDIR [--tolerance T] [--maxDeltaT DT] [--inertiaScale K]
"""
import json
import math
import os
import shutil
import subprocess
import sys

from foamFields import latest_time, internal_field, particle_rows
from zickHomsy import set_entry, HERE

NU, RHO, RHO_P, DIAMETER, PHI, K = 1e-6, 1000.0, 2000.0, 4e-6, 0.064, 2.810
CELLS_PER_DIAMETER, GRAVITY = 8, 300.0


def main(argv):
    workdir, tolerance, max_dt, k = argv[0], None, 1e-6, 1.0
    if "--tolerance" in argv:
        tolerance = float(argv[argv.index("--tolerance") + 1])
    if "--maxDeltaT" in argv:
        max_dt = float(argv[argv.index("--maxDeltaT") + 1])
    if "--inertiaScale" in argv:
        k = float(argv[argv.index("--inertiaScale") + 1])
    case = os.path.join(workdir, f"settlingSphere_dt{max_dt:g}" + (f"_k{k:g}" if k != 1 else ""))
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(HERE, "settlingSphere"), case)

    h = DIAMETER / CELLS_PER_DIAMETER
    n = round(CELLS_PER_DIAMETER * (math.pi / (6 * PHI)) ** (1 / 3))
    L = n * h
    a = L * (3 * PHI / (4 * math.pi)) ** (1 / 3)
    V = 4 / 3 * math.pi * a**3
    W = (RHO_P - RHO) * V * GRAVITY
    set_entry(case, "system/blockMeshDict", "L", f"{L * 1e6:.12g}")
    set_entry(case, "system/blockMeshDict", "n", str(n))
    set_entry(case, "constant/fvOptions", "U", f"((0 0 {W / (RHO * L**3):.12g}) 0)")
    set_entry(case, "system/controlDict", "maxDeltaT", f"{max_dt:g}")
    set_entry(case, "system/controlDict", "deltaT", f"{max_dt:g}")
    set_entry(case, "system/controlDict", "endTime", f"{2e-4 * k:g}")
    set_entry(case, "system/controlDict", "writeInterval", f"{2e-5 * k:g}")
    if k != 1:
        with open(os.path.join(case, "constant/transportProperties"), "a") as f:
            f.write(f"inertiaScale    {k:g};\n")
    with open(os.path.join(case, "constant/demParticles"), "a") as f:
        f.write(f"radius ({a:.15g});\nposition (({L/2:.15g} {L/2:.15g} {L/2:.15g}));\n")
    for app in ("blockMesh", "resolvedDemFoam"):
        with open(os.path.join(case, f"log.{app}"), "w") as log:
            if subprocess.run([app, "-case", case], stdout=log,
                              stderr=subprocess.STDOUT).returncode:
                raise RuntimeError(f"{app} failed in {case} (see log.{app})")

    rows = particle_rows(case)
    U = internal_field(os.path.join(case, latest_time(case), "U"))
    q = sum(u[2] for u in U) / len(U)
    velocity, previous = rows[-1]["vz_m_s"], rows[-2]["vz_m_s"]
    relative = -(velocity - q)
    expected = W / (6 * math.pi * RHO * NU * a * K)
    error = relative / expected - 1
    change = abs(velocity / previous - 1)
    with open(os.path.join(case, "summary.json")) as f:
        k_run = json.load(f)["inertiaScale"]
    print(f"settling sphere: phi {PHI}, d/h {CELLS_PER_DIAMETER}, rho_p/rho_f {RHO_P / RHO:g},"
          f" dt {max_dt:g} s, inertia scale {k_run:g}: V_p {velocity:.5e} m/s, mean q {q:.4e} m/s, U_rel {relative:.5e}"
          f" m/s, Zick-Homsy {expected:.5e} m/s, error {100 * error:+.2f}%,"
          f" last change {change:.1e}, Re {2 * a * relative / NU:.1e},"
          f" hydrodynamic force / W {rows[-1]['fhz_N'] / W:.5f}")
    if tolerance is None:
        return 0
    if abs(error) > tolerance or change > 1e-3 or k_run != k:
        print(f"FAILED: error above {100 * tolerance:g}% or not steady, or the solver's"
              f" inertia scale {k_run:g} is not {k:g}")
        return 1
    print("passed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
