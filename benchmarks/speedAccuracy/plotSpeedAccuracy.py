#!/usr/bin/python3
"""Chart and summary of the speed-accuracy study (speedAccuracy.py makes the
CSV and calls make(); `speedAccuracy.py -plot` re-makes both from the CSV).

speedAccuracy.png: one panel per measured quantity, |error| (log) against the
CPU time of the solver (log); marker shape per method (and lattice solid
operator), colour per cells per diameter; the Pareto front (no other run is
both cheaper and more accurate) as a black step line with its runs labelled;
the paper's configuration (lbmDem, 8 cells per diameter, tau = 1) ringed;
runs that failed or ran away drawn as crosses on the top edge. The fourth
panel is the text: the cheapest run per target error.
summary.md: the same in tables.
"""
import math
import os

TARGETS = [0.10, 0.03, 0.01, 0.003]
PANELS = [("zickHomsy", "K", "Zick & Homsy array, phi = 0.125: K against the published 4.292"),
          ("dislodgement", "drag", "Dislodgement top particle, 1 Pa: drag against Richardson"),
          ("dislodgement", "lift", "Dislodgement top particle, 1 Pa: lift against Richardson"),
          ("dislodgementFree", "displacement",
           "Dislodgement top particle free, 1 Pa: displacement in 6e-5 s against the DEM-step"
           " extrapolation")]
FAMILIES = [("lbmDem", "bounceBackNonEquilibrium", "o", "lbmDem, bounce-back non-equilibrium"),
            ("lbmDem", "superposition", "^", "lbmDem, superposition"),
            ("resolvedDemFoam", "", "s", "resolvedDemFoam")]
CPD_COLOURS = {4: "#1f77b4", 6: "#17becf", 8: "#2ca02c", 12: "#ff7f0e", 16: "#d62728"}


def family(row):
    for method, op, marker, label in FAMILIES:
        if row["method"] == method and (method != "lbmDem" or row["solidCollision"] == op):
            return marker, label
    return "x", row["method"]


def setting(row):
    """A short description of a run's settings."""
    c = int(row["cellsPerDiameter"])
    if row["method"] == "lbmDem":
        op = "BBNE" if row["solidCollision"] == "bounceBackNonEquilibrium" else "superposition"
        return f"lbmDem {op}, {c} cells/d, tau {row['tau']:g}"
    text = (f"resolvedDemFoam, {c} cells/d, nu dt/dx^2 {row['diffusionNumber']:.3g},"
            f" {int(row['nCorrectors'])} correctors")
    if row["lambda"] not in ("", 0.1) or row["case"] == "dislodgementFree":
        subs = f" ({int(row['demSubSteps'])} DEM sub-steps)" if row["demSubSteps"] != "" else ""
        text += f", lambda {row['lambda']:g}{subs}"
    return text


def short(row):
    c = int(row["cellsPerDiameter"])
    if row["method"] == "lbmDem":
        op = "" if row["solidCollision"] == "bounceBackNonEquilibrium" else " sup"
        return f"L{op} {c}/{row['tau']:g}"
    text = f"F {c}/D{row['diffusionNumber']:.3g}/n{int(row['nCorrectors'])}"
    if row["lambda"] not in ("", 0.1) or row["case"] == "dislodgementFree":
        text += f"/l{row['lambda']:g}"
    return text


def ok_rows(rows, case, quantity):
    return [r for r in rows if r["case"] == case and r["quantity"] == quantity
            and r["status"] == "ok" and r["error"] != "" and r["cpu_s"] != ""]


def pareto(rows):
    """Runs no other run beats in both CPU time and |error|, cheapest first."""
    front, best = [], math.inf
    for r in sorted(rows, key=lambda r: (r["cpu_s"], abs(r["error"]))):
        if abs(r["error"]) < best:
            front.append(r)
            best = abs(r["error"])
    return front


def cheapest(rows, target, method=None):
    fit = [r for r in rows if abs(r["error"]) <= target
           and (method is None or r["method"] == method)]
    return min(fit, key=lambda r: r["cpu_s"]) if fit else None


def is_paper(r):
    return (r["method"] == "lbmDem" and r["solidCollision"] == "bounceBackNonEquilibrium"
            and int(r["cellsPerDiameter"]) == 8 and abs(r["tau"] - 1.0) < 1e-12)


def recommendations(rows):
    """Text lines: per panel and target error, the cheapest run (and per method)."""
    lines = []
    for case, quantity, title in PANELS:
        ok = ok_rows(rows, case, quantity)
        if not ok:
            continue
        lines.append(f"{title.split(':')[0]} ({quantity}):")
        for t in TARGETS:
            best = cheapest(ok, t)
            if best is None:
                lines.append(f"  {100 * t:g}%: no run reaches it")
                continue
            other = [m for m in ("lbmDem", "resolvedDemFoam") if m != best["method"]][0]
            alt = cheapest(ok, t, other)
            alt_text = (f"; best {other}: {alt['cpu_s']:.3g} s" if alt
                        else f"; {other}: none")
            lines.append(f"  {100 * t:g}%: {short(best)} ({100 * best['error']:+.2f}%)"
                         f" {best['cpu_s']:.3g} s{alt_text}")
    return lines


def make(rows, notes, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    fig, axes = plt.subplots(2, 3, figsize=(21, 11))
    for ax, (case, quantity, title) in zip(axes.flat, PANELS):
        ok = ok_rows(rows, case, quantity)
        bad = [r for r in rows if r["case"] == case and r["quantity"] == quantity
               and r["status"] != "ok"]
        if not ok:
            ax.set_title(title + "\n(no runs)", fontsize=9)
            continue
        for r in ok:
            marker, _ = family(r)
            ax.scatter(r["cpu_s"], max(abs(r["error"]), 1e-12), marker=marker, s=38,
                       color=CPD_COLOURS.get(int(r["cellsPerDiameter"]), "grey"),
                       edgecolor="k", linewidth=0.4, zorder=3)
        front = pareto(ok)
        right = max(r["cpu_s"] for r in ok) * 1.5
        ax.step([r["cpu_s"] for r in front] + [right],
                [abs(r["error"]) for r in front] + [abs(front[-1]["error"])],
                where="post", color="k", lw=1.0, zorder=2)
        # Label the front's runs, skipping those that would sit on the last
        # label (less than a factor 1.6 in error below it)
        labelled = math.inf
        for k, r in enumerate(front):
            e = abs(r["error"])
            if e < labelled / 1.6 or k == len(front) - 1:
                ax.annotate(short(r), (r["cpu_s"], e), textcoords="offset points",
                            xytext=(4, -9), fontsize=6.5)
                labelled = e
        for r in ok:
            if is_paper(r):
                ax.scatter(r["cpu_s"], abs(r["error"]), s=260, facecolor="none",
                           edgecolor="red", linewidth=1.8, zorder=4)
                ax.annotate("paper: 8 cells/d, tau 1", (r["cpu_s"], abs(r["error"])),
                            textcoords="offset points", xytext=(8, 6), fontsize=7.5,
                            color="red")
        ax.set_xscale("log")
        ax.set_yscale("log")
        top = max(abs(r["error"]) for r in ok) * 3
        for r in bad:
            if r["cpu_s"] != "":
                ax.scatter(r["cpu_s"], top, marker="x", color="k", s=30, zorder=3)
        for t in TARGETS:
            ax.axhline(t, color="grey", lw=0.5, ls=":")
        u = notes.get("richardson", {}).get(quantity, {}).get("uncertainty") \
            if case in ("dislodgement", "dislodgementFree") else None
        if u:
            ax.axhspan(1e-12, u, color="grey", alpha=0.15, zorder=0)
            ax.text(0.99, 0.02, f"shaded: below the reference's uncertainty ({100 * u:.2g}%)",
                    transform=ax.transAxes, ha="right", va="bottom", fontsize=7, color="0.3")
        ax.set_ylim(bottom=max(min(abs(r["error"]) for r in ok) / 3, 1e-12))
        ax.set_ylim(top=top * 1.6)
        ax.set_xlabel("CPU time of the solver, one thread [s]")
        ax.set_ylabel("|relative error|")
        ax.set_title(title, fontsize=9.5)
        ax.grid(alpha=0.25, which="both")
    handles = [Line2D([], [], marker=m, ls="", color="w", markeredgecolor="k",
                      markerfacecolor="lightgrey", label=l) for _, _, m, l in FAMILIES]
    handles += [Line2D([], [], marker="o", ls="", color=c, label=f"{k} cells per diameter")
                for k, c in CPD_COLOURS.items()]
    handles += [Line2D([], [], color="k", label="Pareto front"),
                Line2D([], [], marker="o", ls="", markerfacecolor="none",
                       markeredgecolor="red", markersize=12, label="paper's configuration"),
                Line2D([], [], marker="x", ls="", color="k",
                       label="failed / ran away (at the top)")]
    axes[0, 0].legend(handles=handles, fontsize=7, loc="lower left")

    text = axes[1, 1]
    text.axis("off")
    axes[1, 2].axis("off")
    lines = ["Which to pick for a target error (cheapest run that reaches it;",
             "L c/tau = lbmDem, F c/Dd/nN = resolvedDemFoam with c cells/d,",
             "step nu dt/dx^2 = d, N PISO correctors, /lL lambda of eq (14) for the",
             "DEM sub-steps; times: CPU s, one thread)", ""]
    lines += recommendations(rows)
    text.text(0.0, 1.0, "\n".join(lines), va="top", ha="left", family="monospace",
              fontsize=8, transform=text.transAxes)
    fig.suptitle("Speed against accuracy: lbmDem (lattice Boltzmann reference) and "
                 "resolvedDemFoam (OpenFOAM); fixed particles, and one free (DEM sub-steps)",
                 fontsize=12)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    fig.savefig(os.path.join(out, "speedAccuracy.png"), dpi=110)
    plt.close(fig)
    write_summary(rows, notes, out)


def write_summary(rows, notes, out):
    def pct(x):
        return f"{100 * x:+.2f}%"

    lines = ["# Speed-accuracy study: summary", "",
             f"Set: `{notes.get('mode', '?')}`; {notes.get('runs', '?')} of"
             f" {notes.get('planned', '?')} planned runs done;"
             f" {notes.get('totalWall_s', float('nan')) / 60:.1f} min of wall time in all."
             " Times are the CPU time of the solver process on one thread (user + system);"
             " the CSV also has the wall time and the solver's own figure. They come from one"
             " run on a loaded, shared 2-core machine: read them as ratios within this run.",
             "", "References:", ""]
    for key, ref in notes.get("references", {}).items():
        lines.append(f"- {key}: {ref['note']}")
    for case, quantity, title in PANELS:
        ok = ok_rows(rows, case, quantity)
        if not ok:
            continue
        lines += ["", f"## {title}", ""]
        paper = [r for r in ok if is_paper(r)]
        if paper:
            p = paper[0]
            lines.append(f"Paper's configuration ({setting(p)}): error {pct(p['error'])},"
                         f" {p['cpu_s']:.3g} s.")
            lines.append("")
        lines += ["Most accurate run per method:", "",
                  "| method | settings | error | CPU [s] |", "| --- | --- | --- | --- |"]
        for method in ("lbmDem", "resolvedDemFoam"):
            mine = [r for r in ok if r["method"] == method]
            if mine:
                b = min(mine, key=lambda r: abs(r["error"]))
                lines.append(f"| {method} | {setting(b)} | {pct(b['error'])} |"
                             f" {b['cpu_s']:.3g} |")
        lines += ["", "Cheapest run per target error:", "",
                  "| target | lbmDem | CPU [s] | resolvedDemFoam | CPU [s] |",
                  "| --- | --- | --- | --- | --- |"]
        for t in TARGETS:
            cells = []
            for method in ("lbmDem", "resolvedDemFoam"):
                b = cheapest(ok, t, method)
                cells += ([f"{setting(b)} ({pct(b['error'])})", f"{b['cpu_s']:.3g}"] if b
                          else ["none", ""])
            lines.append(f"| {100 * t:g}% | " + " | ".join(cells) + " |")
        lines += ["", "Pareto front (cheapest first):", "",
                  "| settings | error | CPU [s] |", "| --- | --- | --- |"]
        for r in pareto(ok):
            lines.append(f"| {setting(r)} | {pct(r['error'])} | {r['cpu_s']:.3g} |")
    # One line per run, with its drag (or K) error: that is what makes a run unstable
    bad = {}
    for r in rows:
        if r["status"] != "ok" and (r["run"] not in bad or r["quantity"] in ("K", "drag")):
            bad[r["run"]] = r
    if bad:
        lines += ["", "## Runs that failed or ran away", ""]
        for name, r in bad.items():
            why = str(r["failure"])[:240] if r["failure"] != "" else "ran to the end, no detector fired"
            lines.append(f"- {name}: {r['status']}; {why}"
                         + (f" ({r['quantity']} error {pct(r['error'])}, largest Courant number"
                            f" {r['maxCourant']:.2g})" if r["error"] != "" else ""))
    open(os.path.join(out, "summary.md"), "w").write("\n".join(lines) + "\n")
