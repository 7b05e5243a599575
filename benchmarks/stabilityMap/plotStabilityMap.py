"""The stability map's chart and summary from results/stabilityMap.csv (see ./run).

One panel per sweep: the swept parameter on x (log), one row of markers per method: ok (filled
circle), undetected garbage (orange diamond: completed, failed the physical check), failed with a
detector (red cross, its name written beside it), rejected at start-up (grey square); the
boundary drawn as a vertical line at the first point that was not ok for each method.
"""
import csv
import math
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {
    "ok": dict(marker="o", color="tab:green", ms=7),
    "undetected": dict(marker="D", color="tab:orange", ms=8),
    "failed": dict(marker="X", color="tab:red", ms=10),
    "rejected": dict(marker="s", color="tab:gray", ms=8),
    "crashed": dict(marker="P", color="tab:purple", ms=10),
    "timeout": dict(marker="v", color="tab:brown", ms=8),
}
TITLES = {
    "tau": "lbm: tau -> 1/2 (sphere at Ma 0.05)",
    "mach": "lbm: lattice Mach number of a launched sphere",
    "density": "solid-to-fluid density ratio",
    "demStep": "DEM step against eq (14)",
    "dlvoCutoff": "DLVO cut-off shrinking",
    "lubCutoff": "lubrication inner cut-off shrinking",
    "courant": "foam: fluid Courant number",
}
# Sweeps whose danger lies at small values (x axis reversed so danger is to the right)
TOWARD_ZERO = {"density", "dlvoCutoff", "lubCutoff"}


def read(csv_path):
    with open(csv_path) as f:
        return list(csv.DictReader(f))


def x_of(sweep, value):
    v = float(value)
    return v - 0.5 if sweep == "tau" else v


def plot(csv_path, png_path, summary_path):
    rows = read(csv_path)
    sweeps = OrderedDict((k, OrderedDict()) for k in TITLES
                         if any(r["sweep"] == k for r in rows))
    for r in rows:
        sweeps.setdefault(r["sweep"], OrderedDict()).setdefault(r["method"], []).append(r)
    n = len(sweeps)
    cols = 2
    nrows = max(1, math.ceil(n / cols))
    fig, axes = plt.subplots(nrows, cols, figsize=(13, 2.6 + 2.4 * nrows), squeeze=False)
    for ax in axes.flat[n:]:
        ax.axis("off")
    for ax, (sweep, methods) in zip(axes.flat, sweeps.items()):
        names = list(methods)
        for y, method in enumerate(names):
            pts = methods[method]
            for r in pts:
                st = STYLE.get(r["outcome"], STYLE["failed"])
                ax.plot(x_of(sweep, r["value"]), y, ls="none", marker=st["marker"],
                        color=st["color"], ms=st["ms"], mec="k", mew=0.5)
                first_bad = r is next((q for q in pts if q["outcome"] != "ok"), None)
                if r["outcome"] != "ok" and (r["outcome"] != "undetected" or first_bad):
                    label = r["detector"] if r["outcome"] != "undetected" else "no detector"
                    ax.annotate(label, (x_of(sweep, r["value"]), y), textcoords="offset points",
                                xytext=(0, 8), ha="center", fontsize=7)
            bad = [r for r in pts if r["outcome"] != "ok"]
            if bad:
                xb = x_of(sweep, bad[0]["value"])
                ax.plot([xb, xb], [y - 0.35, y + 0.35], color="k", lw=2)
        ax.set_yticks(range(len(names)))
        ax.set_yticklabels(names, fontsize=8)
        ax.set_ylim(-0.6, len(names) - 0.3)
        ax.set_xscale("log")
        if sweep in TOWARD_ZERO or sweep == "tau":
            ax.invert_xaxis()
        param = next(iter(methods.values()))[0]["parameter"]
        ax.set_xlabel("tau - 1/2" if sweep == "tau" else param, fontsize=9)
        ax.set_title(TITLES.get(sweep, sweep), fontsize=10)
        ax.grid(True, axis="x", which="both", alpha=0.3)
    handles = [plt.Line2D([], [], ls="none", marker=s["marker"], color=s["color"], mec="k",
                          ms=s["ms"], label=k) for k, s in STYLE.items()]
    handles.append(plt.Line2D([], [], color="k", lw=2, label="boundary (first point not ok)"))
    fig.legend(handles=handles, loc="lower center", ncol=5, fontsize=9, frameon=False)
    fig.suptitle("Stability map: where each method breaks and which detector catches it "
                 "(danger to the right)", fontsize=12)
    fig.tight_layout(rect=(0, 0.04, 1, 0.97))
    fig.savefig(png_path, dpi=110)
    plt.close(fig)
    write_summary(sweeps, summary_path)


def write_summary(sweeps, path):
    lines = ["# Stability map: summary", "",
             "Made by `benchmarks/stabilityMap/run` from `stabilityMap.csv`. Per sweep and method: "
             "the last point that ran correctly, the first that did not, what stopped it and its "
             "message (first line). \"undetected\" means the run completed with garbage that no "
             "run-time detector caught (the sweep's physical check failed).", "",
             "| sweep | method | last ok | first not ok | outcome | detector | message | wall s (first .. last point) |",
             "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    undetected, crashed = [], []
    for sweep, methods in sweeps.items():
        for method, pts in methods.items():
            ok = [r for r in pts if r["outcome"] == "ok"]
            bad = [r for r in pts if r["outcome"] != "ok"]
            last_ok = ok[-1]["value"] if ok else "-"
            wall = f"{float(pts[0]['wall_s']):.2g} .. {float(pts[-1]['wall_s']):.2g}"
            if bad:
                b = bad[0]
                msg = b["message"] if b["outcome"] != "undetected" else b["check"]
                msg = msg.replace("|", "/")
                if len(msg) > 220:
                    msg = msg[:220] + "..."
                lines.append(f"| {sweep} | {method} | {last_ok} | {b['value']} | {b['outcome']} "
                             f"| {b['detector'] or '-'} | {msg} | {wall} |")
            else:
                lines.append(f"| {sweep} | {method} | {last_ok} | none (all ok) | | | | {wall} |")
            undetected += [r for r in pts if r["outcome"] == "undetected"]
            crashed += [r for r in pts if r["outcome"] in ("crashed", "timeout")]
    lines += ["", "## Completed with garbage (no detector fired)", ""]
    if undetected:
        lines += ["| sweep | method | value | check |", "| --- | --- | --- | --- |"]
        lines += [f"| {r['sweep']} | {r['method']} | {r['value']} | {r['check']} |"
                  for r in undetected]
    else:
        lines.append("None.")
    lines += ["", "## Crashed or timed out (no detector fired, no last good state)", ""]
    if crashed:
        lines += ["| sweep | method | value | message |", "| --- | --- | --- | --- |"]
        lines += [f"| {r['sweep']} | {r['method']} | {r['value']} | {r['message'][:200]} |"
                  for r in crashed]
    else:
        lines.append("None.")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
