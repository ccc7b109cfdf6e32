// image_io.h, compare.h and text.h over image_backend() (backend.h): the checks that need no image
// library, then the call, its message rethrown as ImageError; .png files are written by libpng
// here instead (png_write.h). Compiled into both lobe_image and
// lobe_image_dl, beside their image_backend().
#include "runtime/image/backend.h"
#include "runtime/image/image_path.h"
#include "runtime/image/png_write.h"

#include <sstream>

namespace lobe {

namespace fs = std::filesystem;

void write_image(const fs::path& path, int width, int height, const float* rgb_linear) {
    encoding_for(path);
    if (width <= 0 || height <= 0 || !rgb_linear)
        throw ImageError(path.string() + ": cannot write: empty image");
    // PNG in-process (libpng), so that the commonest output never loads the image module
    if (!needs_image_module(path)) return write_png(path, width, height, rgb_linear);
    std::string error;
    if (!image_backend().write(path.string(), width, height, rgb_linear, error)) throw ImageError(error);
}

void write_png_srgb8(const fs::path& path, int width, int height, const uint8_t* srgb) {
    encoding_for(path);
    if (needs_image_module(path)) throw ImageError(path.string() + ": cannot write: not a .png file");
    if (width <= 0 || height <= 0 || !srgb) throw ImageError(path.string() + ": cannot write: empty image");
    write_png_bytes(path, width, height, srgb);
}

void write_image(const fs::path& path, const ImageData& image) {
    if (image.rgb.size() != size_t(image.width) * size_t(image.height) * 3)
        throw ImageError(path.string() + ": cannot write: pixel count does not match the size");
    write_image(path, image.width, image.height, image.rgb.data());
}

ImageData read_image(const fs::path& path) {
    ImageData img;
    std::string error;
    if (!image_backend().read(path.string(), img, error)) throw ImageError(error);
    return img;
}

CompareResult compare_images(const ImageData& a, const ImageData& b, const CompareThresholds& t) {
    CompareResult r;
    std::string error;
    if (!image_backend().compare(a, b, t, r, error)) throw ImageError(error);
    return r;
}

CompareResult compare_image_files(const fs::path& a, const fs::path& b, const CompareThresholds& t) {
    CompareResult r;
    std::string error;
    if (!image_backend().compare_files(a.string(), b.string(), t, r, error)) throw ImageError(error);
    return r;
}

bool draw_text(int width, int height, float* rgb, const std::vector<TextLabel>& labels,
               const std::string& font, const float colour[3]) {
    std::string error;
    if (image_backend().draw_text(width, height, rgb, labels, font, colour, error)) return true;
    if (!error.empty()) throw ImageError(error);
    return false;
}

std::string CompareResult::summary() const {
    std::ostringstream s;
    if (size_mismatch) return "FAIL: image sizes differ";
    s << (pass ? "PASS" : "FAIL") << ": max error " << max_error << " at (" << max_x << ", " << max_y
      << ") channel " << max_channel << ", mean " << mean_error << ", " << fail_count << " of " << pixels
      << " pixels over threshold";
    return s.str();
}

} // namespace lobe
