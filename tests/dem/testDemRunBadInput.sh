#!/bin/bash
# demRun on bad input and its command line: each ends with exit 1 and one line
# naming the file and the key, never a signal. The scenes are a tutorial's
# (dlvoVerification's two-particle scene) with one value changed.
# Usage: testDemRunBadInput.sh <demRun> <tutorial scene> <work folder>
set -u
demRun="$1"
scene="$2"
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

# A short run: the scene's own end would take minutes
sed 's/"end": [0-9.e-]*/"end": 2e-07/; s|"directory": .*|"directory": "out"|' "$scene" > good.json
run good good.json
check "the tutorial scene, shortened, runs" "[ $(status good) -eq 0 ]"

# The interaction reach 2 r_max + range + skin longer than the periodic box:
# thrown by the first neighbour-list build
sed 's/"range": [0-9.e-]*/"range": 1e300/' good.json > hugeRange.json
run hugeRange hugeRange.json
check "forces.dlvo.range = 1e300 exits 1, not a signal" "[ $(status hugeRange) -eq 1 ]"
check "its message is one line" "[ $(lines hugeRange) -eq 1 ]"
check "it names the scene file, the box and forces.dlvo.range" \
    "grep -q 'hugeRange.json: .*box.*forces.dlvo.range.*interaction reach' hugeRange.err"

# A number no double holds: the JSON parser's range error
sed 's/"range": [0-9.e-]*/"range": 1e999/' good.json > overflow.json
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
    run "restart$form" good.json "$form"
    check "$form exits 1 pointing to lbmDem" \
        "[ $(status restart$form) -eq 1 ] && grep -q 'demRun: -restart: demRun writes no checkpoint.*lbmDem <scene.json> -restart' restart$form.err"
done
run none
check "no scene exits 1 naming it" "[ $(status none) -eq 1 ] && [ $(lines none) -eq 1 ] && grep -q 'scene is required' none.err"
run two good.json good.json
check "two scenes exit 1 naming the second" "[ $(status two) -eq 1 ] && grep -q 'not expected: good.json' two.err"
run unknown good.json -steps 3
check "an unknown option exits 1 naming it" "[ $(status unknown) -eq 1 ] && grep -q 'not expected: .*-steps' unknown.err"

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
