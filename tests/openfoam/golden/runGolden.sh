#!/bin/bash
#------------------------------------------------------------------------------
# runGolden.sh WORKDIR: golden reference of resolvedDemFoam (ctest
# golden.resolvedDemFoam.bedAndFines). The case bedAndFines next to this
# script (a fixed bed and two free fines on 16 x 24 x 16 cells: contact, DLVO,
# lubrication, gravity, the penalty coupling) is copied to WORKDIR, meshed and
# run for 20 fixed steps on one process; every particle's state and forces in
# particles.csv after 1, 10 and 20 steps are compared with
# tests/reference/resolvedDemFoam.bedAndFines.json (FINES_REGENERATE_GOLDEN=1
# rewrites it). The scene of the reference is the case's dictionaries.
#------------------------------------------------------------------------------
set -eo pipefail
here="$(cd "${0%/*}" && pwd)"
root="$(cd "$here/../../.." && pwd)"
. "$root/etc/bashrc"
work="${1:?usage: runGolden.sh WORKDIR}"
case="$work/bedAndFines"
rm -rf "$case"
mkdir -p "$work"
cp -r "$here/bedAndFines" "$case"
blockMesh -case "$case" > "$case/log.blockMesh" 2>&1 \
    || { tail -20 "$case/log.blockMesh"; echo "FAILED: blockMesh"; exit 1; }
resolvedDemFoam -case "$case" > "$case/log.resolvedDemFoam" 2>&1 \
    || { tail -30 "$case/log.resolvedDemFoam"; echo "FAILED: resolvedDemFoam"; exit 1; }

inputs=()
for f in system/blockMeshDict system/controlDict system/fvSchemes system/fvSolution \
         constant/demCloudProperties constant/fvOptions constant/transportProperties 0/U 0/p
do
    inputs+=(--input "tests/openfoam/golden/bedAndFines/$f=$here/bedAndFines/$f")
done
/usr/bin/python3 "$root/tests/golden/particleSeriesGolden.py" \
    --series "$case/particles.csv" \
    --reference "$root/tests/reference/resolvedDemFoam.bedAndFines.json" \
    --outputs 1,10,20 --box-length 8e-6,1.2e-5,8e-6 "${inputs[@]}" \
    --relative 1e-9 --floor 1e-11 --position-relative 1e-11 \
    --what "Per-particle state and forces in resolvedDemFoam's particles.csv on the case tests/openfoam/golden/bedAndFines after 1, 10 and 20 steps (outputs 1, 10, 20), one process" \
    --generator "tests/openfoam/golden/runGolden.sh (ctest golden.resolvedDemFoam.bedAndFines)"
