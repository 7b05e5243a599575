#!/bin/bash
# caseToScene: a small case (blockMesh, placeParticles) becomes a scene.json
# whose every value matches the case's dictionaries, which lbmDem then runs
# for its few steps; bad cases exit non-zero with a message naming the entry.
# Usage: testCaseToScene.sh <project dir> <work folder>
set -u
project="$1"
work="$2"
here="$project/tests/openfoam/caseToScene"
. "$project/etc/bashrc" || exit 1
rm -rf "$work"
mkdir -p "$work"
failures=0
passes=0
check() { if eval "$2"; then echo "ok: $1"; passes=$((passes + 1)); else echo "FAILED: $1"; failures=$((failures + 1)); fi; }

# --- The good case
c="$work/case"
cp -r "$here/case" "$c"
blockMesh -case "$c" > "$c/log.blockMesh" 2>&1 && placeParticles -case "$c" > "$c/log.placeParticles" 2>&1
check "blockMesh and placeParticles" "[ $? -eq 0 ]"
caseToScene -case "$c" > "$c/log.caseToScene" 2>&1
check "caseToScene runs" "[ $? -eq 0 ] && [ -f '$c/scene.json' ]"
result=$(python3 "$here/compareScene.py" "$c" "$c/scene.json" 2>&1)
check "scene.json matches the case's dictionaries ($result)" '[ "$result" = ok ]'

(cd "$c" && lbmDem scene.json > log.lbmDem 2>&1)
check "lbmDem runs the scene" "[ $? -eq 0 ]"
check "lbmDem completed the case's end time in 16 lattice steps" "python3 -c \"
import json, sys
s = json.load(open('$c/lbmDem/summary.json'))
sys.exit(not (s['completed'] and s['steps'] == 16 and s['particles'] == 9))\""

caseToScene -case "$c" -output "$work/elsewhere.json" > "$c/log.caseToScene2" 2>&1
check "-output writes the given file, the same scene" "cmp -s '$c/scene.json' '$work/elsewhere.json'"

# --- The corrected lubrication: its cut-offs in cells of the mesh's edge,
# which is the lattice spacing
k="$work/corrected"
rm -rf "$k"
cp -r "$c" "$k"
rm -rf "$k/lbmDem" "$k/scene.json"
sed -i 's/^lubricationModel .*/lubricationModel corrected; correctedCoeffs { normalCutoff 0.5; pairTangentialCutoff 0.3; pocketDeficit 17.3; pocketRange 1; innerCutoff 1e-8; integration implicit; }/' "$k/constant/demCloudProperties"
caseToScene -case "$k" > "$k/log.caseToScene" 2>&1
check "caseToScene maps lubricationModel corrected to forces.lubrication" "[ $? -eq 0 ] && python3 -c \"
import json, sys
s = json.load(open('$k/scene.json'))
l = s['forces']['lubrication']
sys.exit(not (l['model'] == 'corrected' and l['normalCutoff'] == 0.5
              and l['tangentialCutoff'] == 0.5 and l['pairTangentialCutoff'] == 0.3
              and l['innerCutoff'] == 1e-8 and l['integration'] == 'implicit'
              and l['pocketDeficit'] == 17.3 and l['pocketRange'] == 1
              and abs(l['cellSize'] - s['fluid']['spacing']) < 1e-9*s['fluid']['spacing']))\""
(cd "$k" && lbmDem scene.json > log.lbmDem 2>&1)
check "lbmDem runs the corrected lubrication's scene" "[ $? -eq 0 ]"

# --- Moving walls: the U patches that fix the velocity become box.wallVelocity
# (fixedValue and movingWallVelocity: their value; noSlip: at rest)
writeU() {  # case, bottom patch, top patch
    mkdir -p "$1/0"
    cat > "$1/0/U" <<EOU
FoamFile { version 2.0; format ascii; class volVectorField; object U; }
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    bottom { $2 }
    top    { $3 }
    "(left|right|front|back)" { type cyclic; }
}
EOU
}
m="$work/movingWall"
rm -rf "$m"; cp -r "$c" "$m"; rm -rf "$m/lbmDem" "$m/scene.json"
writeU "$m" "type noSlip;" "type fixedValue; value uniform (2e-4 0 -1e-4);"
caseToScene -case "$m" > "$m/log.caseToScene" 2>&1
check "caseToScene runs the moving-wall case" "[ $? -eq 0 ]"
check "fixedValue top wall, noSlip bottom wall: box.wallVelocity y hi only" "python3 -c \"
import json, sys
box = json.load(open('$m/scene.json'))['box']
sys.exit(box.get('wallVelocity') != {'y': {'hi': [2e-4, 0.0, -1e-4]}})\""
(cd "$m" && lbmDem scene.json > log.lbmDem 2>&1)
check "lbmDem runs the moving-wall scene" "[ $? -eq 0 ]"
writeU "$m" "type movingWallVelocity; value uniform (-3e-4 0 0);" "type noSlip;"
caseToScene -case "$m" > "$m/log.caseToScene2" 2>&1
check "movingWallVelocity bottom wall: box.wallVelocity y lo" "python3 -c \"
import json, sys
box = json.load(open('$m/scene.json'))['box']
sys.exit(box.get('wallVelocity') != {'y': {'lo': [-3e-4, 0.0, 0.0]}})\""
writeU "$m" "type noSlip;" "type fixedValue; value uniform (0 1e-4 0);"
caseToScene -case "$m" > "$m/log.caseToScene3" 2>&1
rc=$?
check "a wall moving across itself: exit 1 ($rc) naming boundaryField.top.value" \
    "[ $rc -eq 1 ] && grep -q 'boundaryField.top.value' '$m/log.caseToScene3'"

# The per-particle driving and locks are carried into the scene
d="$work/driven"
rm -rf "$d" && cp -r "$c" "$d" && rm -f "$d/scene.json"
printf '%s\n' 'appliedTorque 9((0 0 0) (0 0 0) (0 0 0) (0 0 0) (0 0 0) (0 0 0) (0 0 0) (0 0 0) (0 1e-18 0));' \
    'appliedForce 9{(0 0 0)}; lockTranslation 9(0 0 0 0 0 0 0 0 1); lockRotation 9{0};' >> "$d/constant/demParticles"
caseToScene -case "$d" > "$d/log.caseToScene" 2>&1
check "appliedTorque and lockTranslation reach the scene" "python3 -c \"
import json, sys
p = json.load(open('$d/scene.json'))['particles'][-1]
sys.exit(not (p['appliedTorque'] == [0, 1e-18, 0] and p['lockTranslation'] and 'lockRotation' not in p))\""

# --- Bad cases: a copy of the good one (mesh and particles included), changed
bad() {  # name, file, sed expression, text the message must hold
    local b="$work/bad_$1"
    rm -rf "$b"
    cp -r "$c" "$b"
    rm -rf "$b/lbmDem" "$b/scene.json"
    if [ "$3" = delete ]; then rm "$b/$2"; else sed -i "$3" "$b/$2"; fi
    if [ "$2" = system/blockMeshDict ]; then blockMesh -case "$b" > "$b/log.blockMesh" 2>&1; fi
    caseToScene -case "$b" > "$b/log.caseToScene" 2>&1
    local rc=$?
    # Exit status 1: a FatalIOError, never a signal (SIGFPE is 136)
    check "bad $1: exit 1 ($rc) naming '$4'" "[ $rc -eq 1 ] && grep -q -- '$4' '$b/log.caseToScene'"
}
bad gradedMesh system/blockMeshDict 's/simpleGrading (1 1 1)/simpleGrading (2 1 1)/' "uniform cubic cells"
bad flatCells system/blockMeshDict 's/(16 12 8)/(16 12 4)/' "uniform cubic cells"
bad noFvOptions constant/fvOptions delete "fvOptions"
bad absoluteSource constant/fvOptions 's/volumeMode      specific;/volumeMode      absolute;/' "volumeMode"
bad implicitPart constant/fvOptions 's/((500 0 0) 0)/((500 0 0) -1)/' "injectionRateSuSp"
bad noU constant/fvOptions 's/            U  /            k  /' "injectionRateSuSp"
bad pointSelection constant/fvOptions 's/selectionMode   all;/selectionMode   points;/' "selectionMode"
bad stepWrites system/controlDict 's/adjustableRunTime/timeStep/' "writeControl"
bad lbmKeyword system/lbmDict 's/^tau /taw /' "taw"
bad noRho constant/transportProperties 's/^rho .*//' "rho"
# Numbers out of range: refused naming the entry, before any arithmetic on them
# (an overflowing literal is an ill-defined entry of the parser, the floating-point
# trap being off; a literal below 1e-300 reads as 0)
bad tinyInnerCutoff constant/demCloudProperties 's/innerCutoff .*/innerCutoff 1e-300;/' "entry .innerCutoff."
bad hugeTau system/lbmDict 's/^tau .*/tau 1e999;/' "keyword .tau."
bad hugeDlvoCutoff constant/demCloudProperties 's/cutoff              1e-8;/cutoff 1e999;/' "keyword .cutoff."
bad dlvoCutoffBeyondRange constant/demCloudProperties 's/cutoff              1e-8;/cutoff 1e300;/' "entry .cutoff."
bad tauAtHalf system/lbmDict 's/^tau .*/tau 0.5;/' "entry .tau."
bad negativeVtkInterval system/lbmDict 's/^vtkInterval .*/vtkInterval -1;/' "entry .vtkInterval."
bad hugeStiffness constant/demCloudProperties 's/normalStiffness     0.5;/normalStiffness 1e999;/' "keyword .normalStiffness."
# The contact model's coefficients are its own (hookeCoulombCoeffs), not the material's
bad stiffnessInMaterial constant/demCloudProperties 's/density             2650;/density 2650; normalStiffness 0.5;/' "unknown entry .normalStiffness."
bad noHookeCoulombCoeffs constant/demCloudProperties 's/^hookeCoulombCoeffs/hookeCoulombCoefs/' "hookeCoulombCoefs"
bad shortLockList constant/demParticles 's/^fixed .*/&\nlockRotation 2(1 0);/' "entry .lockRotation."
bad misspeltDlvoKey constant/demCloudProperties 's/hamaker /hamacker /' "unknown entry .hamacker."
bad unknownLubricationModel constant/demCloudProperties 's/^lubricationModel .*/lubricationModel resolved;/' "lubricationModel"
bad negativeCorrectedCutoff constant/demCloudProperties 's/^lubricationModel .*/lubricationModel corrected; correctedCoeffs { tangentialCutoff -0.5; }/' "entry .tangentialCutoff."
bad gapOffsetWithoutRange constant/demCloudProperties 's/^lubricationModel .*/lubricationModel corrected; correctedCoeffs { normalCutoff 0; normalGapOffset 0.4; }/' "entry .normalGapOffset.*normalCutoff is 0"
bad pocketRangeWithoutPocket constant/demCloudProperties 's/^lubricationModel .*/lubricationModel corrected; correctedCoeffs { pocketRange 8; }/' "entry .pocketRange.*pocketDeficit > 0"
bad unknownLubricationIntegration constant/demCloudProperties 's/^lubricationModel .*/lubricationModel corrected; correctedCoeffs { integration exact; }/' "entry .integration."
bad outerRangeInCorrected constant/demCloudProperties 's/^lubricationModel .*/lubricationModel corrected; correctedCoeffs { outerRange 2.5e-7; }/' "unknown entry .outerRange."

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
