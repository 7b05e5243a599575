#!/bin/bash
# lbmDem's inertia scale (fluid.inertiaScale, src/dem/sceneFormat.md): a free
# sphere carried along a channel by a body force and settling across it
# under gravity (scenes/freeSphereChannel.json), a Stokes flow (Re near
# 1e-3), run with k = 1 and k = 4. Every density times k and nu divided by k
# keep every force, so the steady velocities, along the flow and along
# gravity, are the same within 1% (a force scaled with the densities by
# mistake would move them by k); the lattice step is k times longer, the
# start-up k times slower, the lattice Mach number k times higher. A k
# below 1 exits 1 naming the key.
# Usage: testLbmDemInertiaScale.sh <lbmDem> <work folder>
set -u
lbmDem="$1"
work="$2"
here="$(cd "${0%/*}" && pwd)"
. "$here/checks.sh"
freshWork "$work"

for k in 1 4
do
    mkdir -p "k$k"
    sed "s/\"tau\": 1.0,/\"tau\": 1.0, \"inertiaScale\": $k,/" \
        "$here/scenes/freeSphereChannel.json" > "k$k/scene.json"
    "$lbmDem" "k$k/scene.json" > "k$k/log" 2>&1
    check "k = $k runs" "[ $? -eq 0 ]"
done

compare() {
    /usr/bin/python3 - k1/results k4/results <<'PY'
import csv, json, os, sys
one, four = sys.argv[1:3]
def rows(d):
    return list(csv.DictReader(open(os.path.join(d, "particles.csv"))))
def summary(d):
    return json.load(open(os.path.join(d, "summary.json")))
r1, r4 = rows(one), rows(four)
s1, s4 = summary(one), summary(four)
failed = []
for axis in ("vx_m_s", "vy_m_s"):
    v1, v4 = float(r1[-1][axis]), float(r4[-1][axis])
    print(f"steady {axis}: k 1 {v1:.6e}, k 4 {v4:.6e}, difference {v4 / v1 - 1:+.2e}")
    if not (v1 > 0 and abs(v4 / v1 - 1) < 0.01):
        failed.append(f"steady {axis} differs by more than 1%")
# One viscous time of the channel in, k = 1 is past half its steady
# settling velocity, k = 4 (four times the relaxation times) far short of it
early1 = float(r1[1]["vy_m_s"]) / float(r1[-1]["vy_m_s"])
early4 = float(r4[1]["vy_m_s"]) / float(r4[-1]["vy_m_s"])
print(f"at t = {r1[1]['time_s']} s: vy / steady, k 1 {early1:.3f}, k 4 {early4:.3f}")
if not (early4 < 0.8 * early1):
    failed.append("the k = 4 start-up is not slower")
print(f"steps: k 1 {s1['steps']}, k 4 {s4['steps']}; Mach: {s1['maxMachNumber']:.3e}, "
      f"{s4['maxMachNumber']:.3e}")
if not (s1["steps"] == 4 * s4["steps"] and s4["timeStep_s"] == 4 * s1["timeStep_s"]):
    failed.append("the lattice step is not 4 times longer")
if not (s1["inertiaScale"] == 1 and s4["inertiaScale"] == 4):
    failed.append("summary.json's inertiaScale")
if not (3.5 < s4["maxMachNumber"] / s1["maxMachNumber"] < 4.5):
    failed.append("the Mach number is not about 4 times higher")
for f in failed:
    print("FAILED:", f)
sys.exit(1 if failed else 0)
PY
}
check "the same steady answer, the inertia k times slower" compare
check "the log says the inertia scale" "grep -q 'inertia scale k = 4' k4/log"

sed "s/\"tau\": 1.0,/\"tau\": 1.0, \"inertiaScale\": 0.5,/" \
    "$here/scenes/freeSphereChannel.json" > small.json
"$lbmDem" small.json > small.log 2>&1
check "k below 1 exits 1 naming fluid.inertiaScale" \
    "[ $? -eq 1 ] && grep -q 'small.json: fluid.inertiaScale: must be a finite number >= 1' small.log"
finish
