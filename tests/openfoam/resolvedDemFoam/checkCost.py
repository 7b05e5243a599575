"""resolvedDemFoam's cost breakdown (summary.json in the case folder and
the log's last lines): every part of the time loop non-negative, the
pressure solve and the momentum predictor took some time, and the parts add
up to the wall time within 1%; the steps and cells are the run's."""
import json
import os
import sys

case, steps, cells = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
PARTS = ("momentum", "pressure", "particleForces", "demSubSteps", "coverUpdate",
         "outputAndChecks")
with open(os.path.join(case, "summary.json")) as f:
    summary = json.load(f)
cost = summary["cost_s"]
failures = []
if summary["steps"] != steps or summary["cells"] != cells:
    failures.append(f"steps {summary['steps']} and cells {summary['cells']}, "
                    f"not {steps} and {cells}")
if any(cost[p] < 0 for p in PARTS) or not (cost["pressure"] > 0 and cost["momentum"] > 0):
    failures.append(f"a part negative, or no time in the solves: {cost}")
if abs(sum(cost[p] for p in PARTS) - cost["total"]) > 0.01 * cost["total"]:
    failures.append(f"the parts do not add up to the wall time: {cost}")
with open(os.path.join(case, "log.resolvedDemFoam")) as f:
    if "resolvedDemFoam: where the time went" not in f.read():
        failures.append("the log does not say where the time went")
for failure in failures:
    print("FAILED: " + failure)
if failures:
    sys.exit(1)
print("passed: the cost breakdown adds up to the wall time")
