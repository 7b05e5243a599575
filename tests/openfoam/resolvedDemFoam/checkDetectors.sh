#!/bin/bash
#------------------------------------------------------------------------------
# checkDetectors.sh WORKDIR: each run-time failure detector of resolvedDemFoam
# (src/demCloud/failureDetectors.H) provoked on a tiny broken copy of a test
# case. Each run must stop with exit status 1 and a FatalError
#   "resolvedDemFoam failed at t = ... s (time step N): <what, where>"
# whose text names the detector, and must leave its last good state: either
# written at its own time (that directory then holds U, p and, with
# particles, the lagrangian cloud, all finite) or named as the last time on
# disk.
#   courant        fixed step, the flow speeds up past maxCo; then a restart
#                  from the last good state with the limit raised
#   nonFiniteFluid a body force of 1e120 m/s^2 overflows U in the second step
#   leftDomain     a heavy particle without contact law flies through a wall
#   explicitDrag   implicitDrag false at a step of 0.85 tau_p
#   fluidEnergy    2 PISO correctors at a fixed step of diffusion number 80
# and one that must not stop: lightParticle, rho_p/rho_f = 0.01 at a step of
# 0.45 tau_p, which diverged before the implicit drag's added-mass bound
#------------------------------------------------------------------------------
set -o pipefail
here="$(cd "${0%/*}" && pwd)"
. "$here/../../../etc/bashrc"
work="${1:?usage: checkDetectors.sh WORKDIR}/detectors"
failed=0

# expectRunFailure LABEL CASE EXPECTED-REGEX [FILE SED-EXPRESSION]...
expectRunFailure()
{
    local label="$1" source="$2" expected="$3"
    shift 3
    local dir="$work/$label"
    rm -rf "$dir"
    cp -r "$here/$source" "$dir"
    while [ $# -ge 2 ]
    do
        sed -i "$2" "$dir/$1" || { echo "FAILED: $label: sed on $1"; failed=1; return; }
        shift 2
    done
    blockMesh -case "$dir" > "$dir/log.blockMesh" 2>&1
    resolvedDemFoam -case "$dir" > "$dir/log.resolvedDemFoam" 2>&1
    local status=$?
    local log="$dir/log.resolvedDemFoam"
    local message
    message="$(grep -A1 "FOAM FATAL ERROR" "$log" | tail -1)"
    local problem=""
    [ "$status" -eq 1 ] || problem="exit status $status, expected 1"
    echo "$message" | grep -q "^resolvedDemFoam failed at t = .* s (time step [0-9]*): " \
        || problem="$problem; no 'resolvedDemFoam failed at t = ... (time step N)' message"
    echo "$message" | grep -Eq -- "$expected" \
        || problem="$problem; message without '$expected'"
    local saved
    saved="$(grep -A2 "FOAM FATAL ERROR" "$log" | tail -1)"
    if echo "$saved" | grep -q "was written to"
    then
        local goodDir
        goodDir="$(echo "$saved" | sed 's/.*was written to "\([^"]*\)".*/\1/')"
        [ -f "$goodDir/U" ] && [ -f "$goodDir/p" ] \
            || problem="$problem; no U, p in the last good state $goodDir"
        grep -qiE "nan|inf" "$goodDir/U" "$goodDir/p" 2>/dev/null \
            && problem="$problem; the last good state $goodDir is not finite"
        if grep -q "radius *([0-9]" "$dir/constant/demCloudProperties" \
            "$dir/constant/demParticles" 2>/dev/null
        then
            [ -f "$goodDir/lagrangian/demCloud/positions" ] \
                || problem="$problem; no lagrangian cloud in the last good state"
        fi
    elif ! echo "$saved" | grep -q "is the last time on disk"
    then
        problem="$problem; the message says nothing of the last good state"
    fi
    if [ -n "$problem" ]
    then
        echo "FAILED: $label: ${problem#; }"
        tail -20 "$log"
        failed=1
    else
        echo "$label: exit status 1, message: $message"
        echo "    $saved"
    fi
}

mkdir -p "$work"

# The channel flow starts from rest and speeds up: Courant 0.004 at steady
# state, above the limit 2e-4 within a few steps
expectRunFailure courant parallel \
    "Courant number [0-9.e-]+ is above maxCo 0.0002 .*for the fixed step .* in cell [0-9]+ at \(" \
    system/controlDict 's/^adjustTimeStep .*/adjustTimeStep no;/; s/^maxCo .*/maxCo 2e-4;/'

# The last good state is a restart point: with the limit raised the run
# continues from it (the DEM state read back) to 6e-7 s (OpenFOAM counts
# the write interval from the start time)
dir="$work/courant"
sed -i 's/^maxCo .*/maxCo 0.5;/; s/^startFrom .*/startFrom latestTime;/; s/^endTime .*/endTime 6e-7;/; s/^writeInterval .*/writeInterval 5e-7;/' \
    "$dir/system/controlDict"
if resolvedDemFoam -case "$dir" > "$dir/log.resolvedDemFoam.restart" 2>&1 \
    && grep -q "continuing from the DEM state .*/1e-07/uniform/demCloudState" \
        "$dir/log.resolvedDemFoam.restart" \
    && [ -f "$dir/6e-07/uniform/demCloudState" ]
then
    echo "courant: restarted from the last good state 1e-07 and ran to 6e-07"
else
    echo "FAILED: courant: no restart from the last good state 1e-07 to 6e-07"
    tail -12 "$dir/log.resolvedDemFoam.restart"
    failed=1
fi

# No particles; the Courant check held off (maxCo 1e300): U = g dt ~ 1e114
# after the first step, and its convection overflows in the second
expectRunFailure nonFiniteFluid poiseuille \
    "fluid state is not finite after the (momentum predictor|pressure solution|velocity correction): U = .* in cell [0-9]+ at \(" \
    constant/fvOptions 's/((80 0 0) 0)/((1e120 0 0) 0)/' \
    system/controlDict 's/^adjustTimeStep .*/adjustTimeStep no;/; s/^maxCo .*/maxCo 1e300;/'

# Particle 1 (dense, 1 m/s towards the upper wall at y = 4 um from y = 2.4 um)
# with no contact, DLVO or lubrication law crosses the wall in about 16 steps
expectRunFailure leftDomain parallel \
    "DEM step failed: particle id 1 left the domain through the upper y wall at t = " \
    constant/demCloudProperties \
    's/^contactModel .*/contactModel none;/; s/^colloidModel .*/colloidModel none;/; s/^lubricationModel .*/lubricationModel none;/; s/id          (1 2);/id (1 2); velocity ((0 1 0) (0 0 0)); density (1e5 2650);/'

# rho_p/rho_f = 0.01 (below the start-up bound lightParticleDensityRatio,
# switched off here; checkBadInput.sh tests the refusal) at a step of 0.45
# tau_p (1e-9 s): the implicit drag with the added-mass bound holds it
# (lightParticleSweep.py: stable at every step tried); before that bound such
# steps diverged, and a detector stopped them
dir="$work/lightParticle"
rm -rf "$dir"
cp -r "$here/parallel" "$dir"
sed -i 's/id          (1 2);/id (1 2); density (10 10);/' "$dir/constant/demCloudProperties"
sed -i 's/^deltaT .*/deltaT 1e-9;/; s/^maxDeltaT .*/maxDeltaT 1e-9;/; s/^endTime .*/endTime 2e-8;/' \
    "$dir/system/controlDict"
echo "lightParticleDensityRatio 0;" >> "$dir/system/controlDict"
blockMesh -case "$dir" > "$dir/log.blockMesh" 2>&1
if resolvedDemFoam -case "$dir" > "$dir/log.resolvedDemFoam" 2>&1
then
    echo "lightParticle: rho_p/rho_f = 0.01 at dt = 0.45 tau_p runs (20 steps)"
else
    echo "FAILED: lightParticle: rho_p/rho_f = 0.01 at dt = 0.45 tau_p stopped"
    tail -12 "$dir/log.resolvedDemFoam"
    failed=1
fi

# The fluid energy ledger: the Zick & Homsy cell (a fixed sphere, periodic)
# at a fixed step of 2e-5 s (diffusion number 80) with 2 PISO correctors and
# the Courant check off; its drag flips sign between steps at 3e5 times the
# right value (3 correctors hold it, and stay 1000 times below the ledger's
# tolerance)
expectRunFailure fluidEnergy zickHomsy \
    "the fluid's kinetic energy grew without a source: .* above fluidEnergyTolerance 0.1 \(system/controlDict\); fastest \|U\| .* in cell [0-9]+ at \(.*raise nCorrectors" \
    system/controlDict 's/^adjustTimeStep .*/adjustTimeStep no;/; s/^maxCo .*/maxCo 1e6;/; s/^deltaT .*/deltaT 2e-5;/' \
    system/fvSolution 's/nCorrectors         4;/nCorrectors 2;/'

# Explicit drag: tau_p = 5.9e-7 s at 2650 kg/m^3, a fixed step of 5e-7 s is
# 0.85 tau_p, above 0.3 tau_p (diverged at 0.4 in the sweep)
expectRunFailure explicitDrag parallel \
    "fluid step 5e-07 s is 0.84.* times the relaxation time .* of particle 1 at \(.*above explicitDragStepCoeff .*implicitDrag false" \
    constant/demCloudProperties 's/^particles/coupling { implicitDrag false; }\nparticles/' \
    system/controlDict 's/^adjustTimeStep .*/adjustTimeStep no;/; s/^deltaT .*/deltaT 5e-7;/'

[ "$failed" -eq 0 ] && echo "passed"
exit "$failed"
#------------------------------------------------------------------------------
