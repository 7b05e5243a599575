# Sourced by lbmDem's script tests: freshWork DIR makes DIR anew and goes
# there; check NAME CONDITION evaluates CONDITION and counts it as passed or
# failed; finish prints the counts and returns the status (0: none failed).
freshWork() {
    rm -rf "$1"
    mkdir -p "$1"
    cd "$1" || exit 1
}
failures=0
passes=0
check() { if eval "$2"; then echo "ok: $1"; passes=$((passes + 1)); else echo "FAILED: $1"; failures=$((failures + 1)); fi; }
finish() {
    echo "$passes passed, $failures failed"
    [ "$failures" -eq 0 ]
}
