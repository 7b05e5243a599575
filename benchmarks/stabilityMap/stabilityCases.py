"""Scene and case writers and runners for the stability map (benchmarks/stabilityMap/run).

Every point of a sweep is one tiny run of one method:
  lbm   lbmDem scene.json            (the lattice Boltzmann reference, src/dem/sceneFormat.md)
  dem   demRun scene.json            (the DEM alone, the same scene without fluid)
  foam  blockMesh + resolvedDemFoam  (an OpenFOAM case written here, src/demCloud/README.md)

A run gives a result dict: exit status, wall time, whether it completed, the failure's first line,
the detector that fired (classified from the message), whether a last good state was written, and
the particle time series for the sweep's plausibility check (a run that completed with garbage is
the case no detector caught).
"""
import csv
import json
import math
import os
import re
import shutil
import subprocess
import time

# Units SI throughout
RHO_F = 1000.0      # water [kg/m^3]
NU = 1e-6           # [m^2/s]
MU = RHO_F * NU     # [Pa s]


def sphere_mass(radius, density):
    return 4.0 / 3.0 * math.pi * radius**3 * density


# ------------------------------------------------------------------ scenes (lbmDem, demRun)

def write_scene(path, box_hi, boundaries, particles, material, forces, time_section,
                output_interval, fluid=None, lock_rotation=False, description=""):
    """A JSON scene of src/dem/sceneFormat.md; the box starts at the origin."""
    scene = {
        "description": description,
        "box": {"lo": [0.0, 0.0, 0.0], "hi": list(box_hi), "boundaries": list(boundaries)},
        "material": material,
        "forces": forces,
        "particles": particles,
        "lockRotation": lock_rotation,
        "time": time_section,
        "output": {"interval": output_interval, "directory": "results",
                   "progressInterval": 1e9},
    }
    if fluid is not None:
        scene["fluid"] = fluid
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        json.dump(scene, f, indent=1)
    return path


def lattice_dt(tau, dx, nu=NU):
    """Eq (19): dt = (tau - 1/2) dx^2 / (3 nu)."""
    return (tau - 0.5) * dx * dx / (3.0 * nu)


def lattice_sound_speed(tau, dx, nu=NU):
    """c_s = dx / (sqrt(3) dt) [m/s]: the lattice Mach number is u / c_s."""
    return dx / (math.sqrt(3.0) * lattice_dt(tau, dx, nu))


# ------------------------------------------------------------------ OpenFOAM cases

FOAM_HEADER = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    location    "{loc}";
    object      {obj};
}}
"""


def _foam_file(case, rel, cls, body):
    path = os.path.join(case, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    loc, obj = os.path.split(rel)
    with open(path, "w") as f:
        f.write(FOAM_HEADER.format(cls=cls, loc=loc, obj=obj) + body)


def _vec(v):
    return "(" + " ".join(f"{x:.12g}" for x in v) + ")"


def write_foam_case(case, box_hi, cells, boundaries, particles, cloud, body_force=(0, 0, 0),
                    delta_t=1e-7, end_time=1e-5, write_interval=None, adjust=False, max_co=0.5,
                    max_delta_t=1.0, n_correctors=4, max_diffusion=None, write_format="ascii"):
    """A resolvedDemFoam case in CASE: a one-block box 0..box_hi with cells[a] cells per axis,
    boundaries[a] 'periodic' (cyclic pair) or 'wall'; particles as dicts (radius, position, and
    optional fixed, velocity, density, and the scene's id, appliedForce, appliedTorque,
    lockTranslation, lockRotation); cloud: the demCloudProperties entries after material
    (text). Fixed deltaT unless adjust (then maxCo / maxDeltaT)."""
    shutil.rmtree(case, ignore_errors=True)
    lo_names = [("left", "right"), ("bottom", "top"), ("back", "front")]
    faces = [("(0 4 7 3)", "(1 2 6 5)"), ("(0 1 5 4)", "(3 7 6 2)"), ("(0 3 2 1)", "(4 5 6 7)")]
    patches, u_bc, p_bc = [], [], []
    for a in range(3):
        lo, hi = lo_names[a]
        if boundaries[a] == "periodic":
            patches.append(f"    {lo} {{ type cyclic; neighbourPatch {hi}; faces ({faces[a][0]}); }}")
            patches.append(f"    {hi} {{ type cyclic; neighbourPatch {lo}; faces ({faces[a][1]}); }}")
            u_bc.append(f"    \"({lo}|{hi})\" {{ type cyclic; }}")
            p_bc.append(f"    \"({lo}|{hi})\" {{ type cyclic; }}")
        else:
            patches.append(f"    {lo} {{ type wall; faces ({faces[a][0]}); }}")
            patches.append(f"    {hi} {{ type wall; faces ({faces[a][1]}); }}")
            u_bc.append(f"    \"({lo}|{hi})\" {{ type noSlip; }}")
            p_bc.append(f"    \"({lo}|{hi})\" {{ type zeroGradient; }}")
    X, Y, Z = box_hi
    _foam_file(case, "system/blockMeshDict", "dictionary", f"""
scale 1;
vertices
(
    (0 0 0) ({X:.12g} 0 0) ({X:.12g} {Y:.12g} 0) (0 {Y:.12g} 0)
    (0 0 {Z:.12g}) ({X:.12g} 0 {Z:.12g}) ({X:.12g} {Y:.12g} {Z:.12g}) (0 {Y:.12g} {Z:.12g})
);
blocks ( hex (0 1 2 3 4 5 6 7) ({cells[0]} {cells[1]} {cells[2]}) simpleGrading (1 1 1) );
boundary
(
{chr(10).join(patches)}
);
""")
    wi = write_interval if write_interval else end_time / 10
    extra = f"maxDiffusionNumber {max_diffusion:g};\n" if max_diffusion else ""
    _foam_file(case, "system/controlDict", "dictionary", f"""
application     resolvedDemFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {end_time:.12g};
deltaT          {delta_t:.12g};
adjustTimeStep  {"yes" if adjust else "no"};
maxCo           {max_co:g};
maxDeltaT       {max_delta_t:.12g};
{extra}writeControl    {"adjustableRunTime" if adjust else "runTime"};
writeInterval   {wi:.12g};
purgeWrite      2;
writeFormat     {write_format};
writePrecision  12;
writeCompression off;
timeFormat      general;
timePrecision   10;
runTimeModifiable false;
""")
    _foam_file(case, "system/fvSchemes", "dictionary", """
ddtSchemes      { default Euler; }
gradSchemes     { default Gauss linear; }
divSchemes      { default none; div(phi,U) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes   { default corrected; }
""")
    _foam_file(case, "system/fvSolution", "dictionary", f"""
solvers
{{
    p {{ solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0.01; }}
    pFinal {{ $p; relTol 0; }}
    "(U|UFinal)" {{ solver PBiCGStab; preconditioner DILU; tolerance 1e-12; relTol 0; }}
}}
PIMPLE
{{
    momentumPredictor   yes;
    nOuterCorrectors    1;
    nCorrectors         {n_correctors};
    nNonOrthogonalCorrectors 0;
    pRefCell            0;
    pRefValue           0;
}}
""")
    _foam_file(case, "constant/transportProperties", "dictionary",
               f"\ntransportModel Newtonian;\nnu {NU:g};\nrho {RHO_F:g};\n")
    _foam_file(case, "constant/fvOptions", "dictionary", f"""
drive
{{
    type            vectorSemiImplicitSource;
    selectionMode   all;
    volumeMode      specific;
    injectionRateSuSp {{ U ({_vec(body_force)} 0); }}
}}
""")
    lists = {"radius": [], "position": [], "fixed": [], "velocity": [], "density": []}
    for p in particles:
        lists["radius"].append(f"{p['radius']:.12g}")
        lists["position"].append(_vec(p["position"]))
        lists["fixed"].append("1" if p.get("fixed") else "0")
        lists["velocity"].append(_vec(p.get("velocity", (0, 0, 0))))
        lists["density"].append(f"{p.get('density', 2650):.12g}")
    # The scene's optional keys, listed only when a particle has one
    for key, text in (("id", str), ("appliedForce", _vec), ("appliedTorque", _vec),
                      ("lockTranslation", lambda v: "1" if v else "0"),
                      ("lockRotation", lambda v: "1" if v else "0")):
        if any(key in p for p in particles):
            default = (0, 0, 0) if key.startswith("applied") else False
            lists[key] = [text(p.get(key, default)) for p in particles]
    parts = "\n".join(f"{k} ({' '.join(v)});" for k, v in lists.items())
    _foam_file(case, "constant/demParticles", "dictionary", "\n" + parts + "\n")
    _foam_file(case, "constant/demCloudProperties", "dictionary",
               "\n" + cloud + "\nparticles { #include \"demParticles\" }\n")
    for field, cls, dim, value, bcs in (("U", "volVectorField", "[0 1 -1 0 0 0 0]", "(0 0 0)", u_bc),
                                        ("p", "volScalarField", "[0 2 -2 0 0 0 0]", "0", p_bc)):
        _foam_file(case, f"0/{field}", cls, f"""
dimensions {dim};
internalField uniform {value};
boundaryField
{{
{chr(10).join(bcs)}
}}
""")
    return case


# ------------------------------------------------------------------ detectors

# What fired, from the failure text and the exit status; the first pattern that matches names
# it. The patterns are the messages of DemSystem::check, lbmDem's checkFluid, the scene checks and
# resolvedDemFoam's FatalErrors (its run-time detectors included by their key words).
STARTUP = [
    ("startup: Mach estimate", r"Poiseuille estimate"),
    ("startup: step bound", r"exceeds (the bound of eq \(14\)|the lubrication bound)|demSubSteps|time\.step"),
    ("startup: light particle", r"lightParticleDensityRatio"),
    ("startup: input", r"."),
]
RUNTIME = [
    ("energy", r"energy"),
    ("overlap", r"overlap"),
    ("relaxation time", r"relaxation time"),
    ("Courant", r"Courant|diffusion number"),
    ("Mach", r"Mach"),
    ("non-finite fluid", r"^(the )?fluid state is not finite|^[^;]*non-finite (U|p)\b"),
    ("left domain", r"left the domain|through the (lower|upper)"),
    ("non-finite particle", r"particle.*non-finite|non-finite state|particle.*\b(nan|inf)\b"),
    ("non-finite fluid", r"fluid state is not finite|non-finite|not finite|\bnan\b"),
]


def classify(message, exit_status, startup=None):
    """The detector's name: exit 1 (or STARTUP true) a start-up check, exit 2 / FatalError a
    run-time detector, a signal a crash no detector caught."""
    if exit_status == 0:
        return ""
    if exit_status is None:
        return "timeout"
    if exit_status < 0 or exit_status > 128:
        sig = -exit_status if exit_status < 0 else exit_status - 128
        return "crash (SIGFPE)" if sig == 8 else f"crash (signal {sig})"
    table = STARTUP if (startup if startup is not None else exit_status == 1) else RUNTIME
    for name, pattern in table:
        if re.search(pattern, message or "", re.IGNORECASE):
            return name
    return "other"


def _first_line(text):
    for line in text.splitlines():
        line = line.strip()
        if line:
            return line
    return ""


def _run(cmd, cwd, log, timeout):
    start = time.monotonic()
    env = dict(os.environ, OMP_NUM_THREADS="1")
    with open(log, "w") as out:
        try:
            rc = subprocess.run(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT, env=env,
                                timeout=timeout).returncode
        except subprocess.TimeoutExpired:
            rc = None
    return rc, time.monotonic() - start


def read_series(path):
    """Particle time series rows (floats) of particles.csv, [] if absent."""
    if not os.path.exists(path):
        return []
    with open(path) as f:
        rows = []
        for r in csv.DictReader(f):
            try:
                rows.append({k: float(v) for k, v in r.items()})
            except (TypeError, ValueError):
                pass
        return rows


def run_scene(app, scene, timeout):
    """lbmDem or demRun on SCENE (its output folder results/ next to it)."""
    folder = os.path.dirname(scene)
    out = os.path.join(folder, "results")
    shutil.rmtree(out, ignore_errors=True)
    log = os.path.join(folder, f"log.{app}")
    rc, wall = _run([app, os.path.basename(scene)], folder, log, timeout)
    text = open(log, errors="replace").read()
    summary = {}
    if os.path.exists(os.path.join(out, "summary.json")):
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
    if rc is None:
        message = f"timeout after {timeout} s (no detector stopped it)"
    elif rc == 0:
        message = ""
    elif "failure" in summary:
        message = summary["failure"]
    elif rc < 0 or rc > 128:
        tail = [l for l in text.splitlines() if l.strip()]
        message = f"crashed, signal {-rc if rc < 0 else rc - 128}: " + (tail[-1] if tail else "")
    else:
        lines = [l for l in text.splitlines() if l.startswith(f"{app}:") and "warning" not in l]
        message = lines[-1][len(app) + 2:] if lines else (_first_line(text[-2000:]) or f"exit {rc}")
    return {
        "exit": "timeout" if rc is None else rc,
        "wall": wall,
        "completed": rc == 0,
        "message": _first_line(message),
        "detector": classify(message, rc),
        "lastGood": os.path.exists(os.path.join(out, "lastGoodState.csv")),
        "rows": read_series(os.path.join(out, "particles.csv")),
        "summary": summary,
        "log": log,
    }


def run_foam(case, timeout):
    """blockMesh and resolvedDemFoam in CASE."""
    rc, _ = _run(["blockMesh", "-case", case], case, os.path.join(case, "log.blockMesh"), 120)
    if rc != 0:
        raise RuntimeError(f"blockMesh failed in {case} (log.blockMesh)")
    log = os.path.join(case, "log.resolvedDemFoam")
    rc, wall = _run(["resolvedDemFoam", "-case", case], case, log, timeout)
    text = open(log, errors="replace").read()
    message = ""
    if rc is None:
        message = f"timeout after {timeout} s (no detector stopped it)"
    elif rc < 0 or rc > 128:
        tail = [l for l in text.splitlines() if l.strip()]
        message = f"crashed, signal {-rc if rc < 0 else rc - 128}: " + (tail[-1] if tail else "")
        if "Floating point exception" in text or "sigFpe" in text:
            message += " (OpenFOAM's sigFpe trap: no detector fired)"
    elif rc != 0:
        m = re.search(r"--> FOAM FATAL (IO )?ERROR.*?\n(.*?)(\n\s*\n|\nFOAM exiting|\Z)", text, re.S)
        if m:
            message = " ".join(l.strip() for l in m.group(2).splitlines() if l.strip())
            if m.group(1):
                message = "FOAM FATAL IO ERROR: " + message
        else:
            message = f"exit {rc}: " + _first_line("\n".join(text.splitlines()[-5:]))
    times = [float(m) for m in re.findall(r"^Time = (\S+)", text, re.M)]
    # A FatalError before the first step is a start-up check
    startup = rc not in (0, None) and 0 < rc <= 128 and (len(times) == 0 or "FATAL IO" in message)
    return {
        "exit": "timeout" if rc is None else rc,
        "wall": wall,
        "completed": rc == 0,
        "message": _first_line(message) if len(message) < 400 else message[:400],
        "detector": classify(message, rc, startup),
        "lastGood": bool(re.search(r"last good", text, re.I)),
        "rows": read_series(os.path.join(case, "particles.csv")),
        "summary": {"steps": len(times), "lastTime": times[-1] if times else 0.0},
        "log": log,
    }
