// Shared by the metrics: both images the same size, each buffer matching its size.
#pragma once

#include "runtime/image/image_io.h"

#include <string>

namespace lobe::tradeoff::detail {

inline void check_same_size(const ImageData& a, const ImageData& b, const char* what) {
    for (const ImageData* img : {&a, &b})
        if (img->width < 0 || img->height < 0 ||
            img->rgb.size() != size_t(img->width) * size_t(img->height) * 3)
            throw ImageError(std::string(what) + ": pixel count does not match the size");
    if (a.width != b.width || a.height != b.height)
        throw ImageError(std::string(what) + ": image sizes differ (" + std::to_string(a.width) + "x" +
                         std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                         std::to_string(b.height) + ")");
}

} // namespace lobe::tradeoff::detail
