#!/usr/bin/env python3
"""The deficit model of the detachment's x at 2 ms
(tutorials/detachment/convergence/deficitModel.py): on levels made to obey
ln x = c + beta_R ln R + beta_F ln F it recovers both sensitivities and
gives every level the same converged x; then, on the committed tables, that
the two sensitivities are those the README reports and the levels' estimates
agree with one another and with the study's reference, the first-order fit of the
reference family."""
import csv
import math
import os
import tempfile

from studyChecks import STUDY, check, finish
import deficitModel as dm  # noqa: E402

# Synthetic levels: x = x_inf (R / R_inf)^-3.5 (F / F_inf)^4, R and F short
# by a first-order deficit, the pocket family at R_inf
xInf, Rinf, Finf, betaR, betaF = 0.4, 1.7e-9, 2.45e-10, -3.5, 4.0
cells = (8, 12, 16, 20)
R = {n: Rinf * (1 - 2.0 / n) for n in cells}
F = {n: Finf * (1 - 0.7 / n) for n in cells}
reference = {n: f"ref-{n}" for n in cells}
pocket = {8: "pocket-8", 12: "pocket-12"}
phases = ["", "-phase1", "-phase2"]
# The pocket family's 12-cell level lacks a phase: its mean is carried to
# the reference family's phases
missing = "pocket-12-phase2"
rows = []
for n in cells:
    for k, suffix in enumerate(phases):
        scatter = 1.0 + 0.1 * k  # a phase's scatter, the same in both families
        x = xInf * scatter * (R[n] / Rinf) ** betaR * (F[n] / Finf) ** betaF
        rows.append({"set": reference[n] + suffix, "run": "attractive", "fine": "upstream",
                     "dx_2ms_um": str(x)})
        if n in pocket and pocket[n] + suffix != missing:
            rows.append({"set": pocket[n] + suffix, "run": "attractive", "fine": "upstream",
                         "dx_2ms_um": str(xInf * scatter * (F[n] / Finf) ** betaF)})
with tempfile.TemporaryDirectory() as results:
    def table(name, header, lines):
        with open(os.path.join(results, name), "w") as f:
            f.write(header + "\n" + "\n".join(lines) + "\n")
    table("liftOffSummary.csv", "family,lift_m,cells,R_N",
          [f"reference,5e-08,{n},{R[n]!r}" for n in cells])
    table("pocketFit.csv", "lift_m,cells,pocket_R_N",
          [f"5e-08,{n},{Rinf!r}" for n in cells] + [f"5e-08,levels,{Rinf!r}"])
    table("pocketForceSummary.csv", "fine,component,cells,mean_N",
          [f"upstream,fhx_N,{n},{F[n]!r}" for n in cells] + [f"upstream,fhx_N,extrapolated,{Finf!r}"])
    out = dm.deficit_rows(rows, results, reference, pocket, phases)
model = out[-1]
scale = xInf * 1.1  # the mean over the three phases
check(abs(model["betaR"] - betaR) < 1e-3 and abs(model["betaF"] - betaF) < 1e-3
      and model["phases"] == 5, f"deficit model: {model}")
check(all(abs(r["converged_2ms_um"] - scale) < 1e-4 for r in out[:-1]) and len(out) == 7,
      f"deficit model: every level's estimate is x_inf: {out}")

# The committed table
path = os.path.join(STUDY, "results", "deficitModel.csv")
if os.path.exists(path):
    with open(path) as f:
        committed = list(csv.DictReader(f))
    model = committed[-1]
    levels = [r for r in committed[:-1] if int(r["phases"]) > 1]
    estimates = [float(r["converged_2ms_um"]) for r in levels]
    mean = sum(estimates) / len(estimates)
    # R lets the fines out (x falls steeply as R rises, the same at 8 and 12
    # cells per diameter), the drag holds them (the held drag's own phase
    # slope is 4.4); the reference family's levels agree within 3% of their
    # mean, every level within 10% of the mean of all, the pocket family's
    # rise from 8 to 16 cells per diameter (a deficit of its own beside the
    # drag's) and stop (16 and 20 within 5%), and the mean lies inside the
    # reference's band
    check(-4.5 < float(model["betaR"]) < -3.0 and float(model["betaR_std"]) < 0.3
          and 3.0 < float(model["betaF"]) < 5.5, f"deficitModel.csv: {model}")
    reference = [float(r["converged_2ms_um"]) for r in levels if r["family"] == "reference"]
    pocket = [float(r["converged_2ms_um"]) for r in sorted(
        (r for r in levels if r["family"] == "pocket"), key=lambda r: int(r["cells"]))]
    check(len(levels) >= 6 and max(abs(e / mean - 1.0) for e in estimates) < 0.10
          and max(abs(e / (sum(reference) / len(reference)) - 1.0) for e in reference) < 0.03
          and all(a < b for a, b in zip(pocket[:3], pocket[1:3]))
          and (len(pocket) < 4 or abs(pocket[3] / pocket[2] - 1.0) < 0.05),
          f"deficitModel.csv: the levels' estimates {estimates}")
    with open(os.path.join(STUDY, "results", "reference.csv")) as f:
        fit = next(r for r in csv.DictReader(f) if r["fine"] == "upstream"
                   and float(r["time_ms"]) == 2.0)
    check(abs(mean - float(fit["extrapolated_um"])) < float(fit["phaseNoise_um"]) and
          math.isclose(float(model["converged_2ms_um"]), mean, rel_tol=1e-3),
          f"deficitModel.csv: {mean} against the first-order fit {fit}")

# With the lift-off resistance converged the 8-cell fines go a third as far as
# the reference family's at every grid phase, and further at 12 cells
conv_path = os.path.join(STUDY, "results", "convergence.csv")
if os.path.exists(path) and os.path.exists(conv_path):
    with open(conv_path) as f:
        x = {r["set"]: float(r["dx_2ms_um"]) for r in csv.DictReader(f)
             if r["run"] == "attractive" and r["fine"] == "upstream"}
    ratios = [x[p] / x[p.replace("-pocket17.3", "-tangential0.15")] for p in x
              if p.startswith("lbm-trt-corrected-8-pocket17.3") and not p.endswith("phaseMean")]
    check(len(ratios) == 8 and all(0.25 < q < 0.40 for q in ratios),
          f"convergence.csv: the pocket family against the reference at 8 cells: {ratios}")
    for suffix in ("", "-phase1"):
        check(x.get("lbm-trt-corrected-12-pocket17.3" + suffix, 0.0)
              > 1.15 * x["lbm-trt-corrected-8-pocket17.3" + suffix],
              f"convergence.csv: the pocket family does not rise from 8 to 12 cells{suffix}")

finish("deficit model: all checks passed")
