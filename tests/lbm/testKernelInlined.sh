#!/bin/bash
# The per-cell collision is inlined into every sweep of the library (the
# FINES_LBM_KERNEL attribute of lbm/collision.h): an out-of-line copy of it
# means some sweep calls it once per cell and its bulk loop runs scalar,
# which made the forced sweeps four times slower (71 against 265 MLUPS on
# 128^3, 2 threads, lbmBenchmark) without changing a bit of their results.
# Usage: testKernelInlined.sh LIBRARY
. "$(dirname "$0")/checks.sh"
library=$1
symbols=$(nm -C --defined-only "$library") || { echo "FAILED: nm cannot read $library"; exit 1; }
check "nm lists the library's sweeps" '[[ "$symbols" == *"FluidLattice::step"* ]]'
for kernel in collideBgk collideTrt collideCell moments equilibrium guoPairTerms; do
    copies=$(grep -c "fines::lbm::$kernel\b\|fines::lbm::detail::$kernel\b" <<< "$symbols")
    check "no out-of-line copy of $kernel ($copies found)" '[ "$copies" -eq 0 ]'
done
finish
