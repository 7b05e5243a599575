#!/bin/bash
#------------------------------------------------------------------------------
# checkBadInput.sh WORKDIR: resolvedDemFoam on broken copies of the parallel
# case must stop before the first time step with exit status 1 and a message
# naming the file and the entry (or listing the valid submodels).
#------------------------------------------------------------------------------
set -o pipefail
here="$(cd "${0%/*}" && pwd)"
. "$here/../../../etc/bashrc"
work="${1:?usage: checkBadInput.sh WORKDIR}/badInput"
failed=0

# expectFailure LABEL EXPECTED-TEXT FILE SED-EXPRESSION
expectFailure()
{
    local label="$1" expected="$2" file="$3" edit="$4"
    local dir="$work/$label"
    rm -rf "$dir"
    cp -r "$here/parallel" "$dir"
    sed -i "$edit" "$dir/$file"
    blockMesh -case "$dir" > "$dir/log.blockMesh" 2>&1
    resolvedDemFoam -case "$dir" > "$dir/log.resolvedDemFoam" 2>&1
    local status=$?
    if [ "$status" -ne 1 ] || grep -q "^Time = " "$dir/log.resolvedDemFoam" \
        || ! grep -q -- "$expected" "$dir/log.resolvedDemFoam"
    then
        echo "FAILED: $label: exit status $status, expected 1 before any time step" \
             "and a message with '$expected'"
        tail -20 "$dir/log.resolvedDemFoam"
        failed=1
    else
        echo "$label: exit status 1, message:" \
             "$(grep -m1 -A1 "FOAM FATAL" "$dir/log.resolvedDemFoam" | tail -1)"
    fi
}

mkdir -p "$work"
expectFailure misspeltEntry "unknown entry 'normalStifness'" \
    constant/demCloudProperties 's/normalStiffness /normalStifness /'
expectFailure unknownSubmodel "hookeCoulomb" \
    constant/demCloudProperties 's/^contactModel .*/contactModel hooke;/'
expectFailure missingEntry "outerRange" \
    constant/demCloudProperties 's/outerRange 2e-7;//'
expectFailure particleOutsideMesh "outside the box" \
    constant/demCloudProperties 's/(3.95e-6 2.4e-6 1.5e-6)/(3.95e-6 3.5e-6 1.5e-6)/'
expectFailure patchMismatch "has type patch" \
    system/blockMeshDict 's/upperWall { type wall;/upperWall { type patch;/'
expectFailure gradedMesh "uniform box mesh" \
    system/blockMeshDict 's/simpleGrading (1 1 1)/simpleGrading (2 1 1)/'
expectFailure missingDensity "rho" \
    constant/transportProperties 's/^rho .*//'
expectFailure boxShorterThanReach "smaller than the interaction reach" \
    constant/demCloudProperties 's/range               5e-7;/range               1e-4;/'
expectFailure lightParticle "lighter than the fluid by rho_p/rho_f = 0.01, below lightParticleDensityRatio 0.05 (system/controlDict)" \
    constant/demCloudProperties 's/id          (1 2);/id (1 2); density (10 10);/'
# Numbers out of range: refused naming the entry before any arithmetic on them,
# as caseToScene refuses them (a literal below 1e-300 reads as 0; an overflowing
# one is an ill-defined entry of the parser)
expectFailure tinyInnerCutoff "entry 'innerCutoff'" \
    constant/demCloudProperties 's/innerCutoff 1e-8;/innerCutoff 1e-300;/'
expectFailure hugeDlvoCutoff "keyword 'cutoff'" \
    constant/demCloudProperties 's/cutoff              1e-8;/cutoff 1e999;/'
expectFailure dlvoCutoffBeyondRange "entry 'cutoff'" \
    constant/demCloudProperties 's/cutoff              1e-8;/cutoff 1e300;/'
expectFailure stiffnessInMaterial "unknown entry 'normalStiffness'" \
    constant/demCloudProperties 's/density             2650;/density 2650; normalStiffness 0.5;/'

# A valid but tiny lubrication cut-off asks for more DEM sub-steps than a
# coupling step can take: a failure of the run (exit 1, the detectors' message
# naming eq (14)), not an uncaught exception
dir="$work/tooManySubSteps"
rm -rf "$dir"
cp -r "$here/parallel" "$dir"
sed -i 's/innerCutoff 1e-8;/innerCutoff 1e-290;/' "$dir/constant/demCloudProperties"
blockMesh -case "$dir" > "$dir/log.blockMesh" 2>&1
resolvedDemFoam -case "$dir" > "$dir/log.resolvedDemFoam" 2>&1
status=$?
if [ "$status" -ne 1 ] || ! grep -q "DEM sub-steps" "$dir/log.resolvedDemFoam"
then
    echo "FAILED: tooManySubSteps: exit status $status, expected 1 and 'DEM sub-steps'"
    tail -20 "$dir/log.resolvedDemFoam"
    failed=1
else
    echo "tooManySubSteps: exit status 1, message:" \
         "$(grep -m1 -A1 "FOAM FATAL" "$dir/log.resolvedDemFoam" | tail -1)"
fi

[ "$failed" -eq 0 ] && echo "passed"
exit "$failed"
#------------------------------------------------------------------------------
