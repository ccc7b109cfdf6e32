#!/bin/bash
# Whole-process `lobe render` specialized vs --no-specialize (issue 13, item 4) on bench/fill_sphere.json:
# a 19.3k-triangle sphere filling a 1600x1200 frame, 4 samples per pixel (7.68M samples shaded),
# phong_classic with ks = 0, one directional light, --threads 1. The commands alternate in one
# loop so the VM's noise hits all of them; prints the median CPU time (user + sys of the process) of
# each and the ratio. With a BASELINE binary, its two commands join the same loop (baseline, then
# this build, run after run) and the medians of both builds are printed, with this build's CPU time
# over the baseline's. Not a test: it times things.
#   bench/specialize_whole_process.sh [LOBE (build/lobe)] [RUNS (9)] [BASELINE]
set -eu
LOBE=${1:-build/lobe}
RUNS=${2:-9}
BASELINE=${3:-}
SCENE="$(dirname "$0")/fill_sphere.json"
TMP=$(mktemp -d /tmp/lobe-spec-XXXXXX)
trap 'rm -rf "$TMP"' EXIT
TIMEFORMAT='%U %S'
cpu() { # CPU ms of one run of BINARY render with the extra arguments
    local bin=$1 t
    shift
    t=$({ time "$bin" render "$SCENE" -o "$TMP/o.png" --threads 1 -q "$@" >/dev/null 2>&1; } 2>&1)
    awk -v t="$t" 'BEGIN { split(t, a, " "); printf "%.0f\n", (a[1] + a[2]) * 1000 }'
}
median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
cpu "$LOBE" >/dev/null # warm the page cache
[ -n "$BASELINE" ] && cpu "$BASELINE" >/dev/null
for _ in $(seq "$RUNS"); do
    if [ -n "$BASELINE" ]; then
        cpu "$BASELINE" >>"$TMP/base_spec"
        cpu "$BASELINE" --no-specialize >>"$TMP/base_gen"
    fi
    cpu "$LOBE" >>"$TMP/spec"
    cpu "$LOBE" --no-specialize >>"$TMP/gen"
done
report() { # NAME SPEC_FILE GEN_FILE
    local s g
    s=$(median <"$2")
    g=$(median <"$3")
    echo "  $1: specialized $s ms, --no-specialize $g ms, ratio $(awk -v g="$g" -v s="$s" 'BEGIN { printf "%.2f", g / s }')x (target >= 1.8)"
    echo "    specialized runs: $(tr '\n' ' ' <"$2")"
    echo "    generic runs:     $(tr '\n' ' ' <"$3")"
}
echo "whole-process lobe render bench/fill_sphere.json --threads 1, $RUNS runs each, alternated, median CPU (user+sys):"
report "$LOBE" "$TMP/spec" "$TMP/gen"
if [ -n "$BASELINE" ]; then
    report "$BASELINE" "$TMP/base_spec" "$TMP/base_gen"
    echo "  $LOBE / $BASELINE: specialized $(awk -v a="$(median <"$TMP/spec")" -v b="$(median <"$TMP/base_spec")" 'BEGIN { printf "%.3f", a / b }')x, --no-specialize $(awk -v a="$(median <"$TMP/gen")" -v b="$(median <"$TMP/base_gen")" 'BEGIN { printf "%.3f", a / b }')x"
fi
