// The 48x40 image pair of tests/tradeoff/ssim_reference.py, pixel for pixel: values computed in double and
// stored as float, as the script does with numpy.
#pragma once

#include "runtime/image/image_io.h"

#include <algorithm>
#include <cmath>

namespace lobe::tradeoff::test {

constexpr int synth_w = 48, synth_h = 40;

inline float& at(ImageData& img, int x, int y, int c) {
    return img.rgb[size_t((y * img.width + x) * 3 + c)];
}
inline float at(const ImageData& img, int x, int y, int c) {
    return img.rgb[size_t((y * img.width + x) * 3 + c)];
}

// A red ramp past 1 (clamped by SSIM), a green ramp with a 4x4 checker, a blue sine pattern.
inline ImageData synth_reference() {
    ImageData img{synth_w, synth_h, std::vector<float>(size_t(synth_w * synth_h * 3))};
    for (int y = 0; y < synth_h; ++y)
        for (int x = 0; x < synth_w; ++x) {
            at(img, x, y, 0) = float(1.2 * x / 47.0);
            at(img, x, y, 1) = float(y / 39.0 * 0.8 + 0.2 * ((x / 4 + y / 4) % 2));
            at(img, x, y, 2) = float(0.5 + 0.5 * std::sin(0.7 * x) * std::cos(0.5 * y));
        }
    return img;
}

inline ImageData synth_noisy(const ImageData& a) {
    ImageData out = a;
    for (int y = 0; y < synth_h; ++y)
        for (int x = 0; x < synth_w; ++x)
            for (int c = 0; c < 3; ++c)
                at(out, x, y, c) =
                    float(double(at(a, x, y, c)) + 0.08 * std::sin(12.9898 * x + 78.233 * y + 1.3 * c));
    return out;
}

// 3x3 box, edges clamped.
inline ImageData synth_blurred(const ImageData& a) {
    ImageData out = a;
    for (int y = 0; y < synth_h; ++y)
        for (int x = 0; x < synth_w; ++x)
            for (int c = 0; c < 3; ++c) {
                double s = 0;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx)
                        s += double(
                            at(a, std::clamp(x + dx, 0, synth_w - 1), std::clamp(y + dy, 0, synth_h - 1), c));
                at(out, x, y, c) = float(s / 9.0);
            }
    return out;
}

inline ImageData synth_contrast(const ImageData& a) {
    ImageData out = a;
    for (float& v : out.rgb) v = float(0.6 * (double(v) - 0.5) + 0.55);
    return out;
}

} // namespace lobe::tradeoff::test
