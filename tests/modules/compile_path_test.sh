# check, ir, params, passes, compile (with validation and SPIR-V), testgen -o, render and plot --sphere to .png
# (written in-process by libpng) work without the modules and never load OpenImageIO, EGL/GL or cairo (LD_DEBUG=libs
# lists every library the loader opens).
. "$(dirname "$0")/common.sh"
mkdir "$TMP/empty"
export LOBE_MODULE_DIR="$TMP/empty"
MAT="$SRC/examples/materials/plastic.lobe"
SCENE="$SRC/examples/scenes/materials.json"
n=0
while read -r args; do
    n=$((n + 1))
    LD_DEBUG=libs LD_DEBUG_OUTPUT="$TMP/ld.$n" "$LOBE" $args >"$TMP/out" 2>"$TMP/err"
    status=$?
    expect_status 0 $status "lobe $args"
    [ $status = 0 ] || cat "$TMP/err"
    if grep -h 'calling init:' "$TMP"/ld.$n.* | grep -E 'OpenImageIO|libEGL|libGL|libOpenGL|libcairo|lobe_image_io|lobe_gl_backend|lobe_plot'; then
        fail "lobe $args loaded the libraries above"
    fi
    grep -q 'calling init:.*libstdc' "$TMP"/ld.$n.* || fail "lobe $args: LD_DEBUG=libs showed no library (check the test)"
done <<LIST
check $SRC/stdlib/blinn_phong.lobe $MAT
ir $MAT -O2
params $MAT
passes
compile $MAT --target glsl450 -o $TMP/lib.glsl
compile $MAT --target glsl450 --emit program --scene $SCENE -o $TMP/prog --spirv $TMP/prog.spv
testgen --seed 3 --count 2 -o $TMP/bundle
render $SRC/tests/golden/specialize/one_directional.json -o $TMP/render.png -q --threads 1
render $SRC/tests/golden/specialize/one_directional.json -o $TMP/aov.png -q --aov nonfinite=$TMP/aov_nonfinite.png
plot $SRC/stdlib/lambert.lobe --sphere --size 32 -o $TMP/sphere.png
LIST
for f in lib.glsl prog.vert prog.frag prog.vert.spv prog.frag.spv bundle/manifest.json render.png aov.png \
    aov_nonfinite.png sphere.png; do
    [ -s "$TMP/$f" ] || fail "lobe wrote no $f"
done
finish
