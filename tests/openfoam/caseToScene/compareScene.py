"""Compares a scene.json written by caseToScene with the case it came from,
field by field, reading the case's dictionaries with foamDictionary.
Usage: compareScene.py <case> <scene.json>; prints "ok" or the differences."""
import json
import math
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "placeParticles"))
import readFoamLists  # noqa: E402

case, sceneFile = sys.argv[1:3]
scene = json.load(open(sceneFile))
errors = []


def foam(file, entry):
    out = subprocess.run(["foamDictionary", "-entry", entry, "-value", os.path.join(case, file)],
                         capture_output=True, text=True, check=True).stdout
    return out.strip()


def num(file, entry):
    return float(foam(file, entry))


def vec(file, entry):
    return [float(v) for v in re.findall(r"[-+0-9.eE]+", foam(file, entry))]


def same(what, got, expected, rel=0.0):
    g = got if isinstance(got, list) else [got]
    e = expected if isinstance(expected, list) else [expected]
    if len(g) != len(e) or any(abs(a - b) > rel * abs(b) for a, b in zip(g, e)):
        errors.append("%s: %s, expected %s" % (what, got, expected))


# Fluid
fluid = scene["fluid"]
rho = num("constant/transportProperties", "rho")
nu = num("constant/transportProperties", "nu")
same("fluid.density", fluid["density"], rho)
same("fluid.viscosity (kinematic)", fluid["viscosity"], nu)
same("fluid.tau", fluid["tau"], num("system/lbmDict", "tau"))
same("fluid.vtkInterval", fluid["vtkInterval"], num("system/lbmDict", "vtkInterval"))
su = vec("constant/fvOptions",
         "momentumSource/vectorSemiImplicitSourceCoeffs/injectionRateSuSp/U")
same("fluid.bodyForce", fluid["bodyForce"], su[:3])

# Box and spacing from blockMeshDict
metre = num("system/blockMeshDict", "convertToMeters")
vertices = [float(v) for v in re.findall(r"[-+0-9.eE]+", foam("system/blockMeshDict", "vertices"))]
cells = [int(v) for v in re.search(r"\)\s*\(\s*(\d+)\s+(\d+)\s+(\d+)\s*\)",
                                   foam("system/blockMeshDict", "blocks")).groups()]
lo = [min(vertices[a::3]) * metre for a in range(3)]
hi = [max(vertices[a::3]) * metre for a in range(3)]
same("box.lo", scene["box"]["lo"], lo, 1e-15)
same("box.hi", scene["box"]["hi"], hi, 1e-15)
for a in range(3):
    same("fluid.spacing * cells along %d" % a, fluid["spacing"] * cells[a], hi[a] - lo[a], 1e-12)
# Patch types of the mesh; the test case names its patches by axis
axisOf = {"left": 0, "right": 0, "bottom": 1, "top": 1, "front": 2, "back": 2}
kinds = {"cyclic": "periodic", "wall": "wall"}
text = open(os.path.join(case, "constant/polyMesh/boundary")).read()
for name, kind in re.findall(r"(\w+)\s*\{[^}]*?\btype\s+(\w+);", text):
    if name in axisOf and scene["box"]["boundaries"][axisOf[name]] != kinds.get(kind):
        errors.append("box.boundaries %s, patch %s is %s"
                      % (scene["box"]["boundaries"], name, kind))

# Run control: the lattice's step, the case's end and write interval
if "step" in scene["time"]:
    errors.append("time.step given; the lattice takes its own")
same("time.end", scene["time"]["end"], num("system/controlDict", "endTime"))
same("output.interval", scene["output"]["interval"], num("system/controlDict", "writeInterval"))
same("time.lambda", scene["time"]["lambda"], num("constant/demCloudProperties", "solution/lambda"))
same("neighbourSkin", scene["neighbourSkin"],
     num("constant/demCloudProperties", "solution/neighbourSkin"))

# Force laws and material
cloud = "constant/demCloudProperties"
same("material.density", scene["material"]["density"], num(cloud, "material/density"))
for key in ["normalStiffness", "tangentialStiffness", "friction", "restitution"]:
    same("material." + key, scene["material"][key], num(cloud, "hookeCoulombCoeffs/" + key))
dlvo = scene["forces"]["dlvo"]
for key in ["hamaker", "debyeLength", "particlePotential", "wallPotential", "cutoff", "range"]:
    same("forces.dlvo." + key, dlvo[key], num(cloud, "dlvoCoeffs/" + key), 1e-15)
lub = scene["forces"]["lubrication"]
same("forces.lubrication.viscosity (rho nu)", lub["viscosity"], rho * nu, 1e-15)
for key in ["innerCutoff", "outerRange"]:
    same("forces.lubrication." + key, lub[key], num(cloud, "normalCoeffs/" + key))
same("forces.gravity.acceleration", scene["forces"]["gravity"]["acceleration"],
     vec(cloud, "gravity/acceleration"))
same("forces.gravity.fluidDensity", scene["forces"]["gravity"]["fluidDensity"], rho)
if scene["forces"]["contact"] is not True:
    errors.append("forces.contact is off")

# Particles, as placed in constant/demParticles
placed = readFoamLists.read(os.path.join(case, "constant/demParticles"))
particles = scene["particles"]
if len(particles) != len(placed["radius"]):
    errors.append("%d particles, demParticles has %d" % (len(particles), len(placed["radius"])))
for k, p in enumerate(particles[: len(placed["radius"])]):
    same("particles[%d].radius" % k, p["radius"], placed["radius"][k])
    same("particles[%d].position" % k, p["position"], placed["position"][k])
    if bool(p.get("fixed", False)) != bool(placed["fixed"][k]):
        errors.append("particles[%d].fixed" % k)
    same("particles[%d].id" % k, p["id"], placed["id"][k])

print("\n".join(errors) if errors else "ok")
