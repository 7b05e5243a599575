#!/usr/bin/env python3
"""The detachment tutorial's committed full-length runs
(tutorials/detachment/fullLength): the pockets layout to 20 ms with the
lattice recommended for a moving contact, and the off-period attractive pair
to 40 ms. Each summary agrees with its displacement history, and the runs
show what the README reports against the paper (Figs 14-16): lubrication
shortens the migration, the repulsive brine lengthens it, the pockets layout
does not tumble, and the off-period pair does, the upstream fine passing
over the other and going on faster."""
import csv
import json
import os
import sys

PROJECT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
FULL = os.path.join(PROJECT, "tutorials", "detachment", "fullLength")
# The off-period layout's start: the downstream fine at x = 22 um, 1.5 bed
# periods (6 um) ahead of the upstream one (tutorials/detachment/Allrun)
OFF_PERIOD_GAP = 6e-6

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def history(folder, run):
    with open(os.path.join(FULL, folder, f"{run}_displacement_lbm.csv")) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def summary(folder):
    with open(os.path.join(FULL, folder, "summary.json")) as f:
        return json.load(f)


def migration_matches(folder, run, result):
    last = history(folder, run)[-1]
    mean = 0.5 * (last["upstream_dx_m"] + last["downstream_dx_m"])
    check(abs(mean - result["migrationDistance_m"]) < 1e-12,
          f"{folder}/{run}: migration {result['migrationDistance_m']} is not the history's {mean}")


pockets = summary("recommendedPockets")
runs = {run: pockets["runs"][run]["lbm"] for run in ("attractive", "noLubrication", "repulsive")}
for run, result in runs.items():
    migration_matches("recommendedPockets", run, result)
    check(result["tumbling"] is None, f"pockets {run}: tumbles, the README says none in 20 ms")
    check(abs(result["endTime_s"] - 0.02) < 1e-9, f"pockets {run}: ends at {result['endTime_s']}")
distance = {run: r["migrationDistance_m"] for run, r in runs.items()}
# Measured 1.74 and 1.33; the paper 1.65 (lubrication) and "held closer" (brine)
lubrication = distance["noLubrication"] / distance["attractive"]
check(1.5 < lubrication < 2.0, f"lubrication ratio {lubrication:.3f}, measured 1.74")
check(1.15 < distance["repulsive"] / distance["attractive"] < 1.5,
      f"brine ratio {distance['repulsive'] / distance['attractive']:.3f}, measured 1.33")

offPeriod = summary("offPeriod40ms")["runs"]["attractive"]["lbm"]
migration_matches("offPeriod40ms", "attractive", offPeriod)
tumble = offPeriod["tumbling"]
check(tumble is not None and tumble["upstreamHigher"] and tumble["heightDifference_m"] > 1e-6,
      f"off period: the upstream fine passes over the other (more than a radius higher): {tumble}")
rows = history("offPeriod40ms", "attractive")
lead = [r["upstream_dx_m"] - r["downstream_dx_m"] for r in rows]
first = next((k for k, d in enumerate(lead) if d > OFF_PERIOD_GAP), None)
check(first is not None and tumble is not None
      and abs(rows[first]["time_s"] - tumble["time_s"]) < 1e-9,
      f"off period: the history's overtaking sample {first} is not the summary's {tumble}")
if tumble is not None:
    check(0.02 < tumble["time_s"] < 0.03, f"off period: tumbles at {tumble['time_s']}, measured 24.8 ms")
# After it, the upstream fine travels higher in the flow and faster: over
# the last 10 ms (measured 11.1 against 3.3 um/ms)
late = [r for r in rows if r["time_s"] >= 0.03 - 1e-9]
speed = {f: (late[-1][f + "_dx_m"] - late[0][f + "_dx_m"]) / (late[-1]["time_s"] - late[0]["time_s"])
         for f in ("upstream", "downstream")}
check(speed["upstream"] > 2.0 * speed["downstream"], f"off period: speeds after tumbling {speed}")

if failures:
    print("detachment full-length runs:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("detachment full-length runs: all checks passed")
