#!/bin/bash
# The Zick & Homsy study of the partially saturated cells: the drag of a
# periodic simple cubic array at 8 cells per diameter, phi 0.027-0.343, tau
# 0.6, 1, 1.5, for BGK and TRT (Lambda 3/16), both solid operators and both
# weightings (Noble-Torczynski, fixed permeability), into
# benchmarks/lbm/zickHomsyStudy.csv, which tests/lbm checks
# (ImmersedBoundary.ZickHomsyStudyMeetsItsTolerances). About a minute on one
# core.
# Usage: benchmarks/lbm/runZickHomsyStudy.sh [build folder (default build)]
set -eu
here="$(cd "${0%/*}" && pwd)"
build="${1:-$here/../../build}"
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
FINES_ZICK_HOMSY_CSV="$here/zickHomsyStudy.csv" "$build/tests/bin/lbmTests" \
    --gtest_also_run_disabled_tests --gtest_filter='ImmersedBoundary.DISABLED_ZickHomsyStudy'
echo "wrote $here/zickHomsyStudy.csv"
