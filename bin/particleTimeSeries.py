"""The project's particle time series (particles.csv, src/dem/particleTimeSeries)
read from Python: one place for the tutorials' analyses and compareMethods.

    import particleTimeSeries as pts       (bin/ is on sys.path, see below)
    free = pts.read_free(path, lengths)    {id: [Sample]} of the free particles

Columns: src/dem/sceneFormat.md, "Outputs of demRun". Positions are unwrapped
across the periodic boundaries: x + ix L per axis (ix counts the images
crossed), so displacements are continuous.

Scripts outside bin/ import it with
    sys.path.insert(0, os.path.join(os.environ["FINES_DIR"], "bin"))
(etc/bashrc sets FINES_DIR).
"""
import csv
import math
from collections import namedtuple

#- One output of one particle: time [s], unwrapped centre [m], velocity
#  [m/s], hydrodynamic force [N], radius [m]
Sample = namedtuple("Sample", "time position velocity force radius")


def read_free(path, lengths):
    """{id: [Sample, ...]} of the particles that are not fixed, in time order;
    lengths: the box lengths [m] along x, y, z (periodic images)."""
    out = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            if row["fixed"] not in ("0", "false", "False"):
                continue
            out.setdefault(int(row["id"]), []).append(Sample(
                float(row["time_s"]),
                [float(row[a + "_m"]) + int(row["i" + a]) * L for a, L in zip("xyz", lengths)],
                [float(row["v%s_m_s" % a]) for a in "xyz"],
                [float(row["fh%s_N" % a]) for a in "xyz"],
                float(row["radius_m"])))
    return out


def volume_above(radius, centre, plane):
    """Volume [m^3] of a sphere (centre height, plane height along one axis)
    above the plane: a spherical cap pi h^2 (3 r - h) / 3, h the part above."""
    h = centre + radius - plane
    if h <= 0.0:
        return 0.0
    if h >= 2.0 * radius:
        return 4.0 / 3.0 * math.pi * radius ** 3
    return math.pi * h * h * (3.0 * radius - h) / 3.0
