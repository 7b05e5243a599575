#!/bin/bash
# sceneCheck -case on an OpenFOAM case (the detachment tutorial's): PROJECT_DIR WORK_DIR
# blockMesh and placeParticles, then sceneCheck -case: exit 0, the report names the case and gives
# the resolution for both methods (lbmDem's operator and resolvedDemFoam), sceneCheck.json lands in
# the case; a case without a mesh fails naming it.
set -u
root=$1 work=$2
. "$root/etc/bashrc" > /dev/null 2>&1
fail() { echo "FAILED: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
cp -r "$root/tutorials/detachment/case" "$work/case"
cp -r "$root/tutorials/detachment/case" "$work/bare"
blockMesh -case "$work/case" > "$work/log.blockMesh" 2>&1 || fail "blockMesh: $(tail -5 "$work/log.blockMesh")"
placeParticles -case "$work/case" > "$work/log.placeParticles" 2>&1 || fail "placeParticles"
FINES_DIR=/nonexistent sceneCheck -case "$work/case" > "$work/report.md" 2> "$work/err" \
    || fail "sceneCheck -case exited $?: $(cat "$work/err")"
grep -q "^# Scene check: \`$work/case (caseToScene)\`" "$work/report.md" || fail "the report does not name the case"
grep -q "^- bounceBackNonEquilibrium: " "$work/report.md" || fail "no lbmDem resolution"
grep -q "^- resolvedDemFoam: " "$work/report.md" || fail "no resolvedDemFoam resolution"
grep -q "| Peclet Pe | " "$work/report.md" || fail "no Peclet number"
[ -f "$work/case/sceneCheck.json" ] || fail "no sceneCheck.json in the case"
sceneCheck -case "$work/bare" > /dev/null 2> "$work/err2"
[ $? -eq 1 ] || fail "a case without a mesh should exit 1"
grep -q "$work/bare: no scene: caseToScene failed" "$work/err2" || fail "message: $(cat "$work/err2")"
echo "sceneCheck -case: passed"
