// Box-filter resolve of a k x k supersampled image. Public so that the OpenGL back end, which renders at
// k x the size into a float FBO, can resolve its read-back with exactly the same arithmetic.
#pragma once

#include <cstddef>

namespace lobe::raster {

// One pixel: the k x k RGB samples starting at `top_left` (the sample nearest the image's top-left corner),
// with `row_step` floats from one sample row to the next one below it (negative for bottom-up storage).
// Sums row by row (top first), left to right, in float, then multiplies by 1/(k*k) (exact for k = 1, 2, 4).
// The order is part of the convention: lobe::gl::resolve_rgba does the same arithmetic.
inline void resolve_pixel(const float* top_left, std::ptrdiff_t row_step, int k, float* out) {
    float s[3] = {0.0f, 0.0f, 0.0f};
    for (int r = 0; r < k; ++r) {
        const float* row = top_left + r * row_step;
        for (int c = 0; c < 3 * k; c += 3) s[0] += row[c], s[1] += row[c + 1], s[2] += row[c + 2];
    }
    const float scale = 1.0f / float(k * k);
    out[0] = s[0] * scale, out[1] = s[1] * scale, out[2] = s[2] * scale;
}

// Whole image: `samples` holds (width*k) x (height*k) RGB floats, rows top to bottom if `top_down`, else
// bottom to top (as glReadPixels returns them); `out` gets width x height RGB pixels, rows top to bottom.
void resolve_box(const float* samples, int width, int height, int k, bool top_down, float* out);

} // namespace lobe::raster
