"""checkDiffusionBound.py CASE BOUND INTERVAL END: resolvedDemFoam's step with
particles stays at or below its diffusion bound BOUND [s] at every step, and
the run still lands on each write time, every INTERVAL [s] up to END [s].

OpenFOAM's adjustment of the step to the next write time (writeControl
adjustableRunTime) may lengthen a step by up to twice; a step held to the
bound must not be lengthened above it (applications/solvers/resolvedDemFoam/
diffusionLimit.H). Reads the "Time = " lines of CASE/log.resolvedDemFoam.
"""
import re
import sys


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    case = sys.argv[1]
    bound, interval, end = (float(v) for v in sys.argv[2:])
    with open(case + "/log.resolvedDemFoam") as log:
        times = [0.0] + [float(t) for t in re.findall(r"^Time = (\S+)$", log.read(), re.M)]
    steps = [b - a for a, b in zip(times, times[1:])]
    if len(steps) < 3:
        sys.exit("FAILED: %d steps in the log" % len(steps))
    largest = max(steps)
    writes = [k * interval for k in range(1, int(round(end / interval)) + 1)]
    missed = [w for w in writes if min(abs(t - w) for t in times) > 1e-9 * interval]
    print("%d steps, the largest %.6g s against the bound %.6g s; %d of %d write times hit"
          % (len(steps), largest, bound, len(writes) - len(missed), len(writes)))
    if largest > bound * (1 + 1e-6):
        sys.exit("FAILED: a step of %.6g s is above the diffusion bound %.6g s" % (largest, bound))
    if missed:
        sys.exit("FAILED: no step landed on the write times %s" % missed)


if __name__ == "__main__":
    main()
