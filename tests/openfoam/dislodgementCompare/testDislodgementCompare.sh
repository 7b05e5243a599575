#!/bin/bash
# The dislodgement scene (paper 4.1) as an OpenFOAM case, run by both methods
# at 8 cells per diameter (tutorials/dislodgement/compareMethods.py): the
# lattice Boltzmann side through caseToScene must give the lbmDem tutorial's
# own drag (its makeScenes.py scene, run here, and the README's value), and
# resolvedDemFoam must agree with it.
# Usage: testDislodgementCompare.sh <project dir> <work folder>
set -u
project="$1"
work="$2"
tutorial="$project/tutorials/dislodgement"
. "$project/etc/bashrc" || exit 1
rm -rf "$work"
mkdir -p "$work"

# Both methods from the case template (full length: steady forces)
/usr/bin/python3 "$tutorial/compareMethods.py" --cells 8 --out "$work/compare" \
    > "$work/log.compareMethods" 2>&1
compareStatus=$?
cat "$work/log.compareMethods"

# The tutorial's own scene of the same run
/usr/bin/python3 "$tutorial/makeScenes.py" "$work/tutorial" > /dev/null || exit 1
lbmDem "$work/tutorial/fixed_1Pa_tau0.6/scene.json" > "$work/tutorial/log.lbmDem" 2>&1 || {
    tail "$work/tutorial/log.lbmDem"; exit 1; }

/usr/bin/python3 - "$work" "$compareStatus" <<'PY'
import csv, sys
work, status = sys.argv[1], int(sys.argv[2])
failures = []
def check(what, ok):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)

check(f"compareMethods.py completed (exit {status})", status == 0)
rows = {r["method"]: r for r in csv.DictReader(open(f"{work}/compare/comparison.csv"))}
top = [r for r in csv.DictReader(open(f"{work}/tutorial/fixed_1Pa_tau0.6/particles.csv"))
       if r["id"] == "0"][-1]
tutorial_drag, tutorial_lift = float(top["fhx_N"]), float(top["fhy_N"])
lbm = rows["lbmDem"]
drag, lift = float(lbm["drag_N"]), float(lbm["lift_N"])

# The same scene and the same code: the same numbers (1% as asked; they agree
# to the last digit written)
check(f"lbmDem through caseToScene: drag {drag:.6e} N = the tutorial scene's "
      f"{tutorial_drag:.6e} N within 1%", abs(drag / tutorial_drag - 1) < 0.01)
check(f"lift {lift:.4e} N = the tutorial scene's {tutorial_lift:.4e} N within 1%",
      abs(lift / tutorial_lift - 1) < 0.01)
# The tutorial README's value (dP = 1 Pa, fixed, tau 0.6, 8 cells per diameter)
check(f"drag {drag:.4e} N = the README's 1.4317e-11 N within 1%",
      abs(drag / 1.4317e-11 - 1) < 0.01)

# resolvedDemFoam against the lattice on the same grid. Drag within 5%: the
# issue's target at 16 cells per diameter, and about the immersed boundary's
# own error at 8 (Zick & Homsy: -1% to -7%, lbmReference/README.md), so a
# factor two, a sign, a missing driving force on the particle volume (4% of
# the drag) or a leaky particle fails (measured: -0.4%). Lift within 10%: it
# is the inertial lift of creeping flow (~v^2, 5e-6 of the drag), zero without
# the convective term and of the other sign for a mirrored pocket; at steady
# state it still moves by ~0.5% with the solver tolerances (measured: -0.35%)
foam = rows.get("resolvedDemFoam")
check("resolvedDemFoam ran", foam is not None)
if foam:
    d, l = float(foam["drag_N"]), float(foam["lift_N"])
    check(f"resolvedDemFoam drag {d:.5e} N within 5% of lbmDem's {drag:.5e} N "
          f"({100 * (d / drag - 1):+.2f}%)", abs(d / drag - 1) < 0.05)
    check(f"resolvedDemFoam lift {l:.4e} N within 10% of lbmDem's {lift:.4e} N "
          f"({100 * (l / lift - 1):+.2f}%)", abs(l / lift - 1) < 0.10)
    check(f"resolvedDemFoam steady (drag's last relative change "
          f"{float(foam['dragLastChange']):.1e} < 1e-4)", float(foam["dragLastChange"]) < 1e-4)
print("passed" if not failures else f"{len(failures)} failed")
sys.exit(1 if failures else 0)
PY
