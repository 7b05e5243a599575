#!/usr/bin/env python3
"""Figs 14 and 15 of the paper: horizontal and vertical displacement of the
two free fines against time, with and without lubrication (Fig 14) and for
the attractive and repulsive brines (Fig 15), every method overlaid; and,
for each run in which the upstream fine overtakes the other (summary.json's
tumbling, Fig 16), its two fines with the moment marked.

Usage: plotDetachment.py RESULTS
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


def figure(results, runs, labels, name, title, mark=None):
    """mark: a time [s] drawn as a vertical line on both panels"""
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    colours = ["C0", "C1"]
    for run, label, colour in zip(runs, labels, colours):
        for method, ls in LINES.items():
            path = os.path.join(results, run, "displacement_%s.csv" % method)
            if not os.path.exists(path):
                continue
            rows = load(path)
            t = [1e3 * r["time_s"] for r in rows]
            for which, marker in (("upstream", "o"), ("downstream", "s")):
                kw = dict(color=colour, ls=ls, marker=marker, markevery=max(1, len(t) // 8),
                          ms=4, label="%s, %s particle, %s" % (label, which, NAMES[method]))
                a.plot(t, [1e6 * r[which + "_dx_m"] for r in rows], **kw)
                b.plot(t, [1e6 * r[which + "_dy_m"] for r in rows], **kw)
    for ax, what in ((a, "(a) horizontal"), (b, "(b) vertical")):
        if mark is not None:
            ax.axvline(1e3 * mark, color="grey", lw=0.8, ls=":")
        ax.set_xlabel("time [ms]")
        ax.set_ylabel("%s displacement [um]" % what.split()[1])
        ax.set_title(what)
    a.legend(fontsize=7)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(os.path.join(results, name), dpi=130)
    plt.close(fig)


def main():
    results = sys.argv[1]
    figure(results, ["attractive", "noLubrication"], ["lubrication", "no lubrication"],
           "fig14_lubrication.png", "Detachment test: lubrication on and off (paper Fig 14)")
    figure(results, ["attractive", "repulsive"], ["attractive (3000 mg/L)", "repulsive (110 mg/L)"],
           "fig15_dlvo.png", "Detachment test: attractive and repulsive brine (paper Fig 15)")
    summary = os.path.join(results, "summary.json")
    runs = {}
    if os.path.exists(summary):
        with open(summary) as f:
            runs = json.load(f)["runs"]
    for run, methods in runs.items():
        times = [r["tumbling"]["time_s"] for r in methods.values() if r.get("tumbling")]
        if times:
            figure(results, [run], [run], "fig16_tumbling_%s.png" % run,
                   "Detachment test: %s, the upstream fine overtakes at %.1f ms "
                   "(paper Fig 16)" % (run, 1e3 * min(times)), min(times))


if __name__ == "__main__":
    main()
