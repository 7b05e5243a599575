"""Checks a constant/demParticles: counts, fixed flags, ids, no overlaps
(periodic images included), every sphere inside the box and between the walls.
Usage: checkParticles.py demParticles lo hi periodic count fixedCount
  lo, hi: "x,y,z" [m]; periodic: e.g. "1,1,0"; prints "ok" or what failed."""
import math
import sys

import readFoamLists

path, lo, hi, periodic, count, nFixed = sys.argv[1:7]
lo = [float(v) for v in lo.split(",")]
hi = [float(v) for v in hi.split(",")]
periodic = [v == "1" for v in periodic.split(",")]
count, nFixed = int(count), int(nFixed)
L = [h - l for l, h in zip(lo, hi)]

d = readFoamLists.read(path)
r, x, fixed, ids = d["radius"], d["position"], d["fixed"], d["id"]
errors = []
if not (len(r) == len(x) == len(fixed) == len(ids) == count):
    errors.append("sizes %d %d %d %d, expected %d" % (len(r), len(x), len(fixed), len(ids), count))
if sum(int(f) for f in fixed) != nFixed:
    errors.append("%d fixed, expected %d" % (sum(int(f) for f in fixed), nFixed))
if [int(i) for i in ids] != list(range(1, len(ids) + 1)):
    errors.append("ids are not 1..N")
for i, (ri, xi) in enumerate(zip(r, x)):
    for a in range(3):
        if periodic[a] and not lo[a] <= xi[a] < hi[a]:
            errors.append("particle %d centre outside along %d" % (i + 1, a))
        if not periodic[a] and (xi[a] - ri < lo[a] - 1e-9 * ri or xi[a] + ri > hi[a] + 1e-9 * ri):
            errors.append("particle %d outside the walls along %d" % (i + 1, a))
for i in range(len(r)):
    for j in range(i + 1, len(r)):
        dx = [x[j][a] - x[i][a] for a in range(3)]
        for a in range(3):
            if periodic[a]:
                dx[a] -= L[a] * round(dx[a] / L[a])
        gap = math.sqrt(sum(v * v for v in dx)) - r[i] - r[j]
        if gap < -1e-9 * (r[i] + r[j]):
            errors.append("particles %d and %d overlap by %g m" % (i + 1, j + 1, -gap))
print("\n".join(errors) if errors else "ok")
