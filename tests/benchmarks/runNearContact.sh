#!/bin/bash
# Runs the near-contact study's reduced set (benchmarks/nearContact/run
# -reduced: wall-normal and two-sphere sweeps, 8 cells per diameter, tau 1)
# with the recommended setting (TRT, Noble and Torczynski's weighting, the
# corrected lubrication's widened-gap normal form at its calibrated 0.4 cells
# per sphere surface within 8 cells) in the 12-radius box, into OUT, then
# checkNearContact.py on it.
# Usage: runNearContact.sh SOURCE_DIR OUT
set -eo pipefail
source_dir="$1" out="$2"
rm -rf "$out"
mkdir -p "$out"
"$source_dir/benchmarks/nearContact/run" -reduced -collision trt -solidWeighting nobleTorczynski \
    -lubrication corrected -normalCutoff 8 -normalGapOffset 0.4 -lateral 12 -clearance 4 \
    -work "$out/work" -results "$out/results"
/usr/bin/python3 "$(dirname "$0")/checkNearContact.py" reduced "$out/results"
