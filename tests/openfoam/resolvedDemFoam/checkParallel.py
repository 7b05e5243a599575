"""Serial against two-process resolvedDemFoam: the displacement of every
particle from the start to each output time (unwrapped across periodic
faces) must agree within 1e-6 of its magnitude; also checks that the
particles moved and that one crossed the processor boundary x = L/2."""
import math
import sys

from foamFields import particle_rows

serial, parallel, half = sys.argv[1], sys.argv[2], float(sys.argv[3])
LENGTH = (8e-6, 4e-6, 3e-6)


def unwrapped(row):
    return [row[f"{c}_m"] + row[f"i{c}"] * L for c, L in zip("xyz", LENGTH)]


def displacements(case):
    rows = particle_rows(case)
    start = {r["id"]: unwrapped(r) for r in rows if r["time_s"] == 0}
    return {(r["time_s"], r["id"]): [a - b for a, b in zip(unwrapped(r), start[r["id"]])]
            for r in rows}, rows


ds, rows_s = displacements(serial)
dp, rows_p = displacements(parallel)
if set(ds) != set(dp):
    print("FAILED: the two runs wrote different times or particles")
    sys.exit(1)
worst = 0.0
for key, d in ds.items():
    norm = math.sqrt(sum(x * x for x in d))
    if norm > 0:
        diff = math.sqrt(sum((a - b) ** 2 for a, b in zip(d, dp[key])))
        worst = max(worst, diff / norm)
final = max(t for t, _ in ds)
moved = min(math.sqrt(sum(x * x for x in d)) for (t, _), d in ds.items() if t == final)
start_x = {r["id"]: r["x_m"] for r in rows_s if r["time_s"] == 0}
end_x = {r["id"]: r["x_m"] for r in rows_s if r["time_s"] == final}
crossed = any((start_x[i] - half) * (end_x[i] - half) < 0 for i in start_x)
print(f"serial vs 2 processes: {len(ds)} particle states, largest displacement difference "
      f"{worst:.3e} of the displacement (limit 1e-6); smallest final displacement "
      f"{moved:.3e} m; a centre crossed the processor boundary: {crossed}")
if not (worst < 1e-6 and moved > 1e-8 and crossed):
    print("FAILED")
    sys.exit(1)
print("passed")
