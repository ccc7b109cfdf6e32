#!/bin/bash
# A million triangles (issue 13, item 3): writes a UV sphere of SEGMENTS x RINGS as an OBJ
# (positions only, so lobe generates the normals: 2 SEGMENTS (RINGS - 1) triangles, 998,000 by
# default, 37.6 MB) and renders it at 1920x1080 on 2 threads, RUNS times; prints each run's
# summary line and the whole process's wall and CPU time. With BASELINE (another lobe binary) the
# two are alternated run by run (the VM is noisy: read the ratios) and the medians printed, with
# the images compared (cmp). Not a test: it times things.
#   bench/big_mesh.sh [LOBE (build/lobe)] [RUNS (3)] [SEGMENTS (1000)] [RINGS (500)] [BASELINE]
set -eu
LOBE=$(realpath "${1:-build/lobe}")
RUNS=${2:-3}
SEGMENTS=${3:-1000}
RINGS=${4:-500}
BASELINE=${5:+$(realpath "$5")}
TMP=$(mktemp -d /tmp/lobe-bigmesh-XXXXXX)
trap 'rm -rf "$TMP"' EXIT
awk -v S="$SEGMENTS" -v R="$RINGS" 'BEGIN {
    pi = atan2(0, -1)
    for (r = 0; r <= R; r++) {
        th = pi * r / R
        for (s = 0; s < S; s++) {
            ph = 2 * pi * s / S
            printf "v %.6f %.6f %.6f\n", sin(th) * cos(ph), cos(th), sin(th) * sin(ph)
        }
    }
    for (r = 0; r < R; r++)
        for (s = 0; s < S; s++) {
            a = r * S + s + 1; b = r * S + (s + 1) % S + 1; c = a + S; d = b + S
            if (r > 0) printf "f %d %d %d\n", a, c, b
            if (r < R - 1) printf "f %d %d %d\n", b, c, d
        }
}' >"$TMP/sphere.obj"
cat >"$TMP/scene.json" <<'JSON'
{ "image": { "width": 1920, "height": 1080 },
  "camera": { "type": "perspective", "eye": [0, 0.5, 3], "target": [0, 0, 0], "fov": 45 },
  "lights": [ { "type": "directional", "direction": [-1, -1, -1], "intensity": 3 } ],
  "materials": { "m": { "shader": "blinn_phong" } },
  "objects": [ { "mesh": "sphere.obj", "material": "m" } ] }
JSON
echo "$(grep -c '^f' "$TMP/sphere.obj") triangles, $(du -m "$TMP/sphere.obj" | cut -f1) MB of OBJ"
cd "$TMP"
# one run: its summary line, then "wall cpu" appended to the file $2
run() {
    /usr/bin/time -o t.txt -f "%e %U %S" "$1" render scene.json -o "$3" --threads 2
    read -r wall user sys <t.txt
    echo "  whole process: wall $wall s, CPU $user s user + $sys s sys"
    awk -v w="$wall" -v u="$user" -v s="$sys" 'BEGIN { printf "%.2f %.2f\n", w, u + s }' >>"$2"
}
median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
for _ in $(seq "$RUNS"); do
    run "$LOBE" lobe.txt o.png
    if [ -n "$BASELINE" ]; then run "$BASELINE" baseline.txt base.png; fi
done
if [ -n "$BASELINE" ]; then
    cmp o.png base.png && echo "images identical (cmp)"
    lw=$(cut -d' ' -f1 lobe.txt | median) lc=$(cut -d' ' -f2 lobe.txt | median)
    bw=$(cut -d' ' -f1 baseline.txt | median) bc=$(cut -d' ' -f2 baseline.txt | median)
    awk -v n="$RUNS" -v lw="$lw" -v lc="$lc" -v bw="$bw" -v bc="$bc" 'BEGIN {
        printf "medians of %d: lobe wall %.2f s, CPU %.2f s; baseline wall %.2f s, CPU %.2f s; ", n, lw, lc, bw, bc
        printf "lobe / baseline: wall %.3f, CPU %.3f\n", lw / bw, lc / bc }'
fi
