# lobe plot on the command line: SVG and PNG files written and well formed (PNG read back by
# OpenImageIO's oiiotool), the CSV's shape, -m, --set and --phi, and errors that exit 1 with
# "lobe: error:" and leave no file.
set -u
LOBE=$1
SRC=$2
TMP=$(mktemp -d /tmp/lobe-plot-XXXXXX)
trap 'rm -rf "$TMP"' EXIT
failures=0
fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}
run() { # run ARGS...: lobe plot ARGS, which must succeed
    "$LOBE" plot "$@" >"$TMP/out" 2>"$TMP/err" || { fail "lobe plot $*: exit $?"; cat "$TMP/err"; }
}
svg_ok() {
    head -c 5 "$1" | grep -q '<?xml' || fail "$1 does not start with <?xml"
    grep -q '<svg' "$1" || fail "$1 has no <svg>"
    tail -c 10 "$1" | grep -q '</svg>' || fail "$1 does not end with </svg>"
}
png_size() { # png_size FILE W H
    [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "$1 is not a PNG"
    oiiotool --info "$1" 2>&1 | grep -Eq ": +$2 x +$3, 3 channel" ||
        fail "$1: oiiotool does not read it as $2 x $3: $(oiiotool --info "$1" 2>&1)"
}
LAMBERT=$SRC/stdlib/lambert.lobe
run "$LAMBERT" --polar 30 -o "$TMP/p.svg" --csv "$TMP/p.csv" --set kd=0.8,0.5,0.2
svg_ok "$TMP/p.svg"
[ "$(wc -l <"$TMP/p.csv")" = 360 ] || fail "polar CSV: $(wc -l <"$TMP/p.csv") lines, expected 360"
head -1 "$TMP/p.csv" | grep -qx 'theta_o_deg,r,g,b' || fail "polar CSV header: $(head -1 "$TMP/p.csv")"
grep -q '^0,0.254647\(9\|8\)' "$TMP/p.csv" || fail "Lambert kd 0.8 at θo = 0 is not 0.8/π: $(grep '^0,' "$TMP/p.csv")"
run "$LAMBERT" --albedo -o "$TMP/a.png" --csv "$TMP/a.csv"
png_size "$TMP/a.png" 720 540
[ "$(wc -l <"$TMP/a.csv")" = 91 ] || fail "albedo CSV: $(wc -l <"$TMP/a.csv") lines, expected 91"
awk -F, 'NR > 1 && ($2 < 0.499999 || $2 > 0.500001) { bad = 1 } END { exit bad }' "$TMP/a.csv" ||
    fail "Lambert's default albedo is not 0.5 everywhere"
grep -q 'warning' "$TMP/err" && fail "Lambert's albedo warned: $(cat "$TMP/err")"
# Without --directions, a narrow lobe under the cosine rule gets more directions, and a warning
# when even 32768 leave the stated error above 0.005 (the plot states it)
run "$SRC/examples/brdf/ward_duer.brdf" --albedo -o "$TMP/w.svg"
grep -q 'warning: .*quadrature error may reach .* with 32768 directions of the cosine rule' "$TMP/err" ||
    fail "no quadrature warning for ward_duer.brdf's albedo: $(cat "$TMP/err")"
run "$SRC/tests/brdf/lambert.brdf" --albedo -o "$TMP/l.svg"
grep -q 'warning' "$TMP/err" && fail "lambert.brdf's albedo warned: $(cat "$TMP/err")"
run "$SRC/stdlib/ggx.lobe" --polar 45 --log --cos -o "$TMP/g.png"
png_size "$TMP/g.png" 720 480 # polar charts are lower
run "$SRC/stdlib/phong.lobe" --sphere -o "$TMP/s.png" --size 64 --light 0 0 1
png_size "$TMP/s.png" 64 64
# the lit sphere's oracle: Lambert ρ = 0.5 under radiance π from the camera is 0.5 at the centre
# (sRGB 188), the background 0.18 (sRGB 118)
run "$LAMBERT" --sphere -o "$TMP/c.png" --size 65 --light 0 0 1
oiiotool --dumpdata "$TMP/c.png" | grep -q "Pixel (32, 32): 188 188 188 " || fail "Lambert sphere centre: $(oiiotool --dumpdata "$TMP/c.png" | grep 'Pixel (32, 32)')"
oiiotool --dumpdata "$TMP/c.png" | grep -q "Pixel (0, 0): 118 118 118 " || fail "sphere background: $(oiiotool --dumpdata "$TMP/c.png" | grep 'Pixel (0, 0)')"
run "$SRC/stdlib/phong.lobe" --sphere -o "$TMP/s.svg" --size 64
svg_ok "$TMP/s.svg"
# the plane of incidence turns with --phi for an anisotropic lobe (and not for an isotropic one)
A=$SRC/stdlib/ggx_anisotropic.lobe
run "$A" --polar 30 -o "$TMP/x.svg" --csv "$TMP/phi0.csv"
run "$A" --polar 30 -o "$TMP/x.svg" --csv "$TMP/phi90.csv" --phi 90
cmp -s "$TMP/phi0.csv" "$TMP/phi90.csv" && fail "--phi 90 changed nothing for ggx_anisotropic"
# -m picks a material of a file with several
cat >"$TMP/two.lobe" <<'LOBE'
material first { param color kd = color(0.2); color brdf(vec3 L, vec3 V, vec3 N) { return kd / PI; } }
material second { param color kd = color(0.6); color brdf(vec3 L, vec3 V, vec3 N) { return kd / PI; } }
LOBE
run "$TMP/two.lobe" -m second --albedo -o "$TMP/two.svg" --csv "$TMP/two.csv"
sed -n 2p "$TMP/two.csv" | grep -q '^0,0.6' || fail "-m second: $(sed -n 2p "$TMP/two.csv")"
rm -f "$TMP"/*.svg "$TMP"/*.png "$TMP"/*.csv
# errors: exit 1, the message, no output file
n=0
while IFS='|' read -r file args message; do
    n=$((n + 1))
    "$LOBE" plot $file $args -o "$TMP/e$n.svg" --csv "$TMP/e$n.csv" >"$TMP/out" 2>"$TMP/err"
    status=$?
    [ $status = 1 ] || fail "lobe plot $file $args: exit $status, expected 1"
    grep -q "lobe: error: .*$message" "$TMP/err" || fail "lobe plot $file $args: expected '$message', got: $(cat "$TMP/err")"
    [ -e "$TMP/e$n.svg" ] || [ -e "$TMP/e$n.csv" ] && fail "lobe plot $file $args left a file"
done <<LIST
$LAMBERT|--polar 90|θ_i must be in \[0, 90)
$LAMBERT|--polar -5|θ_i must be in \[0, 90)
$LAMBERT|--albedo -m nope|no material named 'nope'
$LAMBERT|--albedo --set nope=1|has no parameter 'nope'
$LAMBERT|--albedo --set kd=2,0,0|outside the range
$LAMBERT|--albedo --set kd=red|must be a number
$LAMBERT|--sphere|--sphere writes an image, no numbers
LIST
"$LOBE" plot "$TMP/two.lobe" -m second --sphere -o "$TMP/e.png" 2>"$TMP/err"
[ $? = 1 ] && grep -q "lobe: error: --sphere draws the first material" "$TMP/err" || fail "-m second --sphere: $(cat "$TMP/err")"
[ -e "$TMP/e.png" ] && fail "-m second --sphere: wrote a file"
"$LOBE" plot "$LAMBERT" --albedo --polar 10 -o "$TMP/e.svg" 2>"$TMP/err"
[ $? = 2 ] && grep -q "exactly one of" "$TMP/err" || fail "two modes: $(cat "$TMP/err")"
[ -e "$TMP/e.svg" ] && fail "two modes: wrote a file"
"$LOBE" plot "$LAMBERT" --albedo -o "$TMP/e.pdf" 2>"$TMP/err"
[ $? = 1 ] && grep -q "unknown extension '.pdf'" "$TMP/err" || fail ".pdf: $(cat "$TMP/err")"
[ -e "$TMP/e.pdf" ] && fail ".pdf was written"
"$LOBE" plot "$LAMBERT" --sphere -o "$TMP/e.pdf" 2>"$TMP/err"
[ $? = 1 ] || fail "--sphere .pdf did not fail"
[ -e "$TMP/e.pdf" ] && fail "--sphere .pdf was written"
if [ "$failures" != 0 ]; then
    echo "$failures failure(s)"
    exit 1
fi
echo PASS
