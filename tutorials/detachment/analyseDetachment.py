#!/usr/bin/env python3
"""Displacements of the two free fines, the tumbling event and the effects of
lubrication and brine (paper, section 4.2, Figs 14-16).

Usage: analyseDetachment.py RESULTS RUN...
  reads RESULTS/<run>/case/lbmDem/particles.csv (lbmDem) and
  RESULTS/<run>/case/particles.csv (resolvedDemFoam), whichever exist; writes
  RESULTS/<run>/displacement_<method>.csv and RESULTS/summary.json.

The free particles are those not fixed; "upstream" is the one with the
smaller x at the start. Positions are unwrapped across the periodic x
boundary (x + ix L). Displacements are from the start, horizontal along the
flow (x) and vertical away from the bed (y).

Tumbling (Fig 16): the upstream particle overtakes the downstream one, its
unwrapped x passing the other's; reported with its time and which particle
was the higher then.

Migration distance: the horizontal displacement at the end, mean of the two
particles. The lubrication effect is the migration distance without
lubrication over that with it, less one (the paper: +65% on average).
"""
import csv
import json
import os
import sys

sys.path.insert(0, os.path.join(os.environ["FINES_DIR"], "bin"))
import particleTimeSeries as pts  # noqa: E402  (bin/particleTimeSeries.py)

METHODS = {"lbm": "lbmDem/particles.csv", "foam": "particles.csv"}


def analyse(series):
    ids = sorted(series, key=lambda i: series[i][0].position[0])
    if len(ids) != 2:
        sys.exit("analyseDetachment: expected two free particles, found %d" % len(ids))
    up, down = series[ids[0]], series[ids[1]]
    n = min(len(up), len(down))
    rows = []
    tumble = None
    for k in range(n):
        u, d, u0, d0 = up[k].position, down[k].position, up[0].position, down[0].position
        t = up[k].time
        rows.append({"time_s": t,
                     "upstream_dx_m": u[0] - u0[0], "upstream_dy_m": u[1] - u0[1],
                     "downstream_dx_m": d[0] - d0[0], "downstream_dy_m": d[1] - d0[1],
                     "upstream_vx_m_s": up[k].velocity[0],
                     "downstream_vx_m_s": down[k].velocity[0]})
        if tumble is None and u[0] > d[0]:
            tumble = {"time_s": t, "upstreamHigher": u[1] > d[1],
                      "heightDifference_m": u[1] - d[1]}
    last = rows[-1]
    return rows, {
        "upstreamId": ids[0], "downstreamId": ids[1],
        "endTime_s": last["time_s"],
        "upstreamDisplacement_m": [last["upstream_dx_m"], last["upstream_dy_m"]],
        "downstreamDisplacement_m": [last["downstream_dx_m"], last["downstream_dy_m"]],
        "migrationDistance_m": 0.5 * (last["upstream_dx_m"] + last["downstream_dx_m"]),
        "tumbling": tumble,
    }


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    results, runs = sys.argv[1], sys.argv[2:]
    summary = {"runs": {}}
    for run in runs:
        case = os.path.join(results, run, "case")
        scene = json.load(open(os.path.join(case, "scene.json"))) \
            if os.path.exists(os.path.join(case, "scene.json")) else None
        for method, rel in METHODS.items():
            path = os.path.join(case, rel)
            if not os.path.exists(path):
                continue
            if scene is None:
                sys.exit("analyseDetachment: %s has no scene.json (caseToScene)" % case)
            lengths = [h - l for h, l in zip(scene["box"]["hi"], scene["box"]["lo"])]
            rows, result = analyse(pts.read_free(path, lengths))
            out = os.path.join(results, run, "displacement_%s.csv" % method)
            with open(out, "w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=list(rows[0]), lineterminator="\n")
                w.writeheader()
                w.writerows(rows)
            stats_file = os.path.join(case, "lbmDem/summary.json") if method == "lbm" else None
            if stats_file and os.path.exists(stats_file):
                s = json.load(open(stats_file))
                result["cost"] = {"wallTime_s": s["wallTime_s"], "steps": s["steps"],
                                  "cells": s["cells"], "MLUPS": s["MLUPS"]}
            summary["runs"].setdefault(run, {})[method] = result
    if not summary["runs"]:
        sys.exit("analyseDetachment: no particle time series under %s" % results)

    def distance(run, method):
        return summary["runs"].get(run, {}).get(method, {}).get("migrationDistance_m")

    effects = {}
    for method in METHODS:
        lub, nolub, rep = (distance(r, method) for r in ("attractive", "noLubrication",
                                                          "repulsive"))
        e = {}
        if lub and nolub:
            e["noLubricationOverLubrication"] = nolub / lub
            e["lubricationShortensMigration"] = nolub > lub
        if lub and rep:
            e["repulsiveOverAttractive"] = rep / lub
        if e:
            effects[method] = e
    summary["effects"] = effects
    summary["paper"] = {"noLubricationOverLubrication": 1.65,
                        "tumblingTime_s": 0.01}
    with open(os.path.join(results, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    for run, by_method in summary["runs"].items():
        for method, r in by_method.items():
            t = r["tumbling"]
            print("  %-14s %-4s migration %.3g m at %.3g s, tumbling %s"
                  % (run, method, r["migrationDistance_m"], r["endTime_s"],
                     "at %.3g s" % t["time_s"] if t else "not (yet)"))
    for method, e in effects.items():
        if "noLubricationOverLubrication" in e:
            print("  %s: migration without lubrication %+.0f%% of that with it (paper +65%%)"
                  % (method, 100 * (e["noLubricationOverLubrication"] - 1)))


if __name__ == "__main__":
    main()
