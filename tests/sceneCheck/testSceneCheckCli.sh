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
echo "sceneCheck command line: passed"
