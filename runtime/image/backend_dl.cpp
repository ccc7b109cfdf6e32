// image_backend() of lobe_image_dl: liblobe_image_io.so loaded on first use (the lobe executable,
// which so starts without OpenImageIO's ≈ 260 shared libraries; docs/performance.md, "Start-up").
#include "runtime/image/backend.h"
#include "runtime/modules/loader.h"

#include <string>
#include <utility>

namespace lobe {

namespace {

constexpr const char* kFile = "liblobe_image_io.so";
constexpr const char* kPurpose = "image I/O (OpenImageIO)";

} // namespace

const ImageBackend& image_backend() {
    // loaded once (thread-safe); a failure is remembered, and every later call reports it again
    static const auto loaded = []() -> std::pair<const ImageBackend*, std::string> {
        try {
            return {modules::load_table<ImageBackend>(kFile, "lobe_image_module", kPurpose), ""};
        } catch (const std::exception& e) {
            return {nullptr, e.what()};
        }
    }();
    if (!loaded.first) throw ImageError(loaded.second);
    return *loaded.first;
}

void check_image_backend() {
    try {
        modules::check_present(kFile, kPurpose);
    } catch (const modules::ModuleError& e) {
        throw ImageError(e.what());
    }
}

} // namespace lobe
