// image_backend() of lobe_image: OpenImageIO linked in (the tests; liblobe_image_io.so).
#include "runtime/image/backend.h"
#include "runtime/image/oiio.h"

#include <new>

namespace lobe {

namespace {

// Runs f, turning what it throws into `error` (nothing may unwind out of a module's table).
template <class F> bool guard(std::string& error, F&& f) {
    try {
        f();
        return true;
    } catch (const std::exception& e) {
        error = e.what();
    } catch (...) {
        error = "unknown error in the image library";
    }
    return false;
}

bool write(const std::string& path, int width, int height, const float* rgb, std::string& error) {
    return guard(error, [&] { oiio::write_image(path, width, height, rgb); });
}
bool read(const std::string& path, ImageData& out, std::string& error) {
    return guard(error, [&] { out = oiio::read_image(path); });
}
bool compare(const ImageData& a, const ImageData& b, const CompareThresholds& t, CompareResult& out,
             std::string& error) {
    return guard(error, [&] { out = oiio::compare_images(a, b, t); });
}
bool compare_files(const std::string& a, const std::string& b, const CompareThresholds& t, CompareResult& out,
                   std::string& error) {
    return guard(error, [&] { out = oiio::compare_image_files(a, b, t); });
}
bool draw_text(int width, int height, float* rgb, const std::vector<TextLabel>& labels,
               const std::string& font, const float* colour, std::string& error) {
    bool drawn = false;
    return guard(error, [&] { drawn = oiio::draw_text(width, height, rgb, labels, font, colour); }) && drawn;
}

const ImageBackend kBackend = [] {
    ImageBackend b;
    b.write = write;
    b.read = read;
    b.compare = compare;
    b.compare_files = compare_files;
    b.draw_text = draw_text;
    return b;
}();

} // namespace

const ImageBackend& image_backend() {
    return kBackend;
}

void check_image_backend() {}

} // namespace lobe
