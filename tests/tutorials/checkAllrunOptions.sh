#!/bin/bash
# A tutorial's Allrun refuses bad options before it runs or removes anything:
# exit 1 and a message naming the option and what it takes.
# Usage: checkAllrunOptions.sh PROJECT_ROOT TUTORIAL
root="$1"
tutorial="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The tutorial without its studies' run folders (convergence/results: gigabytes
# in a working tree that has run them), which no Allrun option reads
tar -C "$root/tutorials" --exclude="$tutorial/convergence/results" -cf - "$tutorial" \
    | tar -C "$work" -xf -
mkdir -p "$work/$tutorial/results" && touch "$work/$tutorial/results/kept"
failures=0
refuse()
{
    local expected="$1"; shift
    out=$(FINES_DIR="$root" "$work/$tutorial/Allrun" "$@" 2>&1)
    rc=$?
    if [ "$rc" -eq 1 ] && grep -q -- "$expected" <<< "$out"
    then
        echo "ok   $* -> $expected"
    else
        echo "FAIL $* -> exit $rc, '$out' (expected exit 1 and '$expected')"
        failures=$((failures + 1))
    fi
}
case "$tutorial" in
    detachment)
        refuse "-grid-shift takes two fractions of a cell" -grid-shift "1.2 0"
        refuse "-grid-shift takes two fractions of a cell" -grid-shift "0.5"
        refuse "-tangential-cutoff takes a length in cells >= 0, not '-1'" -tangential-cutoff -1
        refuse "-tangential-cutoff takes a length in cells >= 0, not 'x'" -tangential-cutoff x
        refuse "-normal-gap-offset takes a length in cells >= 0, not '-0.4'" -normal-gap-offset -0.4
        refuse "-pocket-deficit takes a length in cells >= 0, not 'x'" -pocket-deficit x
        refuse "-pocket-range takes a length in cells > 0, not '0'" -pocket-range 0
        refuse "-pair-tangential-cutoff takes a length in cells >= 0, not '-0.3'" -pair-tangential-cutoff -0.3
        refuse "-cells takes an even number" -cells 7
        refuse "-np takes a number of processes >= 1, not '0'" -np 0
        refuse "-np takes a number of processes >= 1, not 'two'" -np two
        refuse "-layout takes pockets or offPeriod" -layout nowhere
        refuse "-solid-weighting takes nobleTorczynski, fixedPermeability or nobleTorczynskiTau1, not 'x'" \
            -solid-weighting x
        refuse "-solid-collision takes bounceBackNonEquilibrium or superposition, not 'x'" \
            -solid-collision x
        refuse "-lubrication-integration takes explicit or implicit, not 'x'" \
            -lubrication-integration x
        refuse "-inertia-scale takes a number >= 1, not '0.5'" -inertia-scale 0.5 ;;
    liberation)
        refuse "-collision takes bgk or trt, not 'mrt'" -collision mrt
        refuse "-solid-weighting takes nobleTorczynski, fixedPermeability or nobleTorczynskiTau1, not 'x'" \
            -solid-weighting x
        refuse "-solid-collision takes bounceBackNonEquilibrium or superposition, not 'x'" \
            -solid-collision x
        refuse "-lubrication takes paper or corrected, not 'none'" -lubrication none
        refuse "-lubrication-integration takes explicit or implicit, not 'exact'" \
            -lubrication-integration exact
        refuse "-np takes a number of processes >= 1, not '0'" -np 0
        refuse "-inertia-scale takes a number >= 1, not 'x'" -inertia-scale x ;;
    dislodgement)
        refuse "-lattice takes paper or recommended, not 'bgk'" -lattice bgk
        refuse "Usage" -tau 1 ;;
    *) echo "checkAllrunOptions.sh: no refusals listed for '$tutorial'"; exit 1 ;;
esac
[ -e "$work/$tutorial/results/kept" ] || { echo "FAIL: a refused run removed results/"; failures=$((failures + 1)); }
exit $((failures > 0))
