#!/usr/bin/env python3
"""Figs 19-21, 23 and 24 of the paper from the liberation results.

Usage: plotLiberation.py RESULTS
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LINES = {"lbm": "-", "foam": "--"}
NAMES = {"lbm": "lbmDem", "foam": "resolvedDemFoam"}


def load(path):
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def mass_figure(results, runs, labels, name, title):
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    drawn = False
    for k, (run, label) in enumerate(zip(runs, labels)):
        for method, ls in LINES.items():
            path = os.path.join(results, run, "erosion_%s.csv" % method)
            if not os.path.exists(path):
                continue
            rows = load(path)
            ax.plot([1e3 * r["time_s"] for r in rows], [r["erodedMass_kg"] for r in rows],
                    ls=ls, color="C%d" % k, label="%s, %s" % (label, NAMES[method]))
            drawn = True
    if not drawn:
        plt.close(fig)
        return
    ax.set_xlabel("time [ms]")
    ax.set_ylabel("eroded mass above z = 9.75 um [kg]")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(results, name), dpi=130)
    plt.close(fig)


def main():
    results = sys.argv[1]
    summary = json.load(open(os.path.join(results, "summary.json")))
    pressures = [1.5, 3, 4.5, 7.5, 15, 75]
    for kind, name, fig in (("attractive", "fig19_attractive.png", "Fig 19"),
                            ("repulsive", "fig21_repulsive.png", "Fig 21")):
        runs = ["%s_%g" % (kind, dp) for dp in pressures]
        mass_figure(results, runs, ["%g Pa" % dp for dp in pressures], name,
                    "Eroded mass, %s brine (paper %s)" % (kind, fig))
    mass_figure(results, ["attractive_7.5", "repulsive_7.5"], ["attractive", "repulsive"],
                "fig20_brine7.5Pa.png", "Attractive and repulsive brine at 7.5 Pa (paper Fig 20)")
    mass_figure(results, ["attractive_15", "random_15"], ["uniform radii", "random radii"],
                "fig23_randomRadius.png", "Uniform and random radii at 15 Pa (paper Fig 23)")

    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    paper = summary["paper"]["table7"]
    dps = sorted(float(k) for k in paper)
    ax.plot(dps, [paper[str(dp)][0] for dp in dps], "k:o", mfc="none", label="paper, attractive")
    ax.plot(dps, [paper[str(dp)][1] for dp in dps], "k:s", mfc="none", label="paper, repulsive")
    for method, ls in LINES.items():
        for kind, mk in (("attractive", "o"), ("repulsive", "s")):
            pts = [(e[method]["pressureDifference_Pa"], e[method]["erosionRate_kg_m2_s"])
                   for run, e in summary["runs"].items()
                   if run.startswith(kind) and method in e]
            if pts:
                pts.sort()
                ax.plot([p[0] for p in pts], [p[1] for p in pts], ls=ls, marker=mk,
                        label="%s, %s" % (kind, NAMES[method]))
    ax.set_xscale("log")
    ax.set_xlabel("pressure difference [Pa]")
    ax.set_ylabel("erosion rate [kg/m^2 s]")
    ax.set_title("Erosion rate against the pressure difference (paper Fig 24)", fontsize=10)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(results, "fig24_erosionRate.png"), dpi=130)
    plt.close(fig)


if __name__ == "__main__":
    main()
