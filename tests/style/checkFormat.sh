#!/bin/bash
# The plain C++ core laid out as .clang-format says: clang-format --dry-run
# over src/colloid, src/dem, src/geometry, src/cli, lbmReference and the plain
# C++ applications (the OpenFOAM code keeps OpenFOAM's layout). With -fix it
# formats them in place instead.
# Usage: checkFormat.sh ROOT [-fix]
set -euo pipefail
cd "$1"
mapfile -t files < <(git ls-files 'src/colloid/*.cpp' 'src/colloid/*.h' 'src/dem/*.cpp' \
    'src/dem/*.h' 'src/geometry/*.cpp' 'src/geometry/*.h' 'src/cli/*.h' 'lbmReference/*.cpp' \
    'lbmReference/*.h' 'applications/*.cpp' 'applications/*.h')
if [ "${2:-}" = -fix ]
then
    clang-format -i "${files[@]}"
    echo "formatted ${#files[@]} files"
    exit 0
fi
log=$(mktemp)
trap 'rm -f "$log"' EXIT
if clang-format --dry-run --Werror "${files[@]}" 2> "$log"
then
    echo "passed: ${#files[@]} files laid out as .clang-format says"
else
    grep -c "error:" "$log" | xargs echo "FAILED: differences from .clang-format:"
    head -40 "$log"
    echo "run tests/style/checkFormat.sh . -fix to format them"
    exit 1
fi
