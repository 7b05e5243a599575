#!/bin/bash
#------------------------------------------------------------------------------
# The scene check of every tutorial: tutorials/<t>/sceneCheck.md, the report
# of the tutorial's main scene and a table of all its runs. The scenes are
# made in a temporary folder as the tutorials' Allrun make them (makeScenes.py;
# blockMesh, placeParticles and caseToScene for the case directories, with the
# Allrun's edits for each run); nothing is run and nothing is written into the
# tutorials' results. dlvoCurve and dlvoSensitivity have no scene (they draw
# colloidForces curves): they are checked on the two-fine DEM scene of their
# parameters.
#   Usage: applications/utilities/sceneCheck/checkTutorials.sh [tutorial ...]
#------------------------------------------------------------------------------
set -eo pipefail
here=$(cd "${0%/*}" && pwd)
. "${FINES_DIR:-$(cd "$here/../../.." && pwd)}/etc/bashrc"
root=$FINES_DIR
table="/usr/bin/python3 $here/sceneCheckTable.py"
work=$(mktemp -d /tmp/checkTutorials.XXXXXX)
trap 'rm -rf "$work"' EXIT
tutorials=${*:-"dlvoCurve dlvoVerification dlvoSensitivity dislodgement detachment liberation"}

# check NAME SCENE: sceneCheck.json in $work/checks/NAME, the report in NAME.md
check() {
    mkdir -p "$work/checks/$1"
    sceneCheck "$2" -output "$work/checks/$1" > "$work/checks/$1.md" 2> "$work/checks/$1.err" \
        || { cat "$work/checks/$1.err"; exit 1; }
    sed -i "s|$root/||g" "$work/checks/$1.md"
}
checkCase() {
    mkdir -p "$work/checks/$1"
    sceneCheck -case "$2" -output "$work/checks/$1" > "$work/checks/$1.md" 2> "$work/checks/$1.err" \
        || { cat "$work/checks/$1.err"; exit 1; }
    sed -i -e "s|\`$2 (caseToScene)\`|\`tutorials/$3/case\` ($1, through caseToScene)|" \
           -e "s|from the OpenFOAM case $2\$|from the OpenFOAM case tutorials/$3/case ($1)|" \
           -e "s|$root/||g" "$work/checks/$1.md"
}
# A case as the tutorial's Allrun prepares it: copy, edit (sed arguments per file), mesh
prepareCase() {
    local dst=$1 src=$2
    cp -r "$src" "$dst"
    blockMesh -case "$dst" > "$dst/log.blockMesh" 2>&1 || { cat "$dst/log.blockMesh"; exit 1; }
    placeParticles -case "$dst" > "$dst/log.placeParticles" 2>&1 || { cat "$dst/log.placeParticles"; exit 1; }
}
rows() { local out=(); for n in "$@"; do out+=("$n=$work/checks/$n/sceneCheck.json"); done; $table "${out[@]}"; }

# A DEM-only two-fine scene: the fines of the DLVO curves (2 um, -30 mV) in a
# 10 um periodic box, 100 nm apart, one fixed (as dlvoVerification's)
twoFines() { # FILE DLVO_JSON DESCRIPTION
    cat > "$1" <<EOF
{
  "description": "$3",
  "box": {"lo": [0, 0, 0], "hi": [1e-5, 1e-5, 1e-5], "boundaries": ["periodic", "periodic", "periodic"]},
  "material": {"density": 2650, "normalStiffness": 0.5, "friction": 0.3},
  "forces": {"contact": true, "dlvo": $2},
  "particles": [
    {"id": 1, "radius": 2e-6, "position": [3e-6, 5e-6, 5e-6], "fixed": true},
    {"id": 2, "radius": 2e-6, "position": [7.1e-6, 5e-6, 5e-6]}
  ],
  "time": {"step": 2e-8, "end": 1e-5}
}
EOF
}

header() { # TUTORIAL
    cat <<EOF
# Scene check: $1

Made by \`applications/utilities/sceneCheck/checkTutorials.sh $1\` (\`sceneCheck\`, see
\`applications/utilities/sceneCheck/sceneCheck.h\` for every definition and threshold). The flow
velocity is the plane Poiseuille peak between the walls, an upper bound where particles fill part of
the channel; "missing" means the numbers say a physics matters that the scene leaves out.

EOF
}

for t in $tutorials
do
    out="$root/tutorials/$t/sceneCheck.md"
    case "$t" in
    dlvoCurve|dlvoSensitivity)
        twoFines "$work/att.json" '{"hamaker": 2.02e-21, "debyeLength": 6.05e-10, "particlePotential": -0.03}' \
            "two 2 um fines, -30 mV, Table 5 brine (3000 mg/L, Debye length 0.605 nm)"
        twoFines "$work/rep.json" '{"hamaker": 2.02e-21, "salinity": 1.882, "particlePotential": -0.03}' \
            "two 2 um fines, -30 mV, 110 mg/L NaCl (Debye length 7.06 nm)"
        twoFines "$work/short.json" '{"hamaker": 2.02e-21, "debyeLength": 1e-10, "particlePotential": -0.03}' \
            "two 2 um fines, -30 mV, Debye length 0.1 nm (Fig 7b, shortest)"
        twoFines "$work/long.json" '{"hamaker": 2.02e-21, "debyeLength": 7.5e-9, "particlePotential": -0.03}' \
            "two 2 um fines, -30 mV, Debye length 7.5 nm (Fig 7b, longest)"
        check attractive "$work/att.json"
        check repulsive "$work/rep.json"
        check debye0.1nm "$work/short.json"
        check debye7.5nm "$work/long.json"
        {
            header "$t"
            echo "This tutorial runs no scene: it draws DLVO force curves with \`colloidForces\`. Checked here are"
            echo "DEM-only scenes of two of its fines (2 um, -30 mV, 100 nm apart, one fixed, no gravity),"
            echo "the paper's two brines and the ends of the Debye-length sweep of Fig 7b."
            echo
            rows attractive repulsive debye0.1nm debye7.5nm
            echo
            echo "Below the cut-off h_c (1% of the radius, 20 nm) the force is held at its value there: a Debye"
            echo "length well below h_c (0.1 and 0.6 nm) leaves the double layer entirely inside the cut-off, so"
            echo "these curves show van der Waals alone from h_c down; 7 nm reaches past it."
            echo
            echo "## The attractive brine in full"
            echo
            sed 1d "$work/checks/attractive.md"
            echo
            echo "## The repulsive brine: warnings"
            echo
            sed -n '/^## Warnings/,$p' "$work/checks/repulsive.md" | sed 1d
        } > "$out" ;;
    dlvoVerification)
        names=()
        for s in "$root"/tutorials/dlvoVerification/scenes/*.json
        do
            n=$(basename "$s" .json)
            check "$n" "$s"
            names+=("$n")
        done
        {
            header "$t"
            echo "DEM-only scenes (\`tutorials/dlvoVerification/scenes\`), no gravity, no fluid."
            echo
            rows "${names[@]}"
            echo
            echo "## twoParticleAttractive in full"
            echo
            sed 1d "$work/checks/twoParticleAttractive.md"
        } > "$out" ;;
    dislodgement)
        /usr/bin/python3 "$root/tutorials/dislodgement/makeScenes.py" "$work/dis" > /dev/null
        names=()
        for s in "$work"/dis/*/scene.json
        do
            n=$(basename "$(dirname "$s")")
            check "$n" "$s"
            names+=("$n")
        done
        {
            header "$t"
            echo "The scenes of \`makeScenes.py\` (the fixed and the free top particle at six pressure"
            echo "differences, tau 0.6 and 1, and the 16 cells-per-diameter grid check)."
            echo
            rows "${names[@]}"
            echo
            echo "## free_0.1Pa_tau0.6 in full (the paper's lowest flow: its eq (26) Pe = 130 from the measured"
            echo "17.3 um/s; here the Poiseuille upper bound)"
            echo
            sed 1d "$work/checks/free_0.1Pa_tau0.6.md" | sed "s|\`$work/dis/|\`|"
        } > "$out" ;;
    detachment)
        src="$root/tutorials/detachment/case"
        prepareCase "$work/attractive" "$src"
        cp -r "$src" "$work/noLubrication.src"
        sed -i "s/^lubricationModel .*/lubricationModel    none;/" "$work/noLubrication.src/constant/demCloudProperties"
        prepareCase "$work/noLubrication" "$work/noLubrication.src"
        cp -r "$src" "$work/repulsive.src"
        sed -i "s|^\( *\)debyeLength .*|\1salinity            1.882;|" "$work/repulsive.src/constant/demCloudProperties"
        prepareCase "$work/repulsive" "$work/repulsive.src"
        for n in attractive noLubrication repulsive; do checkCase "$n" "$work/$n" detachment; done
        {
            header "$t"
            echo "The three runs of \`Allrun\` (the case as it is; lubrication off; the 110 mg/L brine),"
            echo "each through \`sceneCheck -case\` (caseToScene), so both methods' resolutions are given."
            echo
            rows attractive noLubrication repulsive
            echo
            echo "## attractive in full"
            echo
            sed 1d "$work/checks/attractive.md"
        } > "$out" ;;
    liberation)
        src="$root/tutorials/liberation/case"
        names=()
        for run in attractive_1.5 attractive_15 attractive_75 repulsive_15
        do
            dp=${run#*_}
            g=$(/usr/bin/python3 -c "print(repr($dp/(1000.0*32e-6)))")
            cp -r "$src" "$work/$run.src"
            sed -i "s/^\( *U *\)((.* 0 0) 0);/\1(($g 0 0) 0);/" "$work/$run.src/constant/fvOptions"
            case "$run" in
                repulsive_*) sed -i "s|^\( *\)debyeLength .*|\1salinity            1.882;|" \
                    "$work/$run.src/constant/demCloudProperties" ;;
            esac
            prepareCase "$work/$run" "$work/$run.src"
            checkCase "$run" "$work/$run" liberation
            names+=("$run")
        done
        {
            header "$t"
            echo "Four of the runs of \`Allrun\` (the drive g = dP / (rho L) of 1.5, 15 and 75 Pa; the 110 mg/L"
            echo "brine at 15 Pa), each through \`sceneCheck -case\`. The Poiseuille estimate overstates the flow"
            echo "over the bed: at 75 Pa it gives 0.066 m/s where the default run measured 0.017 m/s"
            echo "(\`results/summary.json\`, maxFlow_m_s)."
            echo
            rows "${names[@]}"
            echo
            echo "## attractive_15 in full"
            echo
            sed 1d "$work/checks/attractive_15.md"
        } > "$out" ;;
    *) echo "checkTutorials.sh: no tutorial $t" 1>&2; exit 1 ;;
    esac
    echo "$out"
done
