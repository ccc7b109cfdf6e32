#include "runtime/image/image_path.h"

#include "runtime/image/image_io.h"

#include <algorithm>
#include <cctype>
#include <system_error>

namespace lobe {

namespace fs = std::filesystem;

std::string lower_extension(const fs::path& p) {
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return e;
}

Encoding encoding_for(const fs::path& path) {
    std::string e = lower_extension(path);
    if (e == ".png" || e == ".jpg" || e == ".jpeg" || e == ".tif" || e == ".tiff") return Encoding::Srgb8;
    if (e == ".exr" || e == ".hdr") return Encoding::Float;
    throw ImageError(path.string() + ": cannot write: unknown image extension '" + e +
                     "' (expected .png, .jpg, .jpeg, .tif, .tiff, .exr or .hdr)");
}

bool needs_image_module(const fs::path& path) {
    encoding_for(path);
    return lower_extension(path) != ".png";
}

void check_output_path(const fs::path& path) {
    encoding_for(path);
    fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw ImageError(path.string() + ": cannot write: no folder '" + dir.string() + "'");
}

} // namespace lobe
