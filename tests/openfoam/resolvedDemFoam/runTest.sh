#!/bin/bash
#------------------------------------------------------------------------------
# runTest.sh NAME WORKDIR: one validation of resolvedDemFoam (ctest
# openfoam.resolvedDemFoam.NAME). The case folders next to this script are
# copied to WORKDIR (under build/) and run there; the checks are Python
# scripts reading the particle time series and the fields. Exits non-zero
# when a check fails.
#   poiseuille      body-force plane Poiseuille flow between walls, no
#                   particles: error against the parabola below 1e-2
#   couette         plane Couette flow, the upper wall's fixedValue sliding,
#                   no drive, no particles: L-inf error against the line below
#                   1e-3, the DEM cloud's wall moving with the patch
#   zickHomsy       fixed sphere of a simple cubic array, 8 cells per diameter,
#                   phi = 0.027, 0.064, 0.125, 0.216: K within 8% of Zick & Homsy
#   settlingSphere  free sphere in a periodic box: terminal velocity within 5%
#                   of the array prediction, at steps below and far above the
#                   particle relaxation time, and with every density times 4
#                   (transportProperties inertiaScale)
#   spinningSphere  free sphere spinning in fluid at rest: spin-down rate within
#                   10% of Kirchhoff's torque -8 pi mu a^3 omega
#   parallel        serial against decomposePar + mpirun -np 2 + reconstructPar:
#                   particle displacements within 1e-6 relative; both runs'
#                   cost breakdowns add up to their wall time (checkCost.py)
#   diffusionBound  the Zick & Homsy cell started above its diffusion bound
#                   (4e-6 s) and written every 5e-6 s: every step at or below
#                   the bound, every write time landed on (checkDiffusionBound.py)
#   badInput        misspelt entries and unknown submodels: FatalIOError, exit 1
#   detectors       each run-time failure detector provoked (checkDetectors.sh):
#                   exit 1, the message, the last good state written
#   restartParallel the same on 2 processors (decomposePar, mpirun -np 2)
#   launchedSphere  a free sphere launched into fluid at rest (periodic box),
#                   rho_p/rho_f 1 and 0.2: it keeps moving forward, slowing
#                   towards the momentum share of the particle and the fluid
#                   outside it
#   restart         the parallel case to T, and to T/2 then startFrom
#                   latestTime to T (writeFormat binary): particles.csv the
#                   same to round-off, continued without duplicates
#------------------------------------------------------------------------------
set -eo pipefail
here="$(cd "${0%/*}" && pwd)"
. "$here/../../../etc/bashrc"
name="${1:?usage: runTest.sh NAME WORKDIR}"
work="${2:?usage: runTest.sh NAME WORKDIR}"
mkdir -p "$work"
python=/usr/bin/python3

# Copy case $1 to $work/$2 and run blockMesh there
newCase()
{
    rm -rf "$work/$2"
    cp -r "$here/$1" "$work/$2"
    blockMesh -case "$work/$2" > "$work/$2/log.blockMesh" 2>&1
}

# Run application $2... in case $1, log to log.$2; show the log on failure
runIn()
{
    local dir="$1"; shift
    "$@" -case "$dir" > "$dir/log.$1" 2>&1 \
        || { tail -30 "$dir/log.$1"; echo "FAILED: $1 in $dir"; exit 1; }
}

case "$name" in
poiseuille)
    newCase poiseuille poiseuille
    runIn "$work/poiseuille" resolvedDemFoam
    "$python" "$here/checkPoiseuille.py" "$work/poiseuille"
    ;;
couette)
    newCase couette couette
    runIn "$work/couette" resolvedDemFoam
    "$python" "$here/checkCouette.py" "$work/couette"
    ;;
zickHomsy)
    "$python" "$here/zickHomsy.py" "$work" 8 0.027 0.064 0.125 0.216 --tolerance 0.08
    ;;
settlingSphere)
    # below the particle relaxation time m/C (0.6 us), and 30 times above it
    # (the implicit drag)
    "$python" "$here/settlingSphere.py" "$work" --maxDeltaT 5e-7 --tolerance 0.05
    "$python" "$here/settlingSphere.py" "$work" --maxDeltaT 2e-5 --tolerance 0.05
    # every density times 4 and nu divided by 4, at the step of 5e-7 s's
    # diffusion number: the same terminal velocity (the forces kept)
    "$python" "$here/settlingSphere.py" "$work" --maxDeltaT 2e-6 --inertiaScale 4 \
        --tolerance 0.05
    ;;
spinningSphere)
    "$python" "$here/spinningSphere.py" "$work" --tolerance 0.1
    ;;
parallel)
    newCase parallel parallelSerial
    runIn "$work/parallelSerial" resolvedDemFoam
    newCase parallel parallelRun
    dir="$work/parallelRun"
    runIn "$dir" decomposePar -force
    mpirun --allow-run-as-root --oversubscribe -np 2 \
        resolvedDemFoam -parallel -case "$dir" > "$dir/log.resolvedDemFoam" 2>&1 \
        || { tail -30 "$dir/log.resolvedDemFoam"; echo "FAILED: mpirun"; exit 1; }
    runIn "$dir" reconstructPar
    [ -f "$dir/1e-05/lagrangian/demCloud/positions" ] \
        || { echo "FAILED: no reconstructed lagrangian cloud"; exit 1; }
    "$python" "$here/checkParallel.py" "$work/parallelSerial" "$dir" 4e-6
    "$python" "$here/checkCost.py" "$work/parallelSerial" 100 768
    "$python" "$here/checkCost.py" "$dir" 100 768
    ;;
diffusionBound)
    # nu 1e-6 m^2/s, cells of 0.5 um, 4 PISO correctors: the bound is
    # 16 h^2 / nu = 4e-6 s; the write interval 5e-6 s is what Time's own
    # adjustment lengthens a 4e-6 s step to
    newCase zickHomsy diffusionBound
    sed -i -e 's/^endTime .*/endTime 5e-5;/' -e 's/^writeInterval .*/writeInterval 5e-6;/' \
        "$work/diffusionBound/system/controlDict"
    runIn "$work/diffusionBound" resolvedDemFoam
    "$python" "$here/checkDiffusionBound.py" "$work/diffusionBound" 4e-6 5e-6 5e-5
    ;;
badInput)
    "$here/checkBadInput.sh" "$work"
    ;;
detectors)
    "$here/checkDetectors.sh" "$work"
    ;;
restart)
    # writeFormat binary: the fluid fields are read back exactly
    for run in restartFull restartHalf
    do
        newCase parallel $run
        sed -i 's/^writeFormat .*/writeFormat binary;/' "$work/$run/system/controlDict"
    done
    runIn "$work/restartFull" resolvedDemFoam
    dir="$work/restartHalf"
    sed -i 's/^endTime .*/endTime 5e-6;/' "$dir/system/controlDict"
    runIn "$dir" resolvedDemFoam
    mv "$dir/log.resolvedDemFoam" "$dir/log.resolvedDemFoam.first"
    sed -i 's/^endTime .*/endTime 1e-5;/; s/^startFrom .*/startFrom latestTime;/' \
        "$dir/system/controlDict"
    runIn "$dir" resolvedDemFoam
    grep -q "demCloud: continuing from the DEM state .*5e-06/uniform/demCloudState" \
        "$dir/log.resolvedDemFoam" \
        || { echo "FAILED: the second run did not continue from 5e-06"; exit 1; }
    "$python" "$here/checkRestart.py" "$work/restartFull" "$dir" 1e-9
    ;;
restartParallel)
    # The restart on 2 processors (decomposePar, mpirun): to T in one run,
    # and to T/2 then startFrom latestTime to T from the processors' own
    # time directories (each holds the replicated DEM and coupling states)
    for run in restartParallelFull restartParallelHalf
    do
        newCase parallel $run
        sed -i 's/^writeFormat .*/writeFormat binary;/' "$work/$run/system/controlDict"
        runIn "$work/$run" decomposePar -force
    done
    runParallel()
    {
        mpirun --allow-run-as-root --oversubscribe -np 2 \
            resolvedDemFoam -parallel -case "$1" > "$1/log.resolvedDemFoam" 2>&1 \
            || { tail -30 "$1/log.resolvedDemFoam"; echo "FAILED: mpirun in $1"; exit 1; }
    }
    runParallel "$work/restartParallelFull"
    dir="$work/restartParallelHalf"
    sed -i 's/^endTime .*/endTime 5e-6;/' "$dir/system/controlDict"
    runParallel "$dir"
    mv "$dir/log.resolvedDemFoam" "$dir/log.resolvedDemFoam.first"
    [ -f "$dir/processor1/5e-06/uniform/demCloudState" ] \
        || { echo "FAILED: no DEM state in processor1/5e-06/uniform"; exit 1; }
    sed -i 's/^endTime .*/endTime 1e-5;/; s/^startFrom .*/startFrom latestTime;/' \
        "$dir/system/controlDict"
    runParallel "$dir"
    grep -q "demCloud: continuing from the DEM state .*5e-06/uniform/demCloudState" \
        "$dir/log.resolvedDemFoam" \
        || { echo "FAILED: the second parallel run did not continue from 5e-06"; exit 1; }
    "$python" "$here/checkRestart.py" "$work/restartParallelFull" "$dir" 1e-9
    ;;
launchedSphere)
    # rho_p/rho_f = 1, then 0.2 (lighter than the fluid: before the added-mass
    # bound of the implicit drag and the returned momentum deficit it turned
    # back to -0.74 v0)
    for ratio in 1 0.2; do
        newCase launchedSphere "launchedSphere$ratio"
        sed -i "s/^density (1000);/density ($(awk "BEGIN{print $ratio*1000}"));/" \
            "$work/launchedSphere$ratio/constant/demParticles"
        runIn "$work/launchedSphere$ratio" resolvedDemFoam
        "$python" - "$work/launchedSphere$ratio/particles.csv" "$ratio" <<'CHECK'
import csv, math, sys
# Momentum of the particle and the fluid outside it is conserved in the periodic box: all
# ends at m_p v0 / (m_p + rho_f (V_box - V_p)); after 20 us (1.2 viscous times a^2/nu of the
# box) the sphere is still on its way down to it, so within a factor 1.5 above, 0.8 below
v0, ratio = 1e-3, float(sys.argv[2])
Vp, Vbox = 4.0 / 3.0 * math.pi * 4e-6**3, 16e-6**3
share = ratio * Vp / (ratio * Vp + Vbox - Vp)
v = [float(r["vx_m_s"]) for r in csv.DictReader(open(sys.argv[1])) if r["fixed"] == "0"]
ok = len(v) > 5 and min(v) > 0 and 0.8 * share < v[-1] / v0 < 1.5 * share
print("launched sphere, rho_p/rho_f = %g: u/v0 from %.3g to %.3g (lowest %.3g); momentum share"
      " %.4f: %s" % (ratio, v[0] / v0, v[-1] / v0, min(v) / v0, share, "ok" if ok else "FAILED"))
sys.exit(0 if ok else 1)
CHECK
    done
    ;;
*)
    echo "runTest.sh: unknown test '$name'" 1>&2
    exit 1
    ;;
esac
#------------------------------------------------------------------------------
