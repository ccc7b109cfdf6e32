#include "runtime/image/png_write.h"

#include "runtime/image/image_io.h"
#include "runtime/image/srgb.h"
#include "runtime/io/atomic_write.h"

#include <csetjmp>
#include <cstdio>
#include <png.h>
#include <zlib.h>

namespace lobe {

namespace {

// libpng reports errors by calling on_error, which must not return: it records the message and
// longjmps back to encode_png_srgb8's setjmp. Nothing between the two owns a resource: the frames
// skipped are libpng's and on_write's (whose try block has ended), and encode_png_srgb8 creates
// every object it needs before its setjmp.
struct PngError {
    char message[256] = "";
    char warning[256] = ""; // the last warning: libpng often gives the reason there ("Invalid IHDR data"
                            // follows "Image width exceeds user limit in IHDR")
};

void on_error(png_structp png, png_const_charp message) {
    auto* e = static_cast<PngError*>(png_get_error_ptr(png));
    std::snprintf(e->message, sizeof e->message, "%s", message ? message : "libpng error");
    png_longjmp(png, 1);
}

void on_warning(png_structp png, png_const_charp message) {
    auto* e = static_cast<PngError*>(png_get_error_ptr(png));
    std::snprintf(e->warning, sizeof e->warning, "%s", message ? message : "");
}

void on_write(png_structp png, png_bytep data, size_t n) {
    auto* out = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
    bool ok = true;
    try {
        out->insert(out->end(), data, data + n);
    } catch (...) { // bad_alloc must not unwind through libpng's C frames
        ok = false;
    }
    if (!ok) png_error(png, "out of memory");
}

void on_flush(png_structp) {}

// encode_png_srgb8 with row y's bytes given by row(y) when libpng asks for it, top to bottom. row must
// not throw (a longjmp from libpng may skip its caller's frame, nothing else).
template <class Row>
bool encode_rows(int width, int height, Row&& row, std::vector<unsigned char>& out, std::string& error) {
    out.clear();
    // the file's size is not known before, but rarely above the raw bytes: reserving them costs no
    // page until it is written, and saves growing (and copying) the vector a dozen times. Only a
    // saving: where it fails (absurd sizes that libpng refuses below) the vector grows as it must.
    try {
        out.reserve(size_t(width) * size_t(height) * 3 + size_t(height) + 4096);
    } catch (...) {
    }
    PngError e;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &e, on_error, on_warning);
    if (!png) {
        error = "cannot start libpng";
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        error = "cannot start libpng";
        return false;
    }
    // png and info are not assigned after this point, so they hold their values after a longjmp
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        error = e.message;
        if (*e.warning) error += std::string(" (") + e.warning + ")";
        return false;
    }
    png_set_write_fn(png, &out, on_write, on_flush);
    // what OIIO 2.4's PNG writer sets for an 8-bit RGB image tagged oiio:ColorSpace=sRGB, so the
    // files are the same as before (and OIIO reads the same colour space back)
    png_set_compression_level(png, 6);
    png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
    png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_ABSOLUTE);
    png_set_oFFs(png, info, 0, 0, PNG_OFFSET_PIXEL);
    char key[] = "oiio:ColorSpace", value[] = "sRGB";
    png_text text{};
    text.compression = PNG_TEXT_COMPRESSION_NONE;
    text.key = key;
    text.text = value;
    png_set_text(png, info, &text, 1);
    png_write_info(png, info);
    for (int y = 0; y < height; ++y) // what png_write_image does for a non-interlaced image
        png_write_row(png, const_cast<png_bytep>(row(y))); // libpng's API is not const
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return true;
}

} // namespace

bool encode_png_srgb8(int width, int height, const uint8_t* rgb, std::vector<unsigned char>& out,
                      std::string& error) {
    if (width <= 0 || height <= 0 || !rgb) {
        error = "empty image";
        return false;
    }
    auto row = [rgb, width](int y) { return rgb + size_t(y) * size_t(width) * 3; };
    return encode_rows(width, height, row, out, error);
}

void write_png(const std::filesystem::path& path, int width, int height, const float* rgb_linear) {
    if (width <= 0 || height <= 0 || !rgb_linear)
        throw ImageError(path.string() + ": cannot write: empty image");
    // each row converted when libpng takes it, into one reused row: no second image in memory
    const size_t row_values = size_t(width) * 3;
    std::vector<uint8_t> bytes(row_values);
    auto row = [&bytes, rgb_linear, row_values](int y) {
        to_srgb8(rgb_linear + size_t(y) * row_values, row_values, bytes.data());
        return bytes.data();
    };
    std::vector<unsigned char> file;
    std::string error;
    if (!encode_rows(width, height, row, file, error))
        throw ImageError(path.string() + ": cannot write: " + error);
    if (!write_bytes_atomic(path.string(), file, &error)) throw ImageError(error);
}

void write_png_bytes(const std::filesystem::path& path, int width, int height, const uint8_t* srgb) {
    std::vector<unsigned char> file;
    std::string error;
    if (!encode_png_srgb8(width, height, srgb, file, error))
        throw ImageError(path.string() + ": cannot write: " + error);
    if (!write_bytes_atomic(path.string(), file, &error)) throw ImageError(error);
}

} // namespace lobe
