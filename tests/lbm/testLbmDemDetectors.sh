#!/bin/bash
# lbmDem's run-time detectors, each provoked on a tiny scene
# (scenes/detectorBox.json, edited per case): the run must stop with exit
# status 2, say what failed, where and when (checked by content), and leave
# the last good state as lastGoodState.csv and as checkpoint.bin, recorded in
# summary.json, with the way to restart from it on stderr.
# Usage: testLbmDemDetectors.sh <lbmDem> <work folder>
set -u
lbmDem="$1"
work="$2"
here="$(cd "${0%/*}" && pwd)"
scenes="$here/scenes"
. "$here/checks.sh"
freshWork "$work"
export OMP_NUM_THREADS=1

cp "$scenes/detectorBox.json" good.json
"$lbmDem" good.json > good.log 2>&1
check "the unedited scene runs (exit 0), so each failure below is the edit's" \
    "[ $? -eq 0 ] && grep -q '\"completed\": true' results/summary.json"

# A failed run: exit 2, the message (a grep pattern) on stderr and in the
# summary, the last good state as CSV (header and one row per particle) and
# as a checkpoint, and the restart command
expectFailure() {
    local name="$1" status="$2" pattern="$3" rows="$4"
    check "$name: exit status 2 (got $status)" "[ $status -eq 2 ]"
    check "$name: stderr says '$pattern'" "grep -q 'lbmDem: the run failed: .*$pattern' $name.log"
    check "$name: summary records the failure" \
        "grep -q '\"completed\": false' $name/summary.json && grep -q '\"failure\": \".*$pattern' $name/summary.json"
    check "$name: lastGoodState.csv holds the $rows particle(s)" \
        "[ \$(wc -l < $name/lastGoodState.csv) -eq $((rows + 1)) ]"
    check "$name: checkpoint.bin of the last good state, and stderr says how to restart" \
        "[ -s $name/checkpoint.bin ] && grep -q 'to restart from, in $name/checkpoint.bin (lbmDem $name.json -restart)' $name.log"
}

# Lattice Mach number above fluid.maxMach: a periodic box has no start-up
# estimate; the fluid accelerates until the run-time check stops it
sed 's/"bodyForce": \[3600, 0, 0\]/"bodyForce": [36000, 0, 0]/; s/"end": 1e-5/"end": 3e-5/; s/"results"/"mach"/' \
    good.json > mach.json
"$lbmDem" mach.json > mach.log 2>&1
expectFailure mach $? "the lattice Mach number of the fastest cell, 0.10[0-9]* (u = [0-9.]* m/s in cell ([0-7], [0-7], [0-7]) at ([0-9.e-]*, [0-9.e-]*, [0-9.e-]*) m), exceeds fluid.maxMach = 0.1 at t = [0-9.e-]* s (step [0-9]*)" 1
check "mach: fails at t = 1.7e-5 s (step 102); the last good state is the output before, 1.6e-5 s" \
    "grep -q 'at t = 1.7e-05 s (step 102)' mach.log && grep -q 'the last good state (t = 1.6e-05 s)' mach.log"

# A non-finite fluid: tau near 1/2 and a huge force, the Mach check lifted
# (maxMach 1e6) so that the fluid runs on until it is no longer finite
sed 's/"tau": 1.0/"tau": 0.51/; s/"bodyForce": \[3600, 0, 0\]/"bodyForce": [3.6e8, 0, 0], "maxMach": 1e6/; s/"results"/"nonFinite"/' \
    good.json > nonFinite.json
"$lbmDem" nonFinite.json > nonFinite.log 2>&1
expectFailure nonFinite $? "the fluid state is not finite (total mass [-+]*nan, max speed [-+]*nan dx/dt; first in cell ([0-7], [0-7], [0-7]) at ([0-9.e-]*, [0-9.e-]*, [0-9.e-]*) m) at t = [0-9.e-]* s (step [0-9]*)" 1

# A particle through a wall: walls across z, no contact law, a particle shot
# at the lower wall
sed 's/"boundaries": \["periodic", "periodic", "periodic"\]/"boundaries": ["periodic", "periodic", "wall"]/; s/"fixed": true}/"fixed": true},\n    {"id": 7, "radius": 1e-6, "position": [1.5e-6, 1.5e-6, 1.5e-6], "velocity": [0, 0, -10]}/; s/"results"/"wall"/' \
    good.json > wall.json
"$lbmDem" wall.json > wall.log 2>&1
expectFailure wall $? "particle id 7 left the domain through the lower z wall at t = [0-9.e-]* s (step [0-9]*): position (.*) m" 2

# The DEM's energy check: two free spheres in contact, k_n = 5 N/m stepped
# at 3.5 times sqrt(m / k_n) (one sub-step, allowed above eq (14)): the
# explicit spring gains energy from nowhere
sed 's/"material": {"density": 2650}/"material": {"density": 2650, "normalStiffness": 5}/; s/"forces": {"contact": false}/"forces": {"contact": true}/; s/"fixed": true}/"fixed": true},\n    {"id": 5, "radius": 1e-6, "position": [1.5e-6, 1.5e-6, 1.5e-6]},\n    {"id": 6, "radius": 1e-6, "position": [3.495e-6, 1.5e-6, 1.5e-6]}/; s/"time": {"end": 1e-5}/"time": {"end": 1e-5, "allowStepAboveBound": true}/; s/"tau": 1.0,/"tau": 1.0, "demSubSteps": 1,/; s/"results"/"energy"/' \
    good.json > energy.json
"$lbmDem" energy.json > energy.log 2>&1
expectFailure energy $? "energy grew without a source at t = [0-9.e-]* s (step [0-9]*): .*The most energetic particle is id [56] at (.*) m.*stepped above its stability limit" 3

# The DEM's overlap bound: a very soft contact (k_n = 1e-3 N/m) under a
# strong body force (gravity 1e5 m/s^2 along x) presses a free sphere into
# the fixed one by more than 5% of its radius
sed 's/"material": {"density": 2650}/"material": {"density": 2650, "normalStiffness": 1e-3}/; s/"forces": {"contact": false}/"forces": {"contact": true, "gravity": {"acceleration": [1e5, 0, 0]}}/; s/"fixed": true}/"fixed": true},\n    {"id": 9, "radius": 1e-6, "position": [0.9e-6, 4e-6, 4e-6]}/; s/"results"/"overlap"/' \
    good.json > overlap.json
"$lbmDem" overlap.json > overlap.log 2>&1
expectFailure overlap $? "contact overlap above the bound at t = [0-9.e-]* s (step [0-9]*): particles id 1 at (4e-06 4e-06 4e-06) m and id 9 at (.*) m (positions in the box) overlap by [0-9.e-]* m, [0-9.]*% of the smaller radius 1e-06 m, above the limit of 5%" 2

finish
