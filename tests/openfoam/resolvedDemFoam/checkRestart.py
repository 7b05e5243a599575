"""The restart of resolvedDemFoam against an uninterrupted run: the rows of
particles.csv of RESTARTED (run to T/2, then startFrom latestTime to T) must
be those of FULL (run to T): the same times, once each (the series is
continued, not restarted or duplicated), and every column equal to round-off,
|a - b| <= TOL * scale, TOL 1e-9 by default, the scale the largest magnitude of
that quantity over its three components and all rows (a component that is
round-off noise itself, such as the spin about an axis the flow does not
turn, is measured against the quantity, not against its own noise). The
particles must have moved between T/2 and T (else the check proves nothing).

Usage: checkRestart.py FULL RESTARTED [TOL]
"""
import sys

from foamFields import particle_rows


def main(argv):
    full, restarted = particle_rows(argv[0]), particle_rows(argv[1])
    tol = float(argv[2]) if len(argv) > 2 else 1e-9
    keys = lambda rows: [(round(r["time_s"], 15), r["id"]) for r in rows]
    if keys(full) != keys(restarted):
        times = lambda rows: sorted({r["time_s"] for r in rows})
        print(f"FAILED: particles.csv rows differ: full {len(full)} rows at times {times(full)},"
              f" restarted {len(restarted)} rows at times {times(restarted)}")
        return 1
    worst, where = 0.0, ""
    groups = {"x_m": "position", "y_m": "position", "z_m": "position"}
    for column in full[0]:
        prefix = column.split("_")[0]
        if column not in groups and prefix[-1:] in "xyz" and len(prefix) > 1:
            groups[column] = prefix[:-1] + column[len(prefix):]
    def group_scale(column):
        members = [c for c in full[0] if groups.get(c, c) == groups.get(column, column)]
        return max(abs(r[c]) for r in full for c in members) or 1.0
    for column in full[0]:
        scale = group_scale(column)
        for a, b in zip(full, restarted):
            error = abs(a[column] - b[column]) / scale
            if error > worst:
                worst, where = error, f"{column} of particle {a['id']:g} at t = {a['time_s']:g} s"
    end = max(r["time_s"] for r in full)
    half = min((r["time_s"] for r in full), key=lambda t: abs(t - end / 2))
    moved = max(abs(a["x_m"] - b["x_m"]) + abs(a["y_m"] - b["y_m"]) + abs(a["z_m"] - b["z_m"])
                for a in full if a["time_s"] == half
                for b in full if b["time_s"] == end and b["id"] == a["id"])
    print(f"restart: {len(full)} rows, times 0 to {end:g} s, restart at {half:g} s; particles moved"
          f" up to {moved:.3e} m after it; largest difference {worst:.2e} of the column's scale"
          f" ({where or 'none'})")
    if moved <= 0:
        print("FAILED: the particles did not move after the restart time")
        return 1
    if worst > tol:
        print(f"FAILED: difference above {tol:g}")
        return 1
    print("passed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
