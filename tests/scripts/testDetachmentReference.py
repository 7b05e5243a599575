#!/usr/bin/env python3
"""The detachment study's reference (detachmentConvergence.py): the
first-order fit of the reference family's three finest levels phase by
phase, its model uncertainty from the deficit model's estimates, what that
moves the detachment time by, and the reference rows and history built from
them, on series of known order. Then, when the study's results are
committed, that its tables agree: the reference history is the reference's
table at 0.5, 1 and 2 ms, its uncertainty is the phases' noise plus the
model's share, the Richardson value of 8, 12 and 16 lies beside it within
its own band, and the goals are taken from it."""
import csv
import json
import math
import os

from studyChecks import STUDY, check, finish
import detachmentConvergence as dc  # noqa: E402


def close(a, b, tol=1e-9):
    return abs(a - b) <= tol * max(abs(a), abs(b), 1e-300)


# The first-order line: exact on f = L + C / N
limit, residual = dc.first_order_limit([0.5 + 3.0 / n for n in (12, 16, 20)], (12, 16, 20))
check(close(limit, 0.5, 1e-12) and residual < 1e-12, f"first-order limit: {limit} {residual}")

# Phase by phase, a mirror copy not a second sample: three distinct phases
# scaled 1, 1.2 and 0.9 and the mirror image of the second
conv, det = [], []
for base, n in zip(dc.FINEST_BASES, (12, 16, 20)):
    for suffix, scale, image in (("", 1.0, None), ("-phase2", 1.2, None),
                                 ("-phase4", 1.2, "phase2"), ("-phase6", 0.9, None)):
        for fine in dc.FINES:
            row = {"set": base + suffix, "run": "attractive", "fine": fine,
                   "mirrorOf": image and base + "-" + image}
            for key, _, _, _ in dc.CONVERGED[:-1]:
                row[key] = scale * (0.4 + 3.0 / n)
            conv.append(row)
            det.append({"set": base + suffix, "run": "attractive", "fine": fine,
                        "t_detach_ms": scale * (1.5 - 0.8 / n)})
fit = {r["quantity"]: r for r in dc.first_order_rows(conv, det, {"dx_2ms_um": 0.5,
                                                                  "uncertainty_2ms_um": 0.1})}
distinct = [0.4, 1.2 * 0.4, 0.9 * 0.4]
check(fit["2ms"]["phases"] == 4 and fit["2ms"]["distinctPhases"] == 3
      and close(fit["2ms"]["limit"], round(0.4 * (1.0 + 2.4 + 0.9) / 4, 5), 1e-12)
      and close(fit["2ms"]["noise"], round(2.0 * dc.mean_std(distinct)[1] / math.sqrt(3), 5),
                1e-12)
      and fit["2ms"]["withinRichardson"] is True and "richardson" not in fit["tDetach"]
      and close(fit["tDetach"]["limit"], round(1.5 * 4.3 / 4, 5), 1e-12),
      f"first-order rows: {fit}")
check(dc.phase_first_order(lambda name: None, lambda name: False) is None,
      "no first-order limit without two distinct phases")

# The model uncertainty: the level estimates' largest distance from the
# upstream fine's limit at 2 ms, relative to it; levels of one phase do not
# count, nor does the model's own row
firstOrder = [{"quantity": "2ms", "fine": "upstream", "limit": 0.4}]
deficits = [{"family": "reference", "phases": 8, "converged_2ms_um": 0.42},
            {"family": "pocket", "phases": 8, "converged_2ms_um": 0.39},
            {"family": "pocket", "phases": 1, "converged_2ms_um": 0.6},
            {"family": "model", "phases": 17, "converged_2ms_um": 0.7}]
check(close(dc.model_form(firstOrder, deficits), 0.05, 1e-12),
      f"model form of estimates 0.42 and 0.39 about 0.4: {dc.model_form(firstOrder, deficits)}")
check(dc.model_form(firstOrder, []) is None and dc.model_form([], deficits) is None,
      "no model form without the estimates or the limit")

# What the model form moves the detachment time by: x = e^(t / tau) 1e-7 m
# crosses 2.5e-7 m at tau ln 2.5; scaled by 1 -+ m at tau ln(2.5 / (1 -+ m)),
# half the difference apart
tau, m = 3e-4, 0.1
history = [{"time_s": k * 2e-5, "fine": "upstream", "dx_m": 1e-7 * math.exp(k * 2e-5 / tau)}
           for k in range(101)]
shift = dc.time_model_form(history, "upstream", m)
expected = 0.5 * tau * math.log((1 + m) / (1 - m))
check(shift is not None and close(shift, expected, 1e-4),
      f"time model form {shift}, not {expected}")
check(dc.time_model_form(history[:2], "upstream", m) is None,
      "no time model form where the history does not cross the level")

# The reference rows: x with the noise plus the model's share, the
# detachment time with the noise plus the time model form, the paper's
# setting's error beside
firstOrder = dc.first_order_rows(conv, det, None, "upstream")
paperRow = {"set": dc.PAPER, "run": "attractive", "fine": "upstream",
            "dx_0.5ms_um": 1.0, "dx_1ms_um": 1.0, "dx_2ms_um": 1.0}
xRows, tRows = dc.reference_rows(firstOrder, m, [paperRow], history)
end = next(r for r in xRows if r["time_ms"] == 2.0)
check(close(end["extrapolated_um"], fit["2ms"]["limit"], 1e-12) and end["order"] == 1.0
      and close(end["uncertainty_um"], round(fit["2ms"]["noise"] + m * end["extrapolated_um"], 5),
                1e-9)
      and close(end["paperSettingError"], round(abs(1.0 / end["extrapolated_um"] - 1.0), 4),
                1e-9), f"reference row at 2 ms: {end}")
check(len(tRows) == 1 and tRows[0]["set"] == "reference"
      and close(tRows[0]["uncertainty_ms"], round(fit["tDetach"]["noise"] + shift * 1e3, 5),
                1e-9), f"reference detachment row: {tRows}")

# The reference history: each sample's first-order limit over the phases'
# histories, here L + C / N at every time, so the limit L(t) and no noise
histories = {}
for base, n in zip(dc.FINEST_BASES, (12, 16, 20)):
    for suffix in ("", "-phase1"):
        histories[(base + suffix, "attractive")] = {
            "time": [0.0, 1e-3, 2e-3], "mirrorOf": None,
            **{fine: [0.0, 1e-7 + 1e-6 / n, 4e-7 + 2e-6 / n] for fine in dc.FINES}}
ids = dc.fine_ids
dc.fine_ids = lambda name, run: {"upstream": 21, "downstream": 22}
rows = dc.reference_history(histories, 0.1, "attractive")
dc.fine_ids = ids
last = [r for r in rows if r["fine"] == "upstream"][-1]
check(len(rows) == 6 and close(last["dx_m"], 4e-7, 1e-9)
      and close(last["uncertainty_m"], 4e-8, 1e-6) and last["id"] == 21,
      f"reference history: {rows}")
check(dc.reference_history({}, 0.1, "attractive") == [], "no reference history without the runs")

# The committed tables
results = os.path.join(STUDY, "results")
table = os.path.join(results, "reference.csv")
if os.path.exists(table):
    with open(table) as f:
        reference = list(csv.DictReader(f))
    with open(os.path.join(results, "reference_attractive.csv")) as f:
        history = list(csv.DictReader(f))
    with open(os.path.join(results, "deficitModel.csv")) as f:
        deficits = list(csv.DictReader(f))
    upstream = {float(r["time_ms"]): r for r in reference if r["fine"] == "upstream"}
    modelForm = float(upstream[2.0]["modelForm_um"]) / float(upstream[2.0]["extrapolated_um"])
    check(math.isclose(modelForm, dc.model_form(
        [{"quantity": "2ms", "fine": "upstream",
          "limit": float(upstream[2.0]["extrapolated_um"])}], deficits), rel_tol=1e-3),
        f"reference.csv: the model form is not deficitModel.csv's: {modelForm}")
    for r in reference:
        value, noise = float(r["extrapolated_um"]), float(r["phaseNoise_um"])
        # The three levels lie on their line within the phases' noise, the
        # Richardson value of 8, 12 and 16 within its own band of it
        check(float(r["largestResidual_um"]) < noise
              and abs(float(r["richardson_um"]) - value) <= float(r["richardsonUncertainty_um"])
              and math.isclose(float(r["uncertainty_um"]), noise + modelForm * value,
                               rel_tol=1e-3, abs_tol=2e-5),
              f"reference.csv: {r}")
        sample = next(h for h in history if h["fine"] == r["fine"]
                      and math.isclose(float(h["time_s"]), float(r["time_ms"]) * 1e-3))
        # (the table rounds to 1e-5 um)
        check(abs(float(sample["dx_m"]) * 1e6 - value) < 1e-5
              and abs(float(sample["uncertainty_m"]) * 1e6 - float(r["uncertainty_um"])) < 2e-5,
              f"reference_attractive.csv at {r['time_ms']} ms is not reference.csv's: {sample}")
    with open(os.path.join(results, "goals.json")) as f:
        goals = json.load(f)
    with open(os.path.join(results, "convergence.csv")) as f:
        finest = next(r for r in csv.DictReader(f) if r["set"] == dc.FAMILY[-1]
                      and r["run"] == "attractive" and r["fine"] == "upstream")
    key = f"{dc.FAMILY[-1]} vs extrapolated, x at 2 ms"
    check(goals[key]["measured"] >= abs(float(finest["dx_2ms_um"])
                                        / float(upstream[2.0]["extrapolated_um"]) - 1.0) - 1e-9,
          f"goals.json: {key} is not taken from the reference: {goals[key]}")

finish("detachment reference: all checks passed")
