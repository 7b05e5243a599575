#!/bin/bash
#------------------------------------------------------------------------------
# runTutorial.sh: smoke test of one tutorial. Copies tutorials/TUTORIAL of the
# project to DEST/TUTORIAL (fresh), cleans it (its Allclean), runs its Allrun
# with FINES_DIR set to the project, and checks that every FILE exists there
# and is non-empty; every FILE ending in .csv must have a header and at least
# one data row, all of the same number of fields, each a finite number.
# Then runs the optional CHECK in the copied folder (a .py file with PYTHON,
# anything else as an executable), e.g. a check of the physics of the results.
#
# Usage: runTutorial.sh [options] TUTORIAL FILE...
#   -root DIR    the project (default: two folders above this script)
#   -dest DIR    where the copy goes (default: ROOT/build/tutorials)
#   -python PY   interpreter of a .py CHECK (default /usr/bin/python3)
#   -check FILE  run FILE in the copied folder after the file checks
#   -args "A..." arguments of Allrun (e.g. -quick)
#   -allrun NAME the tutorial's script to run instead of Allrun
# FILE paths are relative to the copied tutorial folder. Allrun takes the
# executables from ROOT's etc/bashrc, i.e. the project's platform folder.
#------------------------------------------------------------------------------
set -eo pipefail

usage() { sed -n '3,19p' "$0" | sed 's/^# \{0,1\}//'; exit "${1:-0}"; }
fail() { echo "runTutorial.sh: $*" 1>&2; exit 1; }

root="$(cd "$(dirname "$0")/../.." && pwd)"
dest=""
python=/usr/bin/python3
check=""
allrunArgs=""
allrun=Allrun
while [ "$#" -gt 0 ]
do
    case "$1" in
        -root)   root="$(cd "$2" && pwd)"; shift 2 ;;
        -dest)   dest="$2"; shift 2 ;;
        -python) python="$2"; shift 2 ;;
        -args)   allrunArgs="$2"; shift 2 ;;
        -allrun) allrun="$2"; shift 2 ;;
        -check)  check="$(cd "$(dirname "$2")" && pwd)/$(basename "$2")"; shift 2 ;;
        -h | -help | --help) usage 0 ;;
        -*) fail "unknown option '$1' (try -help)" ;;
        *) break ;;
    esac
done
[ "$#" -ge 2 ] || usage 1
tutorial="$1"
shift
source="$root/tutorials/$tutorial"
[ -x "$source/$allrun" ] || fail "no executable $source/$allrun"
dest="${dest:-$root/build/tutorials}"
run="$dest/$tutorial"

# A fresh copy, without results of an earlier run in the source folder
rm -rf "$run"
mkdir -p "$dest"
cp -r "$source" "$run"
if [ -x "$run/Allclean" ]
then
    "$run/Allclean"
fi

echo "Running $run/$allrun $allrunArgs"
# shellcheck disable=SC2086 # the arguments are words
FINES_DIR="$root" "$run/$allrun" $allrunArgs > "$run/log.$allrun" 2>&1 \
    || { cat "$run/log.$allrun"; fail "$tutorial: $allrun failed"; }
cat "$run/log.$allrun"

cd "$run"
for file in "$@"
do
    [ -s "$file" ] || fail "$tutorial: $file is missing or empty"
    case "$file" in
        *.csv)
            awk -F, '
                function finite(s) {
                    return s ~ /^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$/
                }
                NR == 1 { nf = NF; next }
                NF != nf { printf "line %d: %d fields, header has %d\n", NR, NF, nf; bad = 1; exit }
                {
                    for (i = 1; i <= NF; i++)
                        if (!finite($i)) { printf "line %d: \"%s\" is not a finite number\n", NR, $i; bad = 1; exit }
                }
                END { if (!bad && NR < 2) { print "no data rows"; bad = 1 } exit bad }
            ' "$file" || fail "$tutorial: $file is not a CSV of finite numbers"
            ;;
    esac
    echo "ok $file"
done

if [ -n "$check" ]
then
    echo "Checking with $check"
    case "$check" in
        *.py) "$python" "$check" ;;
        *) "$check" ;;
    esac
fi
echo "$tutorial: passed"
#------------------------------------------------------------------------------
