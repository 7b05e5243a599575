#!/bin/bash
# demRun end to end: a good run writes its outputs; bad input exits 1 naming
# the key; a particle through a wall exits 2 after writing the last good state.
# Then bad input in a tutorial scene (dlvoVerification's two-particle scene
# with one value changed) and the command line: exit 1 and one line naming
# the file and the key, never a signal.
# Usage: testDemRun.sh <demRun> <tutorial scene> <work folder>
set -u
demRun="$1"
tutorialScene="$2"
work="$3"
rm -rf "$work"
mkdir -p "$work"
cd "$work" || exit 1
failures=0
passes=0
check() { if eval "$2"; then echo "ok: $1"; passes=$((passes + 1)); else echo "FAILED: $1"; failures=$((failures + 1)); fi; }
# run NAME ARGS...: demRun's status in NAME.rc, its stderr in NAME.err
run() { local name=$1; shift; "$demRun" "$@" > "$name.out" 2> "$name.err"; echo $? > "$name.rc"; }
status() { cat "$1.rc"; }
lines() { wc -l < "$1.err"; }

cat > good.json <<'SCENE'
{
  "box": {"lo": [0, 0, 0], "hi": [2e-5, 1e-5, 1e-5], "boundaries": ["periodic", "periodic", "wall"]},
  "material": {"density": 2650, "normalStiffness": 0.5, "friction": 0.3, "restitution": 0.5},
  "forces": {"dlvo": {"hamaker": 2.02e-21, "debyeLength": 6.05e-10, "particlePotential": -0.03}},
  "particles": [
    {"id": 1, "radius": 2e-6, "position": [3e-6, 5e-6, 5e-6], "fixed": true},
    {"id": 2, "radius": 2e-6, "position": [7.1e-6, 5e-6, 5e-6]}
  ],
  "time": {"step": 2e-8, "end": 1e-4},
  "output": {"interval": 1e-5, "directory": "good"}
}
SCENE
"$demRun" good.json > good.log 2>&1
check "good run exits 0" "[ $? -eq 0 ]"
check "time series has 11 output times of 2 particles" "[ \$(wc -l < good/particles.csv) -eq 23 ]"
check "forces are written at t = 0 too" "awk -F, 'NR == 2 { exit !(\$1 == 0 && \$17 != 0) }' good/particles.csv"
check "summary says completed" "grep -q '\"completed\": true' good/summary.json"
check "progress line with percentage" "grep -q '(100.0%)' good.log"

sed 's/"hamaker": 2.02e-21/"hamaker": "strong"/' good.json > badKey.json
"$demRun" badKey.json > badKey.log 2>&1
check "bad input exits 1" "[ $? -eq 1 ]"
check "bad input names file and key" "grep -q 'badKey.json: forces.dlvo.hamaker: expected a number' badKey.log"

sed 's/"time": {"step": 2e-8/"time": {"step": 2e-7/' good.json > bigStep.json
"$demRun" bigStep.json > bigStep.log 2>&1
check "step above eq (14) exits 1" "[ $? -eq 1 ]"
check "step message gives both numbers" "grep -q 'time step 2e-07 s exceeds the bound of eq (14).*= 4.2143.*e-08 s' bigStep.log"

sed 's/"position": \[7.1e-6, 5e-6, 5e-6\]}/"position": [7.1e-6, 5e-6, 5e-6], "velocity": [0, 0, 1.0]}/; s/"directory": "good"/"directory": "escape"/; s/"friction": 0.3/"friction": 0.3/' good.json \
    | sed 's/"forces": {/"forces": {"contact": false, /' > escape.json
"$demRun" escape.json > escape.log 2>&1
check "particle through a wall exits 2" "[ $? -eq 2 ]"
check "failure names particle, wall and time" "grep -q 'particle id 2 left the domain through the upper z wall at t = ' escape.log"
check "last good state written" "[ \$(wc -l < escape/lastGoodState.csv) -eq 3 ]"
check "summary records the failure" "grep -q '\"completed\": false' escape/summary.json"

sed 's/"time": {"step": 2e-8, /"fluid": {}, "time": {/' good.json > noStep.json
"$demRun" noStep.json > noStep.log 2>&1
check "a fluid scene without time.step exits 1 naming it" \
    "[ $? -eq 1 ] && grep -q 'noStep.json: time.step: required by demRun' noStep.log"

# A short run: the scene's own end would take minutes
sed 's/"end": [0-9.e-]*/"end": 2e-07/; s|"directory": .*|"directory": "out"|' "$tutorialScene" > tutorial.json
run tutorial tutorial.json
check "the tutorial scene, shortened, runs" "[ $(status tutorial) -eq 0 ]"

# The interaction reach 2 r_max + range + skin longer than the periodic box:
# thrown by the first neighbour-list build
sed 's/"range": [0-9.e-]*/"range": 1e300/' tutorial.json > hugeRange.json
run hugeRange hugeRange.json
check "forces.dlvo.range = 1e300 exits 1, not a signal" "[ $(status hugeRange) -eq 1 ]"
check "its message is one line" "[ $(lines hugeRange) -eq 1 ]"
check "it names the scene file, the box and forces.dlvo.range" \
    "grep -q 'hugeRange.json: .*box.*forces.dlvo.range.*interaction reach' hugeRange.err"

# A number no double holds: the JSON parser's range error
sed 's/"range": [0-9.e-]*/"range": 1e999/' tutorial.json > overflow.json
run overflow overflow.json
check "a number of 1e999 exits 1" "[ $(status overflow) -eq 1 ]"
check "its message names the file and the number" \
    "[ $(lines overflow) -eq 1 ] && grep -q 'overflow.json: not valid JSON: .*1e999' overflow.err"

# The command line
run help -help
check "-help exits 0 with the usage" "[ $(status help) -eq 0 ] && grep -q 'Usage: demRun <scene.json>' help.out"
run help2 --help
check "--help exits 0 and describes -restart" "[ $(status help2) -eq 0 ] && grep -q -- '--restart' help2.out"
for form in -restart --restart; do
    run "restart$form" tutorial.json "$form"
    check "$form exits 1 pointing to lbmDem" \
        "[ $(status restart$form) -eq 1 ] && grep -q 'demRun: -restart: demRun writes no checkpoint.*lbmDem <scene.json> -restart' restart$form.err"
done
run none
check "no scene exits 1 naming it" "[ $(status none) -eq 1 ] && [ $(lines none) -eq 1 ] && grep -q 'scene is required' none.err"
run two tutorial.json tutorial.json
check "two scenes exit 1 naming the second" "[ $(status two) -eq 1 ] && grep -q 'not expected: tutorial.json' two.err"
run unknown tutorial.json -steps 3
check "an unknown option exits 1 naming it" "[ $(status unknown) -eq 1 ] && grep -q 'not expected: .*-steps' unknown.err"

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
