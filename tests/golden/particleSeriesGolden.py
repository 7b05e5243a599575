#!/usr/bin/python3
"""Golden reference of a solver's particle time series (particles.csv, the
format of src/dem/particleTimeSeries.h, written by demRun, lbmDem and
resolvedDemFoam): every particle's unwrapped position, velocity,
angular velocity and forces by origin (hydrodynamic, DLVO, lubrication,
contact) at chosen output times, compared with (or, with
FINES_REGENERATE_GOLDEN=1, written to) a reference file of tests/reference/.

usage: particleSeriesGolden.py --reference FILE --outputs 1,20
           --box-length LX,LY,LZ --what TEXT --generator TEXT
           (--series particles.csv [--input FILE ...]
            | --run EXECUTABLE --scene SCENE --work DIR [--set KEY=JSON ...])
           [--relative R] [--floor F] [--position-relative R]

With --series the series is read as it is; with --run the scene file is
copied to the work folder (with the --set edits, e.g. time.end=5e-4), the
executable (demRun, lbmDem) run on it, and the particles.csv of its output
directory read. The scene of the reference is the text of the scene and of
each --input file (the case's dictionaries), named by their paths in the
project, without comments, with the edits: a reference of another input is
reported as such. The CSV holds 12 significant digits: a relative tolerance
under about 1e-11 would fail on the printing alone.
"""
import argparse
import csv
import json
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compareGolden  # noqa: E402

VECTORS = [
    # name, unit, columns
    ("velocity", "m/s", ("vx_m_s", "vy_m_s", "vz_m_s")),
    ("angularVelocity", "rad/s", ("wx_rad_s", "wy_rad_s", "wz_rad_s")),
    ("hydrodynamicForce", "N", ("fhx_N", "fhy_N", "fhz_N")),
    ("dlvoForce", "N", ("fdlvox_N", "fdlvoy_N", "fdlvoz_N")),
    ("lubricationForce", "N", ("flubx_N", "fluby_N", "flubz_N")),
    ("contactForce", "N", ("fcx_N", "fcy_N", "fcz_N")),
    ("hydrodynamicTorque", "N m", ("thx_N_m", "thy_N_m", "thz_N_m")),
]


ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def uncommented_lines(text):
    """The lines of an input without its comments (// and /* */, as in scene
    files and OpenFOAM dictionaries) and blank lines: what it says, not how it
    is annotated."""
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    lines = (re.sub(r"//.*", "", line).strip() for line in text.splitlines())
    return [line for line in lines if line]


def project_name(path):
    return os.path.relpath(os.path.abspath(path), ROOT)


def run_scene(args):
    """Copy the scene to the work folder with the edits, run the executable on
    it; the path of its particles.csv, or None (with a FAILED line) when it
    fails."""
    with open(args.scene) as f:
        text = f.read()
    document = json.loads("\n".join(uncommented_lines(text)))
    for item in args.set:
        key, _, value = item.partition("=")
        *parents, last = key.split(".")
        section = document
        for name in parents:
            section = section.setdefault(name, {})
        section[last] = json.loads(value)
    if args.set:
        text = json.dumps(document, indent=1)
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    name = os.path.basename(args.scene)
    with open(os.path.join(args.work, name), "w") as f:
        f.write(text)
    log = os.path.join(args.work, "log." + os.path.basename(args.run))
    with open(log, "w") as f:
        status = subprocess.call([args.run, name], cwd=args.work, stdout=f,
                                 stderr=subprocess.STDOUT)
    if status != 0:
        with open(log) as f:
            print("".join(f.readlines()[-20:]))
        print("FAILED: %s %s exits %d" % (args.run, name, status))
        return None
    directory = document.get("output", {}).get("directory", ".")
    return os.path.join(args.work, directory, "particles.csv")


def read_outputs(path):
    """The rows of the series grouped by output time, in order, each sorted by id."""
    outputs, times = [], []
    with open(path) as f:
        for row in csv.DictReader(f):
            t = float(row["time_s"])
            if not times or t != times[-1]:
                times.append(t)
                outputs.append([])
            outputs[-1].append(row)
    return times, [sorted(rows, key=lambda r: int(r["id"])) for rows in outputs]


def unwrapped(rows, length):
    """Positions counting the periodic images crossed, x + i L: a centre on a
    periodic face is written as 0 or as L with one image less, by round-off."""
    axes = list(zip(("x_m", "y_m", "z_m"), ("ix", "iy", "iz"), length))
    return [[float(r[x]) + int(r[i]) * l for x, i, l in axes] for r in rows]


def quantities_at(k, time, rows, args):
    at = "output %d" % k
    column = lambda names: [[float(r[n]) for n in names] for r in rows]  # noqa: E731
    out = [
        compareGolden.quantity("time", at, "s", [[time]] * len(rows), 1e-11, 0.0),
        compareGolden.quantity("id", at, "-", [[int(r["id"])] for r in rows], 0.0, 0.0),
        compareGolden.quantity("position", at, "m", unwrapped(rows, args.box_length),
                               args.position_relative, 0.0, 1e-18),
    ]
    for name, unit, names in VECTORS:
        out.append(compareGolden.quantity(name, at, unit, column(names), args.relative,
                                          args.floor, 1e-300))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--series")
    parser.add_argument("--run", help="the executable to run on --scene")
    parser.add_argument("--scene")
    parser.add_argument("--work", help="the folder --run runs in (emptied first)")
    parser.add_argument("--set", action="append", default=[],
                        help="KEY=JSON: an edit of the scene, KEY dotted (time.end=5e-4)")
    parser.add_argument("--reference", required=True)
    parser.add_argument("--outputs", required=True, help="output indices, 0 the first row block")
    parser.add_argument("--what", required=True)
    parser.add_argument("--generator", required=True)
    parser.add_argument("--input", action="append", default=[],
                        help="an input file whose text is part of the scene")
    parser.add_argument("--relative", type=float, default=1e-9)
    parser.add_argument("--floor", type=float, default=1e-11,
                        help="absolute floor as a fraction of a quantity's largest component")
    # 12 printed digits: one in the last digit is 1e-12 to 1e-11 relative
    parser.add_argument("--position-relative", type=float, default=1e-11)
    parser.add_argument("--box-length", required=True,
                        type=lambda t: [float(v) for v in t.split(",")],
                        help="Lx,Ly,Lz [m]: the periodic lengths, for the unwrapped positions")
    args = parser.parse_args()
    if bool(args.series) == bool(args.run) or (args.run and not (args.scene and args.work)):
        parser.error("give --series, or --run with --scene and --work")

    series = args.series or run_scene(args)
    if not series:
        return 1
    times, outputs = read_outputs(series)
    wanted = [int(k) for k in args.outputs.split(",")]
    if max(wanted) >= len(outputs):
        print("FAILED: %s: %d output times, the reference asks for output %d"
              % (series, len(outputs), max(wanted)))
        return 1
    scene = {}
    for path in args.input + ([args.scene] if args.scene else []):
        with open(path) as f:
            scene[project_name(path)] = uncommented_lines(f.read())
    if args.set:
        scene["edits"] = args.set
    scene["outputs"] = wanted
    scene["boxLength"] = args.box_length
    quantities = []
    for k in wanted:
        quantities += quantities_at(k, times[k], outputs[k], args)
    ref = compareGolden.reference(args.what, args.generator, scene, quantities)
    return compareGolden.report(compareGolden.compare_or_write(args.reference, ref))


if __name__ == "__main__":
    sys.exit(main())
