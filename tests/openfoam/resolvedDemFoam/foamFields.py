"""Small readers of OpenFOAM ascii output for the resolvedDemFoam checks."""
import csv
import os
import re


def latest_time(case):
    """The latest time directory of a case (numbers other than 0 first)."""
    times = []
    for name in os.listdir(case):
        try:
            times.append((float(name), name))
        except ValueError:
            pass
    return max(times)[1]


def internal_field(path):
    """internalField of an ascii volScalarField or volVectorField: a list of
    floats or of 3-tuples (a uniform field gives one entry)."""
    text = open(path).read()
    start = text.index("internalField")
    body = text[start:text.index("boundaryField", start)]
    if "nonuniform" not in body:
        value = body.split("uniform", 1)[1].strip().rstrip(";").strip()
        if value.startswith("("):
            return [tuple(float(v) for v in value.strip("()").split())]
        return [float(value)]
    count = int(re.search(r">\s*(\d+)\s*\(", body).group(1))
    values = body[body.index("(", body.index(">")) + 1:]
    if "List<vector>" in body:
        triples = re.findall(r"\(([^()]*)\)", values)[:count]
        return [tuple(float(v) for v in t.split()) for t in triples]
    return [float(v) for v in values.split(")")[0].split()[:count]]


def particle_rows(case):
    """Rows of <case>/particles.csv as dictionaries of floats."""
    with open(os.path.join(case, "particles.csv")) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
