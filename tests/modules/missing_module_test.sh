# A command that needs a missing module says which, exits non-zero and writes nothing.
. "$(dirname "$0")/common.sh"
SCENE="$SRC/tests/golden/specialize/one_directional.json"
mkdir "$TMP/empty" "$TMP/image_only"
cp "$(dirname "$LOBE")/liblobe_image_io.so" "$TMP/image_only/"
# expect_error WHAT DIR MODULE_FILE OUTPUT -- ARGS...: run lobe with LOBE_MODULE_DIR=DIR
expect_error() {
    what=$1 dir=$2 module=$3 out=$4
    shift 5
    LOBE_MODULE_DIR="$dir" "$LOBE" "$@" >"$TMP/stdout" 2>"$TMP/stderr"
    status=$?
    [ $status != 0 ] || fail "$what: exit status 0 without $module"
    grep -q "^lobe: error: cannot load the .* module $dir/$module: no such file" "$TMP/stderr" ||
        fail "$what: no error naming $dir/$module; stderr: $(cat "$TMP/stderr")"
    [ ! -e "$out" ] || fail "$what: wrote $out"
    [ -d "$(dirname "$out")" ] && ls -A "$(dirname "$out")" | grep -q '\.tmp-' && fail "$what: left a temporary file"
}
# .png is written by lobe itself (libpng); every other format needs the image module, checked before
# the render
for ext in exr hdr tif jpg; do
    expect_error "render -o a.$ext" "$TMP/empty" liblobe_image_io.so "$TMP/a.$ext" -- render "$SCENE" -o "$TMP/a.$ext"
done
expect_error "render --aov nonfinite=x.exr" "$TMP/empty" liblobe_image_io.so "$TMP/x.exr" -- \
    render "$SCENE" -o "$TMP/x.png" --aov "nonfinite=$TMP/x.exr"
[ ! -e "$TMP/x.png" ] || fail "render --aov nonfinite=x.exr: wrote x.png"
LOBE_MODULE_DIR="$TMP/empty" "$LOBE" render "$SCENE" -o "$TMP/a.png" -q || fail "render to .png without the modules"
[ -s "$TMP/a.png" ] || fail "render to .png without the modules wrote no a.png"
# --backend gl needs the GL module (and the image module for formats other than .png)
expect_error "render --backend gl" "$TMP/empty" liblobe_gl_backend.so "$TMP/b.png" -- render "$SCENE" -o "$TMP/b.png" --backend gl
expect_error "render --backend gl -o b.exr" "$TMP/empty" liblobe_image_io.so "$TMP/b.exr" -- \
    render "$SCENE" -o "$TMP/b.exr" --backend gl
expect_error "render --backend gl" "$TMP/image_only" liblobe_gl_backend.so "$TMP/b.png" -- \
    render "$SCENE" -o "$TMP/b.png" --backend gl
"$LOBE" testgen --seed 3 --count 2 -o "$TMP/bundle" || fail "testgen -o"
expect_error "testgen --check" "$TMP/empty" liblobe_gl_backend.so "$TMP/none" -- testgen --check "$TMP/bundle"
expect_error "tradeoff" "$TMP/empty" liblobe_image_io.so "$TMP/t/tradeoff.png" -- \
    tradeoff "$SCENE" -o "$TMP/t" --knob spp=1 --runs 1
# lobe plot draws with the plot module (cairo), checked before the material is even loaded; the lit
# sphere to .png needs neither module
expect_error "plot --albedo" "$TMP/empty" liblobe_plot.so "$TMP/p.svg" -- plot "$SRC/stdlib/lambert.lobe" --albedo -o "$TMP/p.svg"
expect_error "plot --polar" "$TMP/empty" liblobe_plot.so "$TMP/p.png" -- plot "$SRC/stdlib/lambert.lobe" --polar 10 -o "$TMP/p.png"
LOBE_MODULE_DIR="$TMP/empty" "$LOBE" plot "$SRC/stdlib/lambert.lobe" --sphere --size 32 -o "$TMP/sphere.png" ||
    fail "plot --sphere to .png without the modules"
# a module file that is not a shared library: the loader's reason, after the render, and no image
# (a .png does not touch it)
mkdir "$TMP/junk"
echo junk >"$TMP/junk/liblobe_image_io.so"
LOBE_MODULE_DIR="$TMP/junk" "$LOBE" render "$SCENE" -o "$TMP/j.exr" 2>"$TMP/stderr"
status=$?
[ $status != 0 ] || fail "junk module: exit status 0"
grep -q "^lobe: error: cannot load the image I/O (OpenImageIO) module $TMP/junk/liblobe_image_io.so: .*file too short" "$TMP/stderr" ||
    fail "junk module: $(cat "$TMP/stderr")"
[ ! -e "$TMP/j.exr" ] || fail "junk module: wrote j.exr"
LOBE_MODULE_DIR="$TMP/junk" "$LOBE" render "$SCENE" -o "$TMP/j.png" -q || fail "junk module: render to .png failed"
# the executable copied alone into a folder: the modules are looked for beside it
mkdir "$TMP/alone"
cp "$LOBE" "$TMP/alone/lobe"
"$TMP/alone/lobe" render "$SCENE" -o "$TMP/c.exr" 2>"$TMP/stderr"
status=$?
[ $status != 0 ] || fail "lone executable: exit status 0"
grep -q "^lobe: error: cannot load the image I/O (OpenImageIO) module $TMP/alone/liblobe_image_io.so" "$TMP/stderr" ||
    fail "lone executable: $(cat "$TMP/stderr")"
[ ! -e "$TMP/c.exr" ] || fail "lone executable wrote c.exr"
"$TMP/alone/lobe" check "$SRC/stdlib/blinn_phong.lobe" || fail "lone executable: check failed"
"$TMP/alone/lobe" render "$SCENE" -o "$TMP/c.png" -q || fail "lone executable: render to .png failed"
# with the modules: the same commands work
"$LOBE" render "$SCENE" -o "$TMP/d.exr" -q || fail "render with the module"
[ -s "$TMP/d.exr" ] || fail "render with the module wrote no d.exr"
finish
