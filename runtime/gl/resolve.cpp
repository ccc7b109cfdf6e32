#include "runtime/gl/resolve.h"

#include <cstddef>

namespace lobe::gl {

std::vector<float> resolve_rgba(std::span<const float> rgba, int width, int height, int k) {
    const size_t w = size_t(width), h = size_t(height), kk = size_t(k);
    const size_t high_w = w * kk, high_h = h * kk;
    std::vector<float> rgb(w * h * 3);
    if (rgba.size() < high_w * high_h * 4) return {};
    if (kk == 1) { // the common case: flip and drop alpha
        for (size_t y = 0; y < h; ++y) {
            const float* src = &rgba[(h - 1 - y) * w * 4];
            float* dst = &rgb[y * w * 3];
            for (size_t x = 0; x < w; ++x) {
                dst[x * 3 + 0] = src[x * 4 + 0];
                dst[x * 3 + 1] = src[x * 4 + 1];
                dst[x * 3 + 2] = src[x * 4 + 2];
            }
        }
        return rgb;
    }
    const float scale = 1.0f / float(k * k);
    for (size_t y = 0; y < h; ++y)
        for (size_t x = 0; x < w; ++x)
            for (size_t c = 0; c < 3; ++c) {
                float sum = 0.0f;
                for (size_t sy = 0; sy < kk; ++sy) {
                    // Top-down sample row y·k + sy is GL row high_h - 1 - (y·k + sy).
                    const size_t gl_row = high_h - 1 - (y * kk + sy);
                    for (size_t sx = 0; sx < kk; ++sx) sum += rgba[(gl_row * high_w + x * kk + sx) * 4 + c];
                }
                rgb[(y * w + x) * 3 + c] = sum * scale;
            }
    return rgb;
}

} // namespace lobe::gl
