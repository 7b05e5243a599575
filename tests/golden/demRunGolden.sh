#!/bin/bash
# Golden reference of the demRun executable (ctest golden.demRun.executable):
# the dlvoVerification tutorial's fiveParticle scene (a free particle above
# four fixed ones, contact and DLVO), its first 5e-4 s (25000 steps, the
# approach before contact) with an output every 1e-4 s; every particle's state
# and forces in particles.csv at the 6 outputs against
# tests/reference/demRun.executable.fiveParticle.json
# (particleSeriesGolden.py; FINES_REGENERATE_GOLDEN=1 rewrites it).
# Usage: demRunGolden.sh <demRun> <work folder>
set -u
demRun="$1"
work="$2"
here="$(cd "${0%/*}" && pwd)"
root="$(cd "$here/../.." && pwd)"
scene="tutorials/dlvoVerification/scenes/fiveParticle.json"
rm -rf "$work"
mkdir -p "$work"
cd "$work" || exit 1
/usr/bin/python3 - "$root/$scene" <<'PYTHON'
import json, sys
scene = json.load(open(sys.argv[1]))
scene["time"]["end"] = 5e-4
scene["output"] = {"interval": 1e-4, "directory": "results"}
json.dump(scene, open("fiveParticle.json", "w"), indent=1)
PYTHON
"$demRun" fiveParticle.json > log.demRun 2>&1 \
    || { tail -20 log.demRun; echo "FAILED: demRun fiveParticle.json"; exit 1; }
/usr/bin/python3 "$here/particleSeriesGolden.py" \
    --series results/particles.csv \
    --reference "$root/tests/reference/demRun.executable.fiveParticle.json" \
    --outputs 0,1,2,3,4,5 --box-length 1e-5,1e-5,1e-5 \
    --input "$scene with time.end 5e-4, output.interval 1e-4=$work/fiveParticle.json" \
    --position-relative 1e-10 \
    --what "Per-particle state and forces in demRun's particles.csv on $scene cut to 5e-4 s (25000 steps), at its 6 outputs" \
    --generator "tests/golden/demRunGolden.sh (ctest golden.demRun.executable)"
