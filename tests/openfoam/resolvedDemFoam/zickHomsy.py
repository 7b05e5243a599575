"""Zick & Homsy (1982) drag of a periodic simple cubic array of spheres with
resolvedDemFoam: one fixed sphere at the centre of a periodic cube, the fluid
driven by a uniform acceleration g (the mean pressure gradient -rho g).

At steady state the momentum balance of the cube gives the force on the
sphere F = rho g L^3 (the driving acts on the whole cube, the sphere's volume
included); the solver's force is checked against it, then
K = F / (6 pi mu a U), U the superficial velocity (mean over the whole cube),
against Zick & Homsy's K. The cube has n = round(d (pi/(6 phi))^(1/3)) cells
per edge at d/h cells per diameter, and the radius gives phi exactly.

Usage: zickHomsy.py WORKDIR CELLS_PER_DIAMETER PHI [PHI ...] [--tolerance T]
       [--penalty C]
Prints a line per case; with --tolerance exits 1 when an error exceeds it.
"""
import math
import os
import shutil
import subprocess
import sys

from foamFields import latest_time, internal_field, particle_rows

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "bin"))
import caseEdit  # noqa: E402  (bin/caseEdit.py)

ZICK_HOMSY = {0.027: 2.008, 0.064: 2.810, 0.125: 4.292, 0.216: 7.442}
NU, RHO, DIAMETER, VELOCITY = 1e-6, 1000.0, 4e-6, 1e-5


def set_entry(case, file, entry, value):
    """caseEdit.set_entry on the file of a case."""
    caseEdit.set_entry(os.path.join(case, file), entry, value)


def run(workdir, cells_per_diameter, phi, penalty=None):
    case = os.path.join(workdir, f"zickHomsy_d{cells_per_diameter}_phi{phi}")
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(HERE, "zickHomsy"), case)

    h = DIAMETER / cells_per_diameter
    n = round(cells_per_diameter * (math.pi / (6 * phi)) ** (1 / 3))
    L = n * h
    a = L * (3 * phi / (4 * math.pi)) ** (1 / 3)
    K = ZICK_HOMSY[phi]
    g = 6 * math.pi * RHO * NU * a * K * VELOCITY / (RHO * L**3)

    # Steps of 400 h^2/nu (1e-4 s at 8 cells per diameter); PISO needs more
    # correctors the larger the step is against h^2/nu: 4 were stable at
    # 400 h^2/nu on cubes up to 21^3 but diverged on 43^3, 8 were stable at
    # 1600 h^2/nu on 32^3 (measured)
    max_dt = 400 * h**2 / NU
    set_entry(case, "system/controlDict", "maxDeltaT", f"{max_dt:.6g}")
    set_entry(case, "system/fvSolution", "nCorrectors", str(cells_per_diameter // 2))
    set_entry(case, "system/blockMeshDict", "L", f"{L * 1e6:.12g}")
    set_entry(case, "system/blockMeshDict", "n", str(n))
    set_entry(case, "constant/fvOptions", "U", f"(({g:.12g} 0 0) 0)")
    with open(os.path.join(case, "constant/demParticles"), "a") as f:
        f.write(f"radius ({a:.15g});\nposition (({L/2:.15g} {L/2:.15g} {L/2:.15g}));\n")
    if penalty is not None:
        with open(os.path.join(case, "constant/demCloudProperties"), "a") as f:
            f.write(f"coupling {{ penalty {penalty}; }}\n")

    for app in ("blockMesh", "resolvedDemFoam"):
        with open(os.path.join(case, f"log.{app}"), "w") as log:
            if subprocess.run([app, "-case", case], stdout=log, stderr=subprocess.STDOUT).returncode:
                raise RuntimeError(f"{app} failed in {case} (see log.{app})")

    rows = particle_rows(case)
    force = rows[-1]["fhx_N"]
    previous = rows[-2]["fhx_N"]
    U = internal_field(os.path.join(case, latest_time(case), "U"))
    mean = sum(u[0] for u in U) / len(U)
    mu = RHO * NU
    measured = force / (6 * math.pi * mu * a * mean)
    balance = force / (RHO * g * L**3)
    return {"phi": phi, "d": cells_per_diameter, "n": n, "K": measured, "KZH": K,
            "error": measured / K - 1, "balance": balance,
            "change": abs(force / previous - 1), "Re": 2 * a * mean / NU}


def main(argv):
    args, tolerance, penalty = [], None, None
    it = iter(argv)
    for arg in it:
        if arg == "--tolerance":
            tolerance = float(next(it))
        elif arg == "--penalty":
            penalty = float(next(it))
        else:
            args.append(arg)
    workdir, cpd, phis = args[0], int(args[1]), [float(p) for p in args[2:]]
    os.makedirs(workdir, exist_ok=True)
    failed = False
    for phi in phis:
        r = run(workdir, cpd, phi, penalty)
        print(f"phi {r['phi']:.3f}  d/h {r['d']:2d}  cube {r['n']:2d}^3  K {r['K']:.4f}"
              f"  Zick-Homsy {r['KZH']:.3f}  error {100 * r['error']:+.2f}%"
              f"  F/(rho g L^3) {r['balance']:.6f}  last change {r['change']:.1e}"
              f"  Re {r['Re']:.1e}", flush=True)
        if tolerance is not None:
            if abs(r["error"]) > tolerance:
                print(f"FAILED: error above {100 * tolerance:g}%")
                failed = True
            if abs(r["balance"] - 1) > 1e-3 or r["change"] > 1e-3:
                print("FAILED: not at steady state (force balance or last change above 1e-3)")
                failed = True
    if tolerance is not None and not failed:
        print("passed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
