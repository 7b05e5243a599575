#!/bin/bash
# Runs a study script (benchmarks/<study>/run) in its -quick form into OUT,
# then checkStudy.py on what it wrote. Usage: runStudy.sh SOURCE_DIR STUDY OUT
set -eo pipefail
source_dir="$1" study="$2" out="$3"
. "$source_dir/etc/bashrc"
rm -rf "$out"
mkdir -p "$out"
case "$study" in
    speedAccuracy) "$source_dir/benchmarks/speedAccuracy/run" -quick -work "$out/work" -results "$out/results" ;;
    stabilityMap)  "$source_dir/benchmarks/stabilityMap/run" -quick -work "$out/work" -output "$out/results" ;;
    *) echo "runStudy.sh: unknown study '$study'" 1>&2; exit 1 ;;
esac
/usr/bin/python3 "$(dirname "$0")/checkStudy.py" "$study" "$out/results"
