#!/bin/bash
# Whole-process `lobe render` specialized vs --no-specialize (issue 13, item 4) on bench/fill_sphere.json:
# a 19.3k-triangle sphere filling a 1600x1200 frame, 4 samples per pixel (7.68M samples shaded),
# phong_classic with ks = 0, one directional light, --threads 1. The two commands alternate in one
# loop so the VM's noise hits both; prints the median CPU time (user + sys of the process) of each
# and the ratio. Not a test: it times things.
#   bench/specialize_whole_process.sh [LOBE (build/lobe)] [RUNS (9)]
set -eu
LOBE=${1:-build/lobe}
RUNS=${2:-9}
SCENE="$(dirname "$0")/fill_sphere.json"
TMP=$(mktemp -d /tmp/lobe-spec-XXXXXX)
trap 'rm -rf "$TMP"' EXIT
TIMEFORMAT='%U %S'
cpu() { # CPU ms of one run of lobe render with the extra arguments
    local t
    t=$({ time "$LOBE" render "$SCENE" -o "$TMP/o.png" --threads 1 -q "$@" >/dev/null 2>&1; } 2>&1)
    awk -v t="$t" 'BEGIN { split(t, a, " "); printf "%.0f\n", (a[1] + a[2]) * 1000 }'
}
median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
cpu >/dev/null # warm the page cache
for _ in $(seq "$RUNS"); do
    cpu >>"$TMP/spec"
    cpu --no-specialize >>"$TMP/gen"
done
s=$(median <"$TMP/spec")
g=$(median <"$TMP/gen")
echo "whole-process lobe render bench/fill_sphere.json --threads 1, $RUNS runs each, alternated, median CPU (user+sys):"
echo "  specialized $s ms, --no-specialize $g ms, ratio $(awk -v g="$g" -v s="$s" 'BEGIN { printf "%.2f", g / s }')x (target >= 1.8)"
echo "  specialized runs: $(tr '\n' ' ' <"$TMP/spec")"
echo "  generic runs:     $(tr '\n' ' ' <"$TMP/gen")"
