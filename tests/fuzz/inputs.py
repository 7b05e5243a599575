"""The fuzzer's seed inputs and the programs that read them.

Scenes: the JSON scene files of the tutorials and tests, and the scenes that
tutorials write (dislodgement's makeScenes.py, caseToScene of the detachment and
liberation cases). Case dictionaries: the tutorial cases on a mesh coarsened to
about a thousand cells, and the small cases of tests/openfoam. Command lines:
the tutorials' colloidForces calls. Each is prepared once per fuzzer run in its
work folder, lazily, so that a rerun of one case prepares only what it needs.
"""
import os
import re
import shutil
import subprocess
import threading

import mutations as mu

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# Steps an accepted run may take: time.end and endTime are capped to this many
# of the smallest time step the input gives
SCENE_STEPS = 50
FOAM_STEPS = 5

# name: (file in the repository or how it is made, programs, most likely first)
STATIC_SCENES = {
    "dlvoVerification/" + n: ("tutorials/dlvoVerification/scenes/%s.json" % n,
                              ["demRun", "demRun", "sceneCheck", "lbmDem"])
    for n in ["twoParticleAttractive", "twoParticleRepulsive", "threeParticle",
              "threeParticleRepulsive", "fourParticle", "fourParticleRepulsive",
              "fiveParticle"]
}
STATIC_SCENES.update({
    "lbm/" + n: ("tests/lbm/scenes/%s.json" % n, ["lbmDem", "lbmDem", "sceneCheck", "demRun"])
    for n in ["detectorBox", "fixedSphereChannel", "restartChannel", "movingWallChannel"]
})
STATIC_SCENES["sceneCheck/channel"] = ("tests/sceneCheck/scenes/channel.json",
                                       ["sceneCheck", "lbmDem"])
GENERATED_SCENES = {
    "detachment": ["lbmDem", "lbmDem", "sceneCheck", "demRun"],
    "liberation": ["lbmDem", "lbmDem", "sceneCheck", "demRun"],
    "dislodgement/fixed": ["lbmDem", "lbmDem", "sceneCheck"],
    "dislodgement/free": ["lbmDem", "lbmDem", "sceneCheck"],
}
SCENE_NAMES = sorted(STATIC_SCENES) + sorted(GENERATED_SCENES)

# Case bases: source folder, blockMesh cells (coarse, fine), whether the
# solver runs on it (it has 0/), and the dictionaries to mutate
CASES = {
    "detachment": ("tutorials/detachment/case", ("80 40 20", "20 10 5"), True),
    "liberation": ("tutorials/liberation/case", ("64 32 30", "32 16 15"), True),
    "caseToSceneTest": ("tests/openfoam/caseToScene/case", None, False),
    "placeParticlesTest": ("tests/openfoam/placeParticles/case", None, False),
}
DICTIONARIES = {
    "detachment": ["constant/demCloudProperties", "system/lbmDict",
                   "system/placeParticlesDict", "system/controlDict"],
    "liberation": ["constant/demCloudProperties", "system/lbmDict",
                   "system/placeParticlesDict", "system/controlDict"],
    "caseToSceneTest": ["constant/demCloudProperties", "system/lbmDict"],
    "placeParticlesTest": ["system/placeParticlesDict"],
}
CASE_INPUTS = ["%s:%s" % (c, d) for c in sorted(DICTIONARIES) for d in DICTIONARIES[c]]

# Keys a dictionary may give that the seeds leave out (added by "add")
FOAM_OPTIONAL_KEYS = {
    "system/controlDict": ["maxDiffusionNumber", "fluidEnergyTolerance", "fluidEnergyWindow",
                           "lightParticleDensityRatio", "explicitDragStepCoeff", "maxCo",
                           "maxDeltaT", "adjustTimeStep", "writeInterval"],
    "system/lbmDict": ["tau", "vtkInterval", "maxMach", "solidCollision", "collision", "magic",
                       "solidWeighting", "demSubSteps", "driveOnParticles", "outputDirectory"],
    "constant/demCloudProperties": [
        "solution.lambda", "solution.neighbourSkin", "solution.lockRotation",
        "material.tangentialStiffness", "material.friction", "material.restitution",
        "dlvoCoeffs.cutoff", "dlvoCoeffs.range", "dlvoCoeffs.salinity",
        "dlvoCoeffs.wallPotential", "dlvoCoeffs.relativePermittivity",
        "normalCoeffs.innerCutoff", "normalCoeffs.outerRange", "correctedCoeffs.normalCutoff",
        "correctedCoeffs.tangentialCutoff", "correctedCoeffs.pairTangentialCutoff",
        "correctedCoeffs.normalGapOffset", "correctedCoeffs.pocketDeficit",
        "correctedCoeffs.innerCutoff",
        "gravity.fluidDensity"],
    "system/placeParticlesDict": [],
}

# Which programs read a dictionary, in order; "lbmDem" runs on caseToScene's
# scene when caseToScene accepted the case
CASE_PROGRAMS = {
    "constant/demCloudProperties": ["caseToScene", "lbmDem", "resolvedDemFoam"],
    "system/lbmDict": ["caseToScene", "lbmDem"],
    "system/placeParticlesDict": ["placeParticles"],
    "system/controlDict": ["resolvedDemFoam", "caseToScene", "lbmDem"],
}

COLLOID_FORCES = {
    "dlvoCurve/attractive": ["--r1", "2e-6", "--r2", "2e-6", "--hamaker", "2.02e-21",
                             "--psi1", "-0.030", "--psi2", "-0.030", "--h-min", "1e-9",
                             "--h-max", "1e-6", "--n", "300", "--log", "--debye-length",
                             "6.05e-10"],
    "dlvoCurve/repulsive": ["--r1", "2e-6", "--r2", "2e-6", "--hamaker", "2.02e-21",
                            "--psi1", "-0.030", "--psi2", "-0.030", "--h-min", "1e-9",
                            "--h-max", "1e-6", "--n", "300", "--log", "--salinity", "1.882",
                            "--valence", "1"],
    "dlvoSensitivity/plate": ["--geometry", "sphere-plate", "--edl", "hhf", "--eps-r", "78.5",
                              "--A11", "6e-20", "--A22", "6e-20", "--A33", "4e-20",
                              "--debye-length", "6.05e-10", "--cutoff", "2e-8"],
    "lubrication": ["--hamaker", "2.02e-21", "--debye-length", "6.05e-10", "--viscosity",
                    "1e-3", "--approach-velocity", "1e-6", "--lub-inner", "2e-8",
                    "--lub-outer", "5e-7", "--n", "50"],
}
COLLOID_OPTIONS = ["--geometry", "--r1", "--r2", "--hamaker", "--A11", "--A22", "--A33",
                   "--debye-length", "--salinity", "--valence", "--psi1", "--psi2",
                   "--eps-r", "--edl", "--cutoff", "--viscosity", "--approach-velocity",
                   "--lub-inner", "--lub-outer", "--h-min", "--h-max", "--n", "--log"]
# colloidForces prints a row per separation: a valid --n is capped to this
MAX_SEPARATIONS = 1000


def run_quiet(cmd, cwd, log):
    with open(log, "w") as out:
        rc = subprocess.call(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT,
                             stdin=subprocess.DEVNULL)
    if rc != 0:
        with open(log) as f:
            tail = f.read()[-2000:]
        raise RuntimeError("preparing the seeds: %s failed (%d) in %s:\n%s"
                           % (" ".join(cmd), rc, cwd, tail))


class Seeds:
    """The prepared seed inputs of one fuzzer run, under work/seeds"""

    def __init__(self, work):
        self.root = os.path.join(work, "seeds")
        os.makedirs(self.root, exist_ok=True)
        self.lock = threading.RLock()
        self.done = {}

    def once(self, key, make):
        with self.lock:
            if key not in self.done:
                self.done[key] = make()
            return self.done[key]

    # ---- scenes

    def scene_text(self, name):
        """The text of a seed scene"""
        if name in STATIC_SCENES:
            with open(os.path.join(REPO, STATIC_SCENES[name][0])) as f:
                return f.read()
        return self.once("scene " + name, lambda: self.make_scene(name))

    def make_scene(self, name):
        if name.startswith("dislodgement/"):
            folder = self.once("dislodgement", self.make_dislodgement)
            run = "fixed_0.1Pa_tau0.6" if name.endswith("fixed") else "free_0.1Pa_tau0.6"
            path = os.path.join(folder, run, "scene.json")
            if not os.path.exists(path):
                runs = sorted(d for d in os.listdir(folder)
                              if d.startswith(name.rpartition("/")[2]))
                path = os.path.join(folder, runs[0], "scene.json")
        else:
            case = self.once("full " + name, lambda: self.make_full_case(name))
            path = os.path.join(case, "scene.json")
        with open(path) as f:
            return f.read()

    def make_dislodgement(self):
        folder = os.path.join(self.root, "dislodgement")
        run_quiet(["/usr/bin/python3", os.path.join(REPO, "tutorials/dislodgement/makeScenes.py"),
                   folder, "--quick"], self.root, os.path.join(self.root, "log.makeScenes"))
        return folder

    def make_full_case(self, name):
        """A tutorial case at its own resolution, through caseToScene"""
        case = os.path.join(self.root, "full-" + name)
        shutil.rmtree(case, ignore_errors=True)
        shutil.copytree(os.path.join(REPO, CASES[name][0]), case)
        for tool in ["blockMesh", "placeParticles", "caseToScene"]:
            run_quiet([tool, "-case", case], case, os.path.join(case, "log." + tool))
        return case

    def scene_programs(self, name):
        return STATIC_SCENES[name][1] if name in STATIC_SCENES else GENERATED_SCENES[name]

    # ---- case dictionaries

    def case_template(self, name):
        """The case on its coarse mesh with its particles, ready to copy"""
        return self.once("case " + name, lambda: self.make_case(name))

    def make_case(self, name):
        source, cells, _ = CASES[name]
        case = os.path.join(self.root, "case-" + name)
        shutil.rmtree(case, ignore_errors=True)
        shutil.copytree(os.path.join(REPO, source), case,
                        ignore=shutil.ignore_patterns("[1-9]*", "processor*", "log.*"))
        if cells:
            mesh = os.path.join(case, "system/blockMeshDict")
            with open(mesh) as f:
                text = f.read()
            with open(mesh, "w") as f:
                f.write(text.replace("(%s)" % cells[0], "(%s)" % cells[1]))
        control = os.path.join(case, "system/controlDict")
        with open(control) as f:
            text = f.read()
        with open(control, "w") as f:
            f.write(cap_control(text))
        for tool in ["blockMesh", "placeParticles"]:
            run_quiet([tool, "-case", case], case, os.path.join(case, "log." + tool))
        return case


def has_solver(case_name):
    return CASES[case_name][2]


# ---- caps: accepted runs stay short -----------------------------------------------

def cap_scene(root):
    """time.end at most SCENE_STEPS of the smaller of the DEM and lattice steps the
    scene gives, when both are plain numbers; output.directory inside the case"""
    steps = []
    step = mu.json_number(root, "time.step")
    if step and step > 0:
        steps.append(step)
    tau, dx, nu = (mu.json_number(root, "fluid." + k) for k in ("tau", "spacing", "viscosity"))
    if tau is not None and dx and nu and nu > 0:
        dt = (tau - 0.5)*dx*dx/(3.0*nu)
        if dt > 0 and dt != float("inf"):
            steps.append(dt)
    end = mu.json_number(root, "time.end")
    if steps and end is not None and end > SCENE_STEPS*min(steps):
        mu.set_json_number(root, "time.end", SCENE_STEPS*min(steps))


def set_output_directory(root):
    output = root.get("output") if isinstance(root, mu.Obj) else None
    if isinstance(output, mu.Obj):
        output.set("directory", "out")
    elif isinstance(root, mu.Obj) and output is None:
        root.set("output", mu.Obj([["directory", "out"]]))


def cap_control(text):
    """endTime at most FOAM_STEPS of the smaller of deltaT and maxDeltaT past
    startTime, when they are plain numbers (every endTime entry, a duplicate too)"""
    try:
        entries, _ = mu.parse_foam(text)
    except ValueError:
        return text
    steps = [x for x in (mu.foam_number(text, k) for k in ("deltaT", "maxDeltaT"))
             if x is not None and x > 0]
    start = mu.foam_number(text, "startTime") or 0.0
    if not steps:
        return text
    cap = start + FOAM_STEPS*min(steps)
    for e in sorted((e for e in entries if e.path == "endTime" and e.kind == "scalar"),
                    key=lambda e: -e.start):
        end = float(text[e.value_start:e.value_end])
        if end == end and end > cap:
            text = text[:e.value_start] + repr(cap) + text[e.value_end:]
    return text


def cap_argv(argv):
    out = list(argv)
    for i in range(len(out) - 1):
        if out[i] == "--n" and re.fullmatch(r"\d+", out[i + 1]) \
                and MAX_SEPARATIONS < int(out[i + 1]) < 2**63:
            out[i + 1] = str(MAX_SEPARATIONS)
    return out
