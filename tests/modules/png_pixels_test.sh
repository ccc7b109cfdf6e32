# `lobe render -o X.png` (libpng, in-process, no module) stores the same 8-bit values as the formats
# OIIO writes from the same bytes (.tif here, through the module) and as OIIO's own PNG encoding of
# them (oiiotool): compared exactly with idiff (-fail 0: any difference fails). Small example scenes,
# CPU and GL back ends.
. "$(dirname "$0")/common.sh"
# no image module where the .png is rendered (the GL module, for --backend gl)
mkdir "$TMP/gl_only"
cp "$(dirname "$LOBE")/liblobe_gl_backend.so" "$TMP/gl_only/"
n=0
for args in "$SRC/tests/golden/specialize/one_directional.json" \
    "$SRC/examples/scenes/three_lights.json --width 96 --height 64" \
    "$SRC/examples/scenes/materials.json --width 80 --height 40 --samples 4" \
    "$SRC/examples/scenes/glossy_sky.json --width 64 --height 48 --backend gl"; do
    n=$((n + 1))
    LOBE_MODULE_DIR="$TMP/gl_only" "$LOBE" render $args -o "$TMP/$n.png" -q || fail "render $args -o $n.png"
    "$LOBE" render $args -o "$TMP/$n.tif" -q || fail "render $args -o $n.tif"
    oiiotool "$TMP/$n.tif" -o "$TMP/$n.oiio.png" || fail "oiiotool $n.tif -o $n.oiio.png"
    for ref in "$n.tif" "$n.oiio.png"; do
        idiff -fail 0 -failpercent 0 -warn 0 "$TMP/$n.png" "$TMP/$ref" >"$TMP/idiff" 2>&1 ||
            fail "render $args: $n.png and $ref differ: $(tail -5 "$TMP/idiff")"
    done
done
finish
