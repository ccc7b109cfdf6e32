#include "runtime/raster/sample_resolve.h"

namespace lobe::raster {

void resolve_box(const float* samples, int width, int height, int k, bool top_down, float* out) {
    std::ptrdiff_t row = std::ptrdiff_t(3) * width * k;
    std::ptrdiff_t rows = std::ptrdiff_t(height) * k;
    for (int y = 0; y < height; ++y) {
        // Sample row index (in storage order) of the top sample row of pixel row y.
        std::ptrdiff_t top = top_down ? std::ptrdiff_t(y) * k : rows - 1 - std::ptrdiff_t(y) * k;
        for (int x = 0; x < width; ++x)
            resolve_pixel(samples + top * row + std::ptrdiff_t(3) * x * k, top_down ? row : -row, k,
                          out + 3 * (std::ptrdiff_t(y) * width + x));
    }
}

} // namespace lobe::raster
