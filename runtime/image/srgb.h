// The sRGB transfer function (IEC 61966-2-1), exact piecewise form, and its 8-bit quantization.
#pragma once

#include <cstdint>

namespace lobe {

// Linear -> sRGB-encoded, for x in [0, 1]: 12.92 x below 0.0031308, else 1.055 x^(1/2.4) - 0.055.
double srgb_encode(double linear);
// sRGB-encoded -> linear: v / 12.92 up to 0.04045, else ((v + 0.055) / 1.055)^2.4.
double srgb_decode(double encoded);
// Linear float -> 8-bit sRGB: clamp to [0, 1] (NaN -> 0), encode, round half up: floor(255 v + 0.5).
uint8_t linear_to_srgb8(float linear);

} // namespace lobe
