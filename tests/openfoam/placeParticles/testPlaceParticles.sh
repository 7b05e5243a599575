#!/bin/bash
# placeParticles on a tiny case and on the examples: counts, fixed flags, no
# overlaps (periodic images included), spheres between the walls, the same
# particles from the same seed and others from another, and bad input exits
# non-zero with a message naming the keyword.
# Usage: testPlaceParticles.sh <project dir> <work folder>
set -u
project="$1"
work="$2"
here="$project/tests/openfoam/placeParticles"
examples="$project/applications/utilities/placeParticles/examples"
. "$project/etc/bashrc" || exit 1
rm -rf "$work"
mkdir -p "$work"
failures=0
passes=0
check() { if eval "$2"; then echo "ok: $1"; passes=$((passes + 1)); else echo "FAILED: $1"; failures=$((failures + 1)); fi; }
particlesOk() { python3 "$here/checkParticles.py" "$@"; }

# A fresh copy of a case with its mesh
newCase() {
    rm -rf "$2"
    cp -r "$1" "$2"
    blockMesh -case "$2" > "$2/log.blockMesh" 2>&1
}

# --- The test case
c="$work/case"
newCase "$here/case" "$c"
placeParticles -case "$c" > "$c/log.placeParticles" 2>&1
check "placeParticles runs" "[ $? -eq 0 ]"
result=$(particlesOk "$c/constant/demParticles" 0,0,0 16e-6,8e-6,12e-6 1,1,0 20 8)
check "20 particles, 8 fixed, no overlaps, inside the walls ($result)" '[ "$result" = ok ]'
check "the fixed ones are the bed" "python3 -c \"
import sys; sys.path.insert(0, '$here'); import readFoamLists as r
d = r.read('$c/constant/demParticles')
sys.exit(not (d['fixed'] == [1.0]*8 + [0.0]*12 and all(abs(p[2] - 2e-6) < 1e-15 for p in d['position'][:8])))\""
check "the sparse layer has radii within its bounds, not all equal" "python3 -c \"
import sys; sys.path.insert(0, '$here'); import readFoamLists as r
rs = r.read('$c/constant/demParticles')['radius'][16:19]
sys.exit(not (all(1.5e-6 <= x <= 2e-6 for x in rs) and len(set(rs)) == 3))\""

cp "$c/constant/demParticles" "$work/first"
placeParticles -case "$c" > "$c/log.placeParticles2" 2>&1
check "the same seed gives the same file" "cmp -s '$work/first' '$c/constant/demParticles'"
sed -i 's/seed        5;/seed        6;/' "$c/system/placeParticlesDict"
placeParticles -case "$c" > "$c/log.placeParticles3" 2>&1
check "another seed gives other particles" "! cmp -s '$work/first' '$c/constant/demParticles'"

# -dict: a dictionary elsewhere
cp "$here/case/system/placeParticlesDict" "$work/otherDict"
placeParticles -case "$c" -dict "$work/otherDict" > "$c/log.placeParticles4" 2>&1
check "-dict reads the given dictionary" "cmp -s '$work/first' '$c/constant/demParticles'"

# --- Bad input: a FatalIOError naming the keyword, exit 1 (not a signal, not
# a hang: a timeout exits 124)
bad() {  # name, sed expression, text the message must hold
    local b="$work/bad_$1"
    newCase "$here/case" "$b"
    sed -i "$2" "$b/system/placeParticlesDict"
    timeout 30 placeParticles -case "$b" > "$b/log.placeParticles" 2>&1
    local rc=$?
    check "bad $1: exit 1 ($rc) naming '$3'" "[ $rc -eq 1 ] && grep -q -- '$3' '$b/log.placeParticles'"
}
bad misspeltKeyword 's/        fixed       yes;/        fixd        yes;/' "fixd"
bad missingRadius '0,/radius      2e-6;/s/        radius      2e-6;//' "radius"
bad unknownType 's/type        sparse;/type        spares;/' "valid types: (explicit fcc sparse square)"
bad badAxis '0,/axis        z;/s/axis        z;/axis        w;/' "axis"
bad periodicAxis '0,/axis        z;/s/axis        z;/axis        x;/' "axis"
bad uniformBounds 's/uniform (1.5e-6 2e-6)/uniform (2e-6 1.5e-6)/' "radius"
bad tooManySites 's/count       3;/count       9;/' "count"
bad overlap 's/((8e-6 4e-6 10.5e-6))/((2e-6 2e-6 3e-6))/' "overlaps"
bad throughWall 's/((8e-6 4e-6 10.5e-6))/((8e-6 4e-6 11.5e-6))/' "walls"
bad outsideMesh 's/((8e-6 4e-6 10.5e-6))/((17e-6 4e-6 10.5e-6))/' "positions"
# Numbers that overflow when read (SIGFPE under OpenFOAM's trap), extreme
# values (a site count past 2^31, hours of overlap checks) and non-numbers
bed='0,/radius      2e-6;/s/radius      2e-6;/'
bad overflowRadius "${bed}radius      1e999;/" "starting at keyword .radius."
bad overflowUniform 's/uniform (1.5e-6 2e-6)/uniform (1.5e-6 2e999)/' "starting at keyword .radius."
bad overflowGap 's/        fixed       yes;/        fixed       yes; gap 1e999;/' "starting at keyword .gap."
bad overflowCentre 's/        fixed       yes;/        fixed       yes; firstLayerCentre -1e999;/' "starting at keyword .firstLayerCentre."
bad overflowFraction 's/count       3;/fraction    1e999;/' "starting at keyword .fraction."
bad overflowSeed 's/seed        5;/seed        1e999;/' "starting at keyword .seed."
bad overflowPosition 's/((8e-6 4e-6 10.5e-6))/((8e-6 4e-6 1e999))/' "starting at keyword .positions."
bad hugeRadius "${bed}radius      1e300;/" "radius: expected 0 < rMin <= rMax <= 1.6e-05 m"
bad hugeGap 's/        fixed       yes;/        fixed       yes; gap 1e300;/' "gap: expected a surface gap"
bad underflowRadius "${bed}radius      1e-999;/" "radius: expected 0 < rMin"
bad tinyRadius "${bed}radius      1e-12;/" "more than the 10000 particles"
bad manySites "${bed}radius      1e-8;/" "radius, gap, layers: 800 x 400 sites"
bad manyLayers 's/layers      1;/layers      2000000000;/' "in 2000000000 layers"
bad nanRadius "${bed}radius      nan;/" "radius: expected a radius"
bad nanFraction 's/count       3;/fraction    nan;/' "placeParticlesDict.layers.top.fraction"
bad manyPositions "s/positions   ((8e-6 4e-6 10.5e-6));/positions   10001{(8e-6 4e-6 10.5e-6)};/" "10020 particles up to layer single"

# --- The paper's examples
exampleCase() {  # name, hi, periodic, count, fixed
    local e="$work/$1"
    newCase "$examples/$1" "$e"
    placeParticles -case "$e" > "$e/log.placeParticles" 2>&1
    local result
    result=$(particlesOk "$e/constant/demParticles" 0,0,0 "$2" "$3" "$4" "$5")
    check "example $1: $4 particles, $5 fixed, no overlaps ($result)" '[ "$result" = ok ]'
}
exampleCase dislodgement 30e-6,10e-6,7e-6 1,0,1 8 7
exampleCase detachment 40e-6,20e-6,10e-6 1,0,1 22 20
exampleCase liberation 32e-6,16e-6,15e-6 1,1,0 72 32
exampleCase liberationRandom 32e-6,16e-6,15e-6 1,1,0 115 50

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
