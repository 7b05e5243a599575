#!/bin/bash
# Golden reference of the lbmDem executable (ctest golden.lbmDem.executable):
# the scene tests/golden/scenes/bedAndFines.json run for its 20 coupled steps
# on one thread, every particle's state and forces in particles.csv after 1,
# 10 and 20 steps against tests/reference/lbmDem.executable.bedAndFines.json
# (particleSeriesGolden.py; FINES_REGENERATE_GOLDEN=1 rewrites it).
# Usage: lbmDemGolden.sh <lbmDem> <work folder>
set -u
lbmDem="$1"
work="$2"
here="$(cd "${0%/*}" && pwd)"
rm -rf "$work"
mkdir -p "$work"
cp "$here/scenes/bedAndFines.json" "$work/"
cd "$work" || exit 1
OMP_NUM_THREADS=1 "$lbmDem" bedAndFines.json > log.lbmDem 2>&1 \
    || { tail -20 log.lbmDem; echo "FAILED: lbmDem bedAndFines.json"; exit 1; }
/usr/bin/python3 "$here/particleSeriesGolden.py" \
    --series results/particles.csv \
    --reference "$(cd "$here/../reference" && pwd)/lbmDem.executable.bedAndFines.json" \
    --outputs 1,10,20 --box-length 8e-6,1.2e-5,8e-6 \
    --input tests/golden/scenes/bedAndFines.json="$here/scenes/bedAndFines.json" \
    --what "Per-particle state and forces in lbmDem's particles.csv on tests/golden/scenes/bedAndFines.json after 1, 10 and 20 coupled steps (outputs 1, 10, 20), one thread" \
    --generator "tests/golden/lbmDemGolden.sh (ctest golden.lbmDem.executable)"
