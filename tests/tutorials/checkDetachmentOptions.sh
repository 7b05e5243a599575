#!/bin/bash
# The detachment tutorial's Allrun refuses bad options before it runs or
# removes anything: exit 1 and a message naming the option and what it takes.
# Usage: checkDetachmentOptions.sh PROJECT_ROOT
root="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$root/tutorials/detachment" "$work/detachment"
mkdir -p "$work/detachment/results" && touch "$work/detachment/results/kept"
failures=0
refuse()
{
    local expected="$1"; shift
    out=$(FINES_DIR="$root" "$work/detachment/Allrun" "$@" 2>&1)
    rc=$?
    if [ "$rc" -eq 1 ] && grep -q -- "$expected" <<< "$out"
    then
        echo "ok   $* -> $expected"
    else
        echo "FAIL $* -> exit $rc, '$out' (expected exit 1 and '$expected')"
        failures=$((failures + 1))
    fi
}
refuse "-grid-shift takes two fractions of a cell" -grid-shift "1.2 0"
refuse "-grid-shift takes two fractions of a cell" -grid-shift "0.5"
refuse "-tangential-cutoff takes a cut-off in cells >= 0, not '-1'" -tangential-cutoff -1
refuse "-tangential-cutoff takes a cut-off in cells >= 0, not 'x'" -tangential-cutoff x
refuse "-cells takes an even number" -cells 7
refuse "-layout takes pockets or offPeriod" -layout nowhere
[ -e "$work/detachment/results/kept" ] || { echo "FAIL: a refused run removed results/"; failures=$((failures + 1)); }
exit $((failures > 0))
