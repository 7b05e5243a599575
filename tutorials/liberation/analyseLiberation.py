#!/usr/bin/env python3
"""Eroded mass and erosion rate of the liberation runs (paper 4.3, eq (28)),
and Tables 6 and 7 re-made beside the paper's values.

Usage: analyseLiberation.py RESULTS RUN...
  RUN names: attractive_<dP>, repulsive_<dP>, random_<dP>. Reads
  RESULTS/<run>/case/scene.json (caseToScene) and the particle time series of
  each method that ran (lbmDem: case/lbmDem/particles.csv; resolvedDemFoam:
  case/particles.csv). Writes RESULTS/<run>/erosion_<method>.csv,
  RESULTS/table6.{md,csv}, RESULTS/table7.{md,csv}, RESULTS/summary.json.

Eroded mass (the paper: "the volume of solid phase above the plane"): the
solid of the free particles above the plane z = 9.75 um, a spherical cap
pi h^2 (3 r - h) / 3 for a particle the plane cuts, times its density.
Erosion rate, eq (28), E = dm / (A dt): over the whole run, (m(T) - m(0)) /
(A T), A = 32 x 16 um^2 the plane's area, as Table 6 gives it (its eroded
mass over its rate and area is the length of its runs, about 0.03 s); the
per-output rate is in the CSV too. "Avg. max. flow": the fastest lattice cell
at the end of the run (lbmDem's finalMaxSpeed_m_s).
"""
import csv
import json
import os
import sys

PLANE = 9.75e-6
# Paper, Tables 6 and 7: dP [Pa] -> (avg max flow [m/s], eroded mass [kg], rate [kg/m^2 s])
TABLE6 = {1.5: (0.000329, 1.6223e-14, 0.00095), 3.0: (0.000621, 5.24498e-15, 0.00031),
          4.5: (0.001043, 4.76826e-14, 0.00279), 7.5: (0.001581, 2.70001e-14, 0.00158),
          15.0: (0.003102, 6.97355e-14, 0.00409), 75.0: (0.0151700, 2.12208e-13, 0.012434)}
# dP -> (attractive rate, repulsive rate) [kg/m^2 s]
TABLE7 = {1.5: (9.51e-4, 2.53e-3), 3.0: (3.07e-4, 3.08e-3), 4.5: (2.79e-3, 3.81e-3),
          7.5: (1.58e-3, 3.54e-3), 15.0: (4.09e-3, 4.43e-3), 75.0: (1.24e-2, 1.43e-2)}
RANDOM_PAPER = {"uniform": 0.00409, "random": 0.00170}  # 15 Pa, kg/m^2 s
METHODS = {"lbm": "lbmDem/particles.csv", "foam": "particles.csv"}

sys.path.insert(0, os.path.join(os.environ["FINES_DIR"], "bin"))
import particleTimeSeries as pts  # noqa: E402  (bin/particleTimeSeries.py)


def eroded_mass_series(path, densities, lengths):
    """[(t, mass above the plane)] and the mean downstream displacement of the
    free particles at the end (x unwrapped across the periodic boundary)."""
    free = pts.read_free(path, lengths)
    by_time = {}
    for pid, series in free.items():
        for s in series:
            by_time[s.time] = by_time.get(s.time, 0.0) + densities[pid] * pts.volume_above(
                s.radius, s.position[2], PLANE)
    shift = sum(s[-1].position[0] - s[0].position[0] for s in free.values()) / max(len(free), 1)
    return sorted(by_time.items()), shift


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    results, runs = sys.argv[1], sys.argv[2:]
    summary = {"plane_m": PLANE, "runs": {}}
    for run in runs:
        case = os.path.join(results, run, "case")
        scene = json.load(open(os.path.join(case, "scene.json")))
        lo, hi = scene["box"]["lo"], scene["box"]["hi"]
        area = (hi[0] - lo[0]) * (hi[1] - lo[1])
        default_density = scene["material"]["density"]
        densities = {int(p.get("id", k)): p.get("density", default_density)
                     for k, p in enumerate(scene["particles"])}
        kind, dp = run.split("_")
        for method, rel in METHODS.items():
            path = os.path.join(case, rel)
            if not os.path.exists(path):
                continue
            series, shift = eroded_mass_series(path, densities,
                                               [h - l for h, l in zip(hi, lo)])
            m0 = series[0][1]
            rows = []
            for k, (t, m) in enumerate(series):
                rate = (m - series[k - 1][1]) / (area * (t - series[k - 1][0])) if k else 0.0
                rows.append({"time_s": t, "erodedMass_kg": m - m0, "rate_kg_m2_s": rate})
            with open(os.path.join(results, run, "erosion_%s.csv" % method), "w",
                      newline="") as f:
                w = csv.DictWriter(f, fieldnames=list(rows[0]), lineterminator="\n")
                w.writeheader()
                w.writerows(rows)
            T = series[-1][0] - series[0][0]
            entry = {"kind": kind, "pressureDifference_Pa": float(dp), "endTime_s": T,
                     "erodedMass_kg": series[-1][1] - m0,
                     "meanFreeDisplacement_m": shift,
                     "erosionRate_kg_m2_s": (series[-1][1] - m0) / (area * T) if T > 0 else 0.0}
            stats = os.path.join(case, "lbmDem/summary.json")
            if method == "lbm" and os.path.exists(stats):
                s = json.load(open(stats))
                entry["maxFlow_m_s"] = s["finalMaxSpeed_m_s"]
                entry["cost"] = {"wallTime_s": s["wallTime_s"], "steps": s["steps"],
                                 "cells": s["cells"], "MLUPS": s["MLUPS"],
                                 "demSubSteps": s["demSubSteps"]}
            summary["runs"].setdefault(run, {})[method] = entry

    def rate(kind, dp, method):
        return summary["runs"].get("%s_%g" % (kind, dp), {}).get(method, {}).get(
            "erosionRate_kg_m2_s")

    for method in METHODS:
        have = [dp for dp in TABLE6 if rate("attractive", dp, method) is not None]
        if not have:
            continue
        lines6 = ["| dP [Pa] | max flow [m/s] (paper) | eroded mass [kg] (paper) | erosion rate "
                  "[kg/m^2 s] (paper) |", "| --- | --- | --- | --- |"]
        rows6 = []
        for dp in have:
            e = summary["runs"]["attractive_%g" % dp][method]
            p = TABLE6[dp]
            lines6.append("| %g | %.3g (%.3g) | %.3g (%.3g) | %.3g (%.3g) |"
                          % (dp, e.get("maxFlow_m_s", float("nan")), p[0], e["erodedMass_kg"],
                             p[1], e["erosionRate_kg_m2_s"], p[2]))
            rows6.append([dp, e.get("maxFlow_m_s", ""), e["erodedMass_kg"],
                          e["erosionRate_kg_m2_s"], p[0], p[1], p[2]])
        T = summary["runs"]["attractive_%g" % have[0]][method]["endTime_s"]
        with open(os.path.join(results, "table6_%s.md" % method), "w") as f:
            f.write("Table 6, attractive brine (%s, %.3g s of simulated time; the paper's runs "
                    "about 0.03 s)\n\n" % (method, T) + "\n".join(lines6) + "\n")
        with open(os.path.join(results, "table6_%s.csv" % method), "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(["pressureDifference_Pa", "maxFlow_m_s", "erodedMass_kg",
                        "erosionRate_kg_m2_s", "paperMaxFlow_m_s", "paperErodedMass_kg",
                        "paperErosionRate_kg_m2_s"])
            w.writerows(rows6)
        both = [dp for dp in have if rate("repulsive", dp, method) is not None]
        lines7 = ["| dP [Pa] | attractive [kg/m^2 s] (paper) | repulsive [kg/m^2 s] (paper) | "
                  "increase (paper) |", "| --- | --- | --- | --- |"]
        rows7 = []
        for dp in both:
            a, r = rate("attractive", dp, method), rate("repulsive", dp, method)
            pa, pr = TABLE7[dp]
            inc = ("%.0f%%" % (100.0 * (r / a - 1.0)) if a > 0
                   else "from none" if r > 0 else "none eroded")
            lines7.append("| %g | %.3g (%.3g) | %.3g (%.3g) | %s (%.0f%%) |"
                          % (dp, a, pa, r, pr, inc, 100.0 * (pr / pa - 1.0)))
            rows7.append([dp, a, r, pa, pr])
        with open(os.path.join(results, "table7_%s.md" % method), "w") as f:
            f.write("Table 7, attractive and repulsive brine (%s)\n\n" % method
                    + "\n".join(lines7) + "\n")
        with open(os.path.join(results, "table7_%s.csv" % method), "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(["pressureDifference_Pa", "attractiveRate_kg_m2_s",
                        "repulsiveRate_kg_m2_s", "paperAttractive_kg_m2_s",
                        "paperRepulsive_kg_m2_s"])
            w.writerows(rows7)

    # The expected physics, as numbers
    physics = {}
    for method in METHODS:
        a = {dp: rate("attractive", dp, method) for dp in TABLE6}
        a = {dp: v for dp, v in a.items() if v is not None}
        r = {dp: rate("repulsive", dp, method) for dp in TABLE6}
        r = {dp: v for dp, v in r.items() if v is not None}
        p = {}
        if len(a) >= 2:
            lo, hi = min(a), max(a)
            p["rateGrowsWithPressure"] = a[hi] > a[lo]
        common = [dp for dp in a if dp in r]
        if common:
            ra, rr = sum(a[dp] for dp in common), sum(r[dp] for dp in common)
            p["repulsiveOverAttractiveTotal"] = rr / ra if ra > 0 else None
            p["repulsiveErodesMore"] = rr > ra
        rnd = rate("random", 15, method)
        if rnd is not None and 15.0 in a:
            p["randomOverUniform15Pa"] = rnd / a[15.0] if a[15.0] > 0 else None
        if p:
            physics[method] = p
    summary["physics"] = physics
    summary["paper"] = {"table6": {str(k): v for k, v in TABLE6.items()},
                        "table7": {str(k): v for k, v in TABLE7.items()},
                        "random15Pa": RANDOM_PAPER}
    with open(os.path.join(results, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    for run, by in summary["runs"].items():
        for method, e in by.items():
            print("  %-16s %-4s eroded %.3g kg, rate %.3g kg/m^2 s over %.3g s"
                  % (run, method, e["erodedMass_kg"], e["erosionRate_kg_m2_s"], e["endTime_s"]))
    print("  physics: %s" % json.dumps(physics))


if __name__ == "__main__":
    main()
