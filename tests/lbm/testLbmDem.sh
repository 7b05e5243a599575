#!/bin/bash
# lbmDem end to end: a fixed sphere in a body-force-driven channel
# (scenes/fixedSphereChannel.json) writes its outputs and feels a drag along
# the flow; bad fluid input exits 1 naming the key; a run-away flow exits 2
# after writing the last good state.
# Usage: testLbmDem.sh <lbmDem> <work folder>
set -u
lbmDem="$1"
work="$2"
here="$(cd "${0%/*}" && pwd)"
scene="$here/scenes/fixedSphereChannel.json"
. "$here/checks.sh"
freshWork "$work"

cp "$scene" good.json
"$lbmDem" good.json > good.log 2>&1
check "good run exits 0" "[ $? -eq 0 ]"
check "time series has 6 output times of 1 particle" "[ \$(wc -l < results/particles.csv) -eq 7 ]"
check "drag fhx_N along the flow at the end, cross forces far smaller" \
    "awk -F, 'END { exit !(\$14 > 1e-9 && \$14 < 1e-7 && \$15 < 1e-6*\$14 && -\$15 < 1e-6*\$14 && \$16 < 1e-6*\$14 && -\$16 < 1e-6*\$14) }' results/particles.csv"
check "summary says completed after 300 steps of 4096 cells" \
    "grep -q '\"completed\": true' results/summary.json && grep -q '\"steps\": 300' results/summary.json && grep -q '\"cells\": 4096' results/summary.json && grep -q '\"MLUPS\"' results/summary.json"
check "VTK fields at 0, 150 and 300 steps" \
    "[ -s results/fluid_00000000.vti ] && [ -s results/fluid_00000150.vti ] && [ -s results/fluid_00000300.vti ]"
check "progress line with percentage and MLUPS" "grep -q '(100.0%).*MLUPS' good.log"
# Where the time went: the coupled step's parts and the rest of the loop add
# up to the wall time, the sweep and the immersed boundary's update took some
costSums() {
    /usr/bin/python3 - results/summary.json <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))["cost_s"]
parts = ("fluidSweep", "immersedBoundaryUpdate", "forceReduction", "demSubSteps", "outputAndChecks")
ok = (all(c[p] >= 0 for p in parts) and c["fluidSweep"] > 0 and c["immersedBoundaryUpdate"] > 0
      and abs(sum(c[p] for p in parts) - c["total"]) <= 1e-9 * c["total"])
sys.exit(0 if ok else 1)
PY
}
check "summary's cost_s: the parts add up to the wall time" costSums
check "the log says where the time went" "grep -q 'where the time went.*fluidSweep.*outputAndChecks' good.log"

sed 's/"tau": 1.0/"tua": 1.0/' good.json > badKey.json
"$lbmDem" badKey.json > badKey.log 2>&1
check "misspelt fluid key exits 1" "[ $? -eq 1 ]"
check "message names file and key" "grep -q 'badKey.json: fluid.tua: unknown key' badKey.log"

sed 's/"tau": 1.0/"tau": 0.5/' good.json > badTau.json
"$lbmDem" badTau.json > badTau.log 2>&1
check "tau = 1/2 exits 1 naming fluid.tau" "[ $? -eq 1 ] && grep -q 'badTau.json: fluid.tau: must be above 1/2' badTau.log"

sed 's/"spacing": 1e-6/"spacing": 3e-6/' good.json > badSpacing.json
"$lbmDem" badSpacing.json > badSpacing.log 2>&1
check "box not a multiple of the spacing exits 1 naming both" \
    "[ $? -eq 1 ] && grep -q 'badSpacing.json: box, fluid.spacing: the box length along x' badSpacing.log"

sed 's/"time": {"end": 5e-5}/"time": {"step": 1e-7, "end": 5e-5}/' good.json > badStep.json
"$lbmDem" badStep.json > badStep.log 2>&1
check "time.step other than the lattice's exits 1" \
    "[ $? -eq 1 ] && grep -q 'badStep.json: time.step: the coupled step is the lattice' badStep.log"

sed 's/"bodyForce": \[3600, 0, 0\]/"bodyForce": [36000, 0, 0]/' good.json > fastChannel.json
"$lbmDem" fastChannel.json > fastChannel.log 2>&1
check "Poiseuille estimate above maxMach exits 1 naming fluid.bodyForce" \
    "[ $? -eq 1 ] && grep -q 'fastChannel.json: fluid.bodyForce: the Poiseuille estimate' fastChannel.log"

# A free sphere with a contact law: eq (14) sets the DEM sub-steps
# (lambda sqrt(m / k_n) = 4.21e-8 s, so 4 per fluid step of 1.67e-7 s)
sed 's/"material": {"density": 2650}/"material": {"density": 2650, "normalStiffness": 0.5}/; s/"forces": {"contact": false}/"forces": {"contact": true}/; s/"fixed": true}/"fixed": true},\n    {"id": 2, "radius": 2e-6, "position": [4e-6, 4e-6, 3e-6]}/; s/"directory": "results"/"directory": "free"/' \
    good.json > free.json
"$lbmDem" free.json > free.log 2>&1
check "free sphere run exits 0 with 4 DEM sub-steps from eq (14)" \
    "[ $? -eq 0 ] && grep -q '\"demSubSteps\": 4' free/summary.json && grep -q '\"demSteps\": 1200' free/summary.json"
check "the free sphere is carried along the flow" \
    "awk -F, '\$2 == 2 { vx = \$8 } END { exit !(vx > 0) }' free/particles.csv"
sed 's/"tau": 1.0,/"tau": 1.0, "demSubSteps": 2,/' free.json > fewSubSteps.json
"$lbmDem" fewSubSteps.json > fewSubSteps.log 2>&1
check "demSubSteps above eq (14) exits 1 naming fluid.demSubSteps" \
    "[ $? -eq 1 ] && grep -q 'fewSubSteps.json: fluid.demSubSteps: the DEM sub-step dt/n = 8.33333e-08 s exceeds the bound of eq (14)' fewSubSteps.log"

# Periodic on every axis: no start-up estimate, the run-time check stops it
sed 's/"wall"\]/"periodic"]/; s/"bodyForce": \[3600, 0, 0\]/"bodyForce": [36000, 0, 0]/; s/"directory": "results"/"directory": "runaway"/' \
    good.json > runaway.json
"$lbmDem" runaway.json > runaway.log 2>&1
check "Mach number above maxMach at run time exits 2" "[ $? -eq 2 ]"
check "failure names the Mach number and fluid.maxMach" "grep -q 'exceeds fluid.maxMach = 0.1 at t = ' runaway.log"
check "last good state written" "[ \$(wc -l < runaway/lastGoodState.csv) -eq 2 ]"
check "summary records the failure" "grep -q '\"completed\": false' runaway/summary.json"

finish
