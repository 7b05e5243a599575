"""The near-contact scenes as resolvedDemFoam cases.

write_case(doc, folder, cell, step, correctors, writes) turns one of
nearContact.py's lbmDem scenes (the JSON scene, src/dem/sceneFormat.md) into
an OpenFOAM case with the same box, particles and laws, written by the
stability map's case writer (benchmarks/stabilityMap/stabilityCases.py): a
uniform blockMesh box of cubic cells (edge `cell`), cyclic patch pairs on the
periodic axes and no-slip walls on the walled ones, the particles with their
applied forces, torques and locks, the scene's lubrication as
demCloudProperties' lubricationModel (src/demCloud/README.md), and a fixed
fluid step `step` with `correctors` PISO correctors. Fields are written in
binary and only the last two time folders are kept: the study reads
particles.csv, which resolvedDemFoam appends at every write time.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "stabilityMap"))
import stabilityCases  # noqa: E402

#: The scene's particle keys the case carries
PARTICLE_KEYS = ("id", "radius", "position", "velocity", "appliedForce", "appliedTorque",
                 "lockTranslation", "lockRotation")


def lubrication_entries(lubrication):
    """The scene's forces.lubrication as demCloudProperties' lubricationModel
    (`normalCoeffs` or `correctedCoeffs`: its keys without the viscosity)"""
    if not lubrication:
        return "lubricationModel none;\n"
    keys = {k: v for k, v in lubrication.items() if k not in ("viscosity", "model")}
    model = "normal" if lubrication.get("model", "paper") == "paper" else "corrected"
    coeffs = "".join(f"    {k} {v:.12g};\n" for k, v in keys.items())
    return f"lubricationModel {model};\n{model}Coeffs\n{{\n{coeffs}}}\n"


def write_case(doc, folder, cell, step, correctors, writes):
    """The resolvedDemFoam case of the scene doc in folder"""
    box = doc["box"]
    cloud = (f"material {{ density {doc['material']['density']:.12g}; }}\n"
             "contactModel none;\ncolloidModel none;\n"
             + lubrication_entries(doc["forces"].get("lubrication")))
    particles = [{k: p[k] for k in PARTICLE_KEYS if k in p} for p in doc["particles"]]
    end = doc["time"]["end"]
    stabilityCases.write_foam_case(
        folder, box["hi"], [round(h / cell) for h in box["hi"]], box["boundaries"], particles,
        cloud, delta_t=step, end_time=end, write_interval=end / writes, adjust=True,
        max_delta_t=step, n_correctors=correctors, write_format="binary")
