#!/bin/bash
# The Zick & Homsy study of the partially saturated cells: the drag of a
# periodic simple cubic array at 8 cells per diameter, phi 0.027-0.343, tau
# 0.6, 1, 1.5, for BGK and TRT (Lambda 3/16), both solid operators and both
# weightings (Noble-Torczynski, fixed permeability), into
# benchmarks/lbm/zickHomsyStudy.csv, which tests/lbm checks
# (ImmersedBoundary.ZickHomsyStudyMeetsItsTolerances); and the sphere moved
# against the lattice by 0, 1/4 and 1/2 cell along the diagonal for TRT's
# weightings into benchmarks/lbm/zickHomsyPlacement.csv
# (ZickHomsyPlacementStudyMeetsItsTolerances). About three minutes on one
# core.
# Usage: benchmarks/lbm/runZickHomsyStudy.sh [build folder (default build)]
set -eu
here="$(cd "${0%/*}" && pwd)"
build="${1:-$here/../../build}"
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
FINES_ZICK_HOMSY_CSV="$here/zickHomsyStudy.csv" "$build/tests/bin/lbmTests" \
    --gtest_also_run_disabled_tests --gtest_filter='ImmersedBoundary.DISABLED_ZickHomsyStudy'
echo "wrote $here/zickHomsyStudy.csv"
FINES_ZICK_HOMSY_PLACEMENT_CSV="$here/zickHomsyPlacement.csv" "$build/tests/bin/lbmTests" \
    --gtest_also_run_disabled_tests --gtest_filter='ImmersedBoundary.DISABLED_ZickHomsyPlacementStudy'
echo "wrote $here/zickHomsyPlacement.csv"
