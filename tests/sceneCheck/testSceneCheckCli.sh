#!/bin/bash
# sceneCheck on the command line: SCENECHECK SCENES_DIR WORK_DIR
#  - a scene: exit 0, the Markdown report on stdout with the Peclet number, and
#    sceneCheck.json in -output with the same numbers;
#  - bad arguments and a missing scene: exit 1 with a message naming them.
set -u
exe=$1 scenes=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAILED: $*"; exit 1; }

"$exe" "$scenes/channel.json" -output "$work/out" -table /nonexistent.csv > "$work/bad.md" 2> "$work/bad.err"
[ $? -eq 1 ] || fail "a missing -table file should exit 1"
grep -q "/nonexistent.csv: cannot read the accuracy table" "$work/bad.err" || fail "message: $(cat "$work/bad.err")"

FINES_DIR=/nonexistent "$exe" "$scenes/channel.json" -output "$work/out" -accuracy 0.02 > "$work/report.md" 2> "$work/err" \
    || fail "sceneCheck exited $? on a good scene: $(cat "$work/err")"
grep -q "| Peclet Pe | 1.16e+03 |" "$work/report.md" || fail "no Peclet number in the report"
grep -q "## Resolution for 2% drag accuracy" "$work/report.md" || fail "no resolution section for -accuracy 0.02"
[ -f "$work/out/sceneCheck.json" ] || fail "no sceneCheck.json"
/usr/bin/python3 - "$work/out/sceneCheck.json" <<'PY' || fail "sceneCheck.json content"
import json, sys
j = json.load(open(sys.argv[1]))
n = j["numbers"]
assert abs(n["peclet"] - 1165) < 1, n["peclet"]
assert abs(n["bond"] - 24.8) < 0.8, n["bond"]
assert j["physics"]["Brownian motion"]["advice"] == "not modelled (fine)"
assert j["accuracy"] == 0.02
PY

"$exe" "$scenes/channel.json" -accuracy zero > /dev/null 2> "$work/err1"
[ $? -eq 1 ] || fail "-accuracy zero should exit 1"
grep -q "\-accuracy: expected a positive number, got 'zero'" "$work/err1" || fail "message: $(cat "$work/err1")"
"$exe" "$work/missing.json" > /dev/null 2> "$work/err2"
[ $? -eq 1 ] || fail "a missing scene should exit 1"
grep -q "missing.json" "$work/err2" || fail "message: $(cat "$work/err2")"
"$exe" > /dev/null 2> "$work/err3"
[ $? -eq 1 ] || fail "no argument should exit 1"
grep -q "give a scene file or -case DIR" "$work/err3" || fail "message: $(cat "$work/err3")"

# Each option with one dash or two, and absurd values: exit 1, one line
# naming the option and what it expects
FINES_DIR=/nonexistent "$exe" "$scenes/channel.json" --output "$work/out2" --accuracy 0.02 > "$work/report2.md" 2> "$work/err" \
    || fail "two-dash options exited $?: $(cat "$work/err")"
cmp -s "$work/out/sceneCheck.json" "$work/out2/sceneCheck.json" || fail "--accuracy and -accuracy differ"
"$exe" -help > "$work/help" 2>&1 || fail "-help exited $?"
for option in --case --accuracy --temperature --velocity --table --output "the drag" "Writes sceneCheck.json"; do
    grep -q -- "$option" "$work/help" || fail "-help does not mention $option"
done
bad() { # OPTION VALUE EXPECTED: exit 1 with one line naming OPTION and EXPECTED
    "$exe" "$scenes/channel.json" -output "$work/bad" "$1" "$2" > /dev/null 2> "$work/errBad"
    [ $? -eq 1 ] || fail "$1 $2 should exit 1"
    [ "$(wc -l < "$work/errBad")" -eq 1 ] || fail "$1 $2: not one line: $(cat "$work/errBad")"
    grep -q -- "$1: $3" "$work/errBad" || fail "$1 $2: message: $(cat "$work/errBad")"
}
for value in nan inf -inf 1e999 -1 0; do
    bad -accuracy "$value" "expected a positive number, got '$value'"
    bad -temperature "$value" "expected a positive number, got '$value'"
    bad -velocity "$value" "expected a positive number, got '$value'"
done
bad -accuracy 1e300 "expected a fraction below 1, got '1e300'"
"$exe" "$scenes/channel.json" -accuracy > /dev/null 2> "$work/err4"
[ $? -eq 1 ] || fail "-accuracy without a value should exit 1"
grep -q -- "--accuracy: 1 required A missing" "$work/err4" || fail "message: $(cat "$work/err4")"
"$exe" "$scenes/channel.json" "$scenes/channel.json" > /dev/null 2> "$work/err5"
[ $? -eq 1 ] || fail "two scenes should exit 1"
grep -q "not expected: .*channel.json" "$work/err5" || fail "message: $(cat "$work/err5")"
"$exe" "$scenes/channel.json" -resolution 8 > /dev/null 2> "$work/err6"
[ $? -eq 1 ] || fail "an unknown option should exit 1"
grep -q "not expected: .*-resolution" "$work/err6" || fail "message: $(cat "$work/err6")"
echo "sceneCheck command line: passed"
