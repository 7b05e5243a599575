#!/usr/bin/env python3
"""Figs 9-12 of the paper from results/forces.csv and results/dislodgement.csv.

Usage: plotDislodgement.py RESULTS_FOLDER
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k, v in r.items():
            try:
                r[k] = float(v)
            except ValueError:
                r[k] = v == "True" if v in ("True", "False") else v
    return rows


def main():
    results = sys.argv[1]
    forces = load(os.path.join(results, "forces.csv"))
    dis = load(os.path.join(results, "dislodgement.csv"))
    summary = json.load(open(os.path.join(results, "summary.json")))
    tau0 = summary["defaultTau"]
    taus = sorted({r["tau"] for r in forces})

    def sel(rows, fixed, tau, cpd=8):
        out = [r for r in rows if r["topFixed"] == fixed and r["tau"] == tau
               and r.get("cellsPerDiameter", 8) == cpd]
        return sorted(out, key=lambda r: r["maxVelocity_m_s"])

    def v_um(rows):
        return [1e3 * r["maxVelocity_m_s"] for r in rows]  # mm/s

    style = {tau0: dict(marker="o", ls="-"), 1.0: dict(marker="s", ls="--", mfc="none")}

    def force_panels(fixed, name, title, chis):
        fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
        ref = dis_for(fixed, tau0)
        for tau in taus:
            s = sel(forces, fixed, tau)
            if not s:
                continue
            lab = "LBM-DEM, tau = %g%s" % (tau, " (paper)" if tau == 1.0 else "")
            a.plot(v_um(s), [1e12 * r["drag_N"] for r in s], label=lab, **style.get(tau, {}))
            b.plot(v_um(s), [1e15 * r["lift_N"] for r in s], label=lab, **style.get(tau, {}))
        fine = [r for r in forces if r["cellsPerDiameter"] == 16 and r["topFixed"] == fixed]
        if fine:
            a.plot(v_um(fine), [1e12 * r["drag_N"] for r in fine], "k*", ms=10,
                   label="16 cells per diameter")
            b.plot(v_um(fine), [1e15 * r["lift_N"] for r in fine], "k*", ms=10)
        a.plot(v_um(ref), [1e12 * r["dragHeleShawOmega60_N"] for r in ref], "r:",
               label="Hele-Shaw eq (9), omega = 60")
        for chi in chis:
            b.plot(v_um(ref), [1e15 * r["liftHeleShawChi%d_N" % chi] for r in ref], ":",
                   label="Hele-Shaw eq (9), chi = %d" % chi)
        a.set_xlabel("maximum flow velocity [mm/s]")
        b.set_xlabel("maximum flow velocity [mm/s]")
        a.set_ylabel("drag on the top particle [pN]")
        b.set_ylabel("lift on the top particle [fN]")
        # The simulated lift lies orders of magnitude below eq (9): log axes
        lifts = [r["lift_N"] for r in forces if r["topFixed"] == fixed]
        if min(lifts) > 0.0:
            b.set_xscale("log")
            b.set_yscale("log")
        else:
            b.set_yscale("symlog", linthresh=1e-3)
        a.set_title("(a) drag")
        b.set_title("(b) lift")
        a.legend(fontsize=8)
        b.legend(fontsize=8)
        fig.suptitle(title)
        fig.tight_layout()
        fig.savefig(os.path.join(results, name), dpi=130)
        plt.close(fig)

    def dis_for(fixed, tau):
        return sel(dis, fixed, tau)

    force_panels(False, "fig9_freeParticle.png",
                 "Free top particle: forces at t = %.3g s (paper Fig 9)"
                 % sel(forces, False, tau0)[0]["time_s"], [1190])
    force_panels(True, "fig10_fixedParticle.png",
                 "Fixed top particle: steady forces (paper Fig 10)", [1190, 250])

    for name, chi, title in (("fig11_dislodgementNumber.png", 1190,
                              "Dislodgement number eq (27), chi = 1190 (paper Fig 11)"),
                             ("fig12_chi250.png", 250,
                              "Dislodgement number eq (27), chi = 250 (paper Fig 12b)")):
        fig, ax = plt.subplots(figsize=(6, 4.2))
        for fixed, mk in ((True, "o"), (False, "^")):
            d = dis_for(fixed, tau0)
            ax.plot(v_um(d), [r["epsSimulated"] for r in d], marker=mk,
                    label="from the simulated forces, %s top particle, tau = %g"
                    % ("fixed" if fixed else "free", tau0))
        d = dis_for(True, tau0)
        ax.plot(v_um(d), [r["epsHeleShawChi%d" % chi] for r in d], "r:",
                label="Hele-Shaw eq (9), omega = 60, chi = %d" % chi)
        ax.set_xlabel("maximum flow velocity [mm/s]")
        ax.set_ylabel("dislodgement number [-]")
        ax.set_title(title, fontsize=10)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(results, name), dpi=130)
        plt.close(fig)


if __name__ == "__main__":
    main()
