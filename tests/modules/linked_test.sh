# The lobe executable links neither OpenImageIO, EGL/GL nor cairo: they come with the modules beside it.
. "$(dirname "$0")/common.sh"
needed=$(readelf -d "$LOBE" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
[ -n "$needed" ] || fail "readelf found no NEEDED entries in $LOBE"
for lib in $needed; do
    case "$lib" in
    *OpenImageIO* | libEGL* | libGL* | libOpenGL* | libopencv* | libav* | libcairo*) fail "$LOBE links $lib" ;;
    esac
done
dir=$(dirname "$LOBE")
for m in liblobe_image_io.so liblobe_gl_backend.so liblobe_plot.so; do
    [ -f "$dir/$m" ] || fail "no $m beside $LOBE"
done
readelf -d "$dir/liblobe_image_io.so" | grep -q 'NEEDED.*OpenImageIO' || fail "liblobe_image_io.so does not link OpenImageIO"
readelf -d "$dir/liblobe_gl_backend.so" | grep -q 'NEEDED.*libEGL' || fail "liblobe_gl_backend.so does not link libEGL"
readelf -d "$dir/liblobe_plot.so" | grep -q 'NEEDED.*libcairo' || fail "liblobe_plot.so does not link libcairo"
# one exported entry point each (the rest is hidden, so nothing binds to the executable's copies)
for m in "liblobe_image_io.so lobe_image_module" "liblobe_gl_backend.so lobe_gl_module" "liblobe_plot.so lobe_plot_module"; do
    set -- $m
    exported=$(nm -D --defined-only "$dir/$1" | awk '$2 == "T" { print $3 }')
    [ "$exported" = "$2" ] || fail "$1 exports [$exported], expected [$2]"
done
finish
