#!/bin/bash
# Runs the near-contact study's reduced set (benchmarks/nearContact/run
# -reduced: wall-normal and two-sphere sweeps, 8 cells per diameter, tau 1)
# with each method's recommended setting into OUT, then checkNearContact.py on
# it:
#   lbmDem           TRT, Noble and Torczynski's weighting, the corrected
#                    lubrication's widened-gap normal form at its calibrated
#                    0.4 cells per sphere surface within 8 cells, 12-radius box
#   resolvedDemFoam  the widened-gap form at its own calibrated 0.3 cells
#                    within 8 cells, 12-radius box (a 6-radius box leaves the
#                    normalisation 22% off), the fluid step nu dt / dx^2 = 16
#                    (about 7 minutes of one core; 4 takes about 9)
# Usage: runNearContact.sh SOURCE_DIR OUT [lbmDem|resolvedDemFoam]
set -eo pipefail
source_dir="$1" out="$2" method="${3:-lbmDem}"
rm -rf "$out"
mkdir -p "$out"
case "$method" in
    lbmDem)
        settings=(-collision trt -solidWeighting nobleTorczynski -normalGapOffset 0.4
                  -lateral 12 -clearance 4) ;;
    resolvedDemFoam)
        settings=(-method resolvedDemFoam -diffusion 16 -normalGapOffset 0.3 -lateral 12
                  -clearance 4) ;;
    *)
        echo "$0: unknown method '$method' (expected lbmDem or resolvedDemFoam)" 1>&2
        exit 1 ;;
esac
"$source_dir/benchmarks/nearContact/run" -reduced -lubrication corrected -normalCutoff 8 \
    "${settings[@]}" -work "$out/work" -results "$out/results"
/usr/bin/python3 "$(dirname "$0")/checkNearContact.py" reduced "$out/results"
