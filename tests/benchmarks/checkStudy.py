#!/usr/bin/env python3
"""Smoke check of a study script's outputs (benchmarks/speedAccuracy/run -quick,
benchmarks/stabilityMap/run -quick): the CSV has rows, every number in it is
finite where given, the PNG and the summary exist; for the stability map, the
sweeps end at a failure that a named detector caught.

Usage: checkStudy.py speedAccuracy|stabilityMap OUTPUT_DIR
"""
import csv
import math
import os
import sys

study, out = sys.argv[1], sys.argv[2]
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


path = os.path.join(out, study + ".csv")
rows = list(csv.DictReader(open(path))) if os.path.exists(path) else []
check(len(rows) >= 4, "%s: %d rows" % (path, len(rows)))
check(os.path.getsize(os.path.join(out, study + ".png")) > 10000
      if os.path.exists(os.path.join(out, study + ".png")) else False, study + ".png written")
check(os.path.exists(os.path.join(out, "summary.md")), "summary.md written")


def finite(r, keys):
    try:
        return all(math.isfinite(float(r[k])) for k in keys)
    except (KeyError, TypeError, ValueError):
        return False


if study == "speedAccuracy":
    ok_rows = [r for r in rows if r.get("status") == "ok"]
    check(len(ok_rows) >= 4 and all(finite(r, ("value", "error", "cpu_s")) for r in ok_rows),
          "%d stable runs, each with a finite value, error and CPU time" % len(ok_rows))
else:
    check(all(finite(r, ("wall_s",)) for r in rows), "every point has its wall time")
if study == "speedAccuracy":
    methods = {r.get("method") for r in rows}
    check({"lbmDem", "resolvedDemFoam"} <= methods, "both methods measured (%s)" % sorted(methods))
else:
    outcomes = {r.get("outcome") for r in rows}
    check("failed" in outcomes and "ok" in outcomes,
          "the sweeps have stable points and failures caught (%s)" % sorted(outcomes))
    caught = [r for r in rows if r.get("outcome") == "failed"]
    check(all(r.get("detector") for r in caught), "every caught failure names its detector")
if failures:
    sys.exit("checkStudy: %d check(s) failed" % len(failures))
print("checkStudy: all checks passed")
