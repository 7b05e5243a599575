#!/usr/bin/env python3
"""Write the lbmDem scenes of the dislodgement-number test (paper, section 4.1).

Geometry (paper, section 4.1 and Fig 8): a 30 x 10 x 7 um box, walls across y
(the fracture's faces, H = 10 um apart), periodic in x (the flow) and z. A
bounding layer of six fixed particles of 2 um radius rests on the lower wall
in a row along x, 5 um apart (1 um = two lattice cells between neighbours);
the z period of 7 um leaves 3 um between a row and its image, so the scene is
nearly two-dimensional (the paper: "could effectively be analysed as a 2D
system"). The top particle (2 um radius) sits in the pocket between bed
particles 2 and 3, 20 nm (the DLVO cut-off, 1% of the radius) from each, at
x = 15 um: a plane of mirror symmetry of the bed and of the lattice (a cell
face at 8 and at 16 cells per diameter). The symmetry matters for the lift: in
creeping flow a mirror-symmetric pocket has none (reversibility of Stokes flow:
reversing the flow reverses the force, mirroring maps the reversed flow back),
so the lift that remains is inertial (~ v^2); a pocket off the lattice's
symmetry planes shows a spurious lift linear in v of a few 1e-4 of the drag.

Physics: water (1000 kg/m^3, 1e-6 m^2/s), particles 2650 kg/m^3, gravity
-9.81 m/s^2 across the fracture (y) with buoyancy, DLVO of Table 5 (the
attractive 3000 mg/L brine), contact (k_n = 0.5 N/m, friction 0.3), no
lubrication (the paper adds it in section 4.2). The fluid is driven along x by
the body force g = dP / (rho L) of a pressure difference dP over the box length
L = 30 um; the particles feel -grad p V_p as well (lbmDem's driveOnParticles).

Runs, for every pressure difference:
  fixed_<dP>  the top particle held fixed: steady drag and lift (Fig 10)
  free_<dP>   the top particle free from rest: forces at 8.33e-5 s (Fig 9)
at the paper's lattice (dx = 0.5 um, 8 cells per diameter) with two
relaxation times: tau = 0.6 (the default, accurate: the immersed boundary's
drag error grows with tau, see lbmReference/README.md) and the paper's
tau = 1 (reported beside it); and one grid check, the fixed particle at the
largest dP at 16 cells per diameter (dx = 0.25 um, tau = 0.6).

Usage: makeScenes.py FOLDER [--quick] [--lattice paper|recommended]
  writes FOLDER/<run>/scene.json (outputs next to each scene) and
  FOLDER/runs.json (the list, with each run's parameters).
  --quick: two pressure differences, tau = 0.6 only, short runs (a smoke test).
  --lattice recommended: the lattice and lubrication recommended for a moving
  contact (benchmarks/nearContact/README.md): TRT with Noble and Torczynski's
  tau-1 cells, whose drag and near-contact resistance hardly move with tau,
  and, on the free runs, whose particle starts 20 nm from the bed, the
  corrected lubrication at its calibrated cut-offs. The default, paper, is
  the paper's collision (BGK) without lubrication.
"""
import json
import math
import os
import sys

LENGTH, HEIGHT, DEPTH = 30e-6, 10e-6, 7e-6  # box [m]: x flow, y across, z
RADIUS = 2e-6
BED_COUNT = 6
BED_PITCH = LENGTH / BED_COUNT
GAP = 0.01 * RADIUS  # top particle to each support [m]
TOP_INDEX = 2  # the top particle sits between bed particles 2 and 3

RHO_FLUID = 1000.0
NU = 1e-6
RHO_PARTICLE = 2650.0
GRAVITY = 9.81

PRESSURE_DIFFERENCES = [0.1, 0.2, 0.4, 0.6, 0.8, 1.0]  # Pa, the paper's six
FREE_TIME = 8.33e-5  # s, the paper's time of Fig 9
# Steady state of the fixed runs: the slowest viscous mode of the channel
# decays as exp(-pi^2 nu t / H^2), H^2 / (pi^2 nu) = 1.0e-5 s; 6e-5 s leaves
# e^-6 (measured: the drag changes by 1e-7 of itself after 5e-5 s)
STEADY_TIME = 6e-5

DLVO = {"hamaker": 2.02e-21, "debyeLength": 6.05e-10, "particlePotential": -0.030,
        "cutoff": 0.01 * RADIUS, "range": RADIUS}


def bed_centre(i):
    return [(i + 0.5) * BED_PITCH, RADIUS, 0.5 * DEPTH]


def top_centre():
    half = 0.5 * BED_PITCH
    rise = math.sqrt((2 * RADIUS + GAP) ** 2 - half ** 2)
    x = bed_centre(TOP_INDEX)[0] + half
    return [x, RADIUS + rise, 0.5 * DEPTH]


# The recommended moving-contact setting at 8 cells per diameter: the lattice
# keys and the corrected lubrication's cut-offs in cells, calibrated against
# Brenner's and Chaoui & Feuillebois's resistances (benchmarks/nearContact)
RECOMMENDED_FLUID = {"collision": "trt", "solidWeighting": "nobleTorczynskiTau1"}
RECOMMENDED_LUBRICATION = {"model": "corrected", "viscosity": RHO_FLUID * NU,
                           "normalCutoff": 1.1, "tangentialCutoff": 0.15,
                           "innerCutoff": GAP}
LATTICES = ("paper", "recommended")


def scene(dp, fixed_top, tau, spacing, end, interval, lattice="paper"):
    g = dp / (RHO_FLUID * LENGTH)
    particles = [{"id": i + 1, "radius": RADIUS, "position": bed_centre(i), "fixed": True}
                 for i in range(BED_COUNT)]
    particles.append({"id": 0, "radius": RADIUS, "position": top_centre(), "fixed": fixed_top})
    result = {
        "description": "dislodgement test (paper 4.1): dP = %g Pa, top particle %s, tau = %g, "
                       "dx = %g m, %s lattice" % (dp, "fixed" if fixed_top else "free", tau,
                                                  spacing, lattice),
        "box": {"lo": [0, 0, 0], "hi": [LENGTH, HEIGHT, DEPTH],
                "boundaries": ["periodic", "wall", "periodic"]},
        "material": {"density": RHO_PARTICLE, "normalStiffness": 0.5, "friction": 0.3,
                     "restitution": 0.5},
        "forces": {"contact": True, "dlvo": DLVO,
                   "gravity": {"acceleration": [0, -GRAVITY, 0], "fluidDensity": RHO_FLUID}},
        "particles": particles,
        "time": {"end": end},
        "output": {"interval": interval, "directory": ".", "progressInterval": 30},
        "fluid": {"density": RHO_FLUID, "viscosity": NU, "spacing": spacing, "tau": tau,
                  "bodyForce": [g, 0, 0]},
    }
    if lattice == "recommended":
        result["fluid"].update(RECOMMENDED_FLUID)
        if not fixed_top:
            result["forces"]["lubrication"] = dict(RECOMMENDED_LUBRICATION)
    return result


def main():
    argv = sys.argv[1:]
    lattice = "paper"
    if "--lattice" in argv:
        i = argv.index("--lattice")
        lattice = argv[i + 1] if i + 1 < len(argv) else ""
        del argv[i:i + 2]
        if lattice not in LATTICES:
            sys.exit("makeScenes.py: --lattice takes %s, not '%s'" % (" or ".join(LATTICES), lattice))
    args = [a for a in argv if not a.startswith("--")]
    quick = "--quick" in argv
    if len(args) != 1:
        sys.exit(__doc__)
    folder = args[0]
    runs = []

    def add(name, dp, fixed_top, tau, spacing, end, interval):
        os.makedirs(os.path.join(folder, name), exist_ok=True)
        with open(os.path.join(folder, name, "scene.json"), "w") as f:
            json.dump(scene(dp, fixed_top, tau, spacing, end, interval, lattice), f, indent=1)
        runs.append({"name": name, "pressureDifference_Pa": dp, "topFixed": fixed_top,
                     "tau": tau, "spacing_m": spacing, "lattice": lattice,
                     "cellsPerDiameter": round(2 * RADIUS / spacing)})

    dps = [0.2, 1.0] if quick else PRESSURE_DIFFERENCES
    taus = [0.6] if quick else [0.6, 1.0]
    steady, free = (1.2e-5, 8.33e-6) if quick else (STEADY_TIME, FREE_TIME)
    for tau in taus:
        for dp in dps:
            tag = "%gPa_tau%g" % (dp, tau)
            add("fixed_" + tag, dp, True, tau, 0.5e-6, steady, steady / 60)
            add("free_" + tag, dp, False, tau, 0.5e-6, free, free / 10)
    if not quick:
        add("fixed_1Pa_tau0.6_d16", 1.0, True, 0.6, 0.25e-6, STEADY_TIME, STEADY_TIME / 60)
    with open(os.path.join(folder, "runs.json"), "w") as f:
        json.dump({"radius_m": RADIUS, "height_m": HEIGHT, "length_m": LENGTH,
                   "fluidDensity": RHO_FLUID, "kinematicViscosity": NU,
                   "particleDensity": RHO_PARTICLE, "gravity": GRAVITY, "dlvo": DLVO,
                   "freeTime_s": free, "runs": runs}, f, indent=1)


if __name__ == "__main__":
    main()
