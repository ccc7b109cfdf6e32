// The sRGB transfer function (IEC 61966-2-1), exact piecewise form, and its 8-bit quantization.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lobe {

// Linear -> sRGB-encoded, for x in [0, 1]: 12.92 x below 0.0031308, else 1.055 x^(1/2.4) - 0.055.
double srgb_encode(double linear);
// sRGB-encoded -> linear: v / 12.92 up to 0.04045, else ((v + 0.055) / 1.055)^2.4.
double srgb_decode(double encoded);
// Linear float -> 8-bit sRGB: clamp to [0, 1] (NaN -> 0), encode, round half up: floor(255 v + 0.5).
uint8_t linear_to_srgb8(float linear);
// linear_to_srgb8 of each of n values: the bytes of every 8-bit file lobe writes (PNG through
// libpng, JPEG and TIFF through OIIO, which is given these bytes and converts nothing). The same
// bytes as calling linear_to_srgb8 on each value, from tables instead of a pow per value
// (srgb8_table): tests/runtime/image_test.cpp checks it against linear_to_srgb8 on every float.
std::vector<uint8_t> to_srgb8(const float* linear, size_t n);
// The same into out[0..n).
void to_srgb8(const float* linear, size_t n, uint8_t* out) noexcept;
// to_srgb8 of one value.
uint8_t linear_to_srgb8_table(float linear);

} // namespace lobe
