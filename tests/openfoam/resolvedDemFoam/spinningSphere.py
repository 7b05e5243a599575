"""A sphere spinning in fluid at rest with resolvedDemFoam: the decay of its
angular velocity against Kirchhoff's torque -8 pi mu a^3 omega.

The settling-sphere case without gravity or drive: 8 cells per diameter,
phi = 0.064, a heavy sphere (rho_p = 1e5 kg/m^3) so that its spin-down time
rho_p a^2 / (15 mu) (27 us) is well above the viscous time a^2 / nu (4 us)
and the torque is the quasi-steady one. I dw/dt = -8 pi mu a^3 w gives the
decay rate 15 mu / (rho_p a^2); the measured rate over the last output
intervals must be within the tolerance of it (the periodic images add a few
percent). A sign error or a factor two fails.

Usage: spinningSphere.py WORKDIR [--tolerance T]
"""
import math
import os
import shutil
import subprocess
import sys

from foamFields import particle_rows
from zickHomsy import set_entry, HERE

NU, RHO, RHO_P, DIAMETER, PHI, OMEGA = 1e-6, 1000.0, 1e5, 4e-6, 0.064, 1000.0


def main(argv):
    workdir, tolerance = argv[0], None
    if "--tolerance" in argv:
        tolerance = float(argv[argv.index("--tolerance") + 1])
    case = os.path.join(workdir, "spinningSphere")
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(HERE, "settlingSphere"), case)
    h = DIAMETER / 8
    n = round(8 * (math.pi / (6 * PHI)) ** (1 / 3))
    L = n * h
    a = L * (3 * PHI / (4 * math.pi)) ** (1 / 3)
    set_entry(case, "system/blockMeshDict", "L", f"{L * 1e6:.12g}")
    set_entry(case, "system/blockMeshDict", "n", str(n))
    set_entry(case, "constant/fvOptions", "U", "((0 0 0) 0)")
    set_entry(case, "constant/demCloudProperties", "gravity          { acceleration", "(0 0 0)")
    for key, value in (("maxDeltaT", "2e-7"), ("deltaT", "2e-7"), ("endTime", "2.4e-5"),
                       ("writeInterval", "4e-6")):
        set_entry(case, "system/controlDict", key, value)
    with open(os.path.join(case, "constant/demParticles"), "a") as f:
        f.write(f"radius ({a:.15g});\nposition (({L/2:.15g} {L/2:.15g} {L/2:.15g}));\n"
                f"angularVelocity ((0 0 {OMEGA:g}));\ndensity ({RHO_P:g});\n")
    for app in ("blockMesh", "resolvedDemFoam"):
        with open(os.path.join(case, f"log.{app}"), "w") as log:
            if subprocess.run([app, "-case", case], stdout=log,
                              stderr=subprocess.STDOUT).returncode:
                raise RuntimeError(f"{app} failed in {case} (see log.{app})")

    rows = particle_rows(case)
    t0, w0 = rows[-3]["time_s"], rows[-3]["wz_rad_s"]
    t1, w1 = rows[-1]["time_s"], rows[-1]["wz_rad_s"]
    rate = math.log(w0 / w1) / (t1 - t0) if w0 > 0 and w1 > 0 else float("nan")
    kirchhoff = 15 * RHO * NU / (RHO_P * a * a)
    ratio = rate / kirchhoff
    print(f"spinning sphere: d/h 8, phi {PHI}: omega {OMEGA:g} -> {w1:.4g} rad/s in {t1:g} s,"
          f" decay rate {rate:.5g} 1/s, Kirchhoff {kirchhoff:.5g} 1/s, ratio {ratio:.4f}")
    if tolerance is None:
        return 0
    if not abs(ratio - 1) <= tolerance:
        print(f"FAILED: torque off Kirchhoff's by more than {100 * tolerance:g}%")
        return 1
    print("passed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
