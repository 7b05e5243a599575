#!/bin/bash
#------------------------------------------------------------------------------
# The liberation scene (tutorials/liberation/case, the paper's section 4.3 bed
# at its default drive) made in a temporary folder with blockMesh,
# placeParticles and caseToScene, then sceneSwitchBenchmark on it: full physics
# with the full and the incremental immersed-boundary update, the scene check's
# advice, each force law off.
#   Usage: runSceneSwitchBenchmark.sh [sceneSwitchBenchmark options, e.g. --steps 100]
#------------------------------------------------------------------------------
set -eo pipefail
here=$(cd "${0%/*}" && pwd)
. "${FINES_DIR:-$(cd "$here/../.." && pwd)}/etc/bashrc"
work=$(mktemp -d /tmp/sceneSwitchBenchmark.XXXXXX)
trap 'rm -rf "$work"' EXIT
cp -r "$FINES_DIR/tutorials/liberation/case" "$work/case"
blockMesh -case "$work/case" > "$work/log.blockMesh" 2>&1 || { cat "$work/log.blockMesh"; exit 1; }
placeParticles -case "$work/case" > "$work/log.placeParticles" 2>&1 || { cat "$work/log.placeParticles"; exit 1; }
caseToScene -case "$work/case" > "$work/log.caseToScene" 2>&1 || { cat "$work/log.caseToScene"; exit 1; }
exe="$FINES_DIR/build/platform/bin/sceneSwitchBenchmark"
[ -x "$exe" ] || exe=$(command -v sceneSwitchBenchmark)
"$exe" "$work/case/scene.json" "$@"
