#include "runtime/image/srgb.h"

#include <cmath>

namespace lobe {

double srgb_encode(double x) {
    return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}

double srgb_decode(double v) {
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

uint8_t linear_to_srgb8(float linear) {
    double x = linear > 0.0f ? (linear < 1.0f ? double(linear) : 1.0) : 0.0; // NaN fails both tests -> 0
    double v = srgb_encode(x);
    return uint8_t(std::floor(v * 255.0 + 0.5));
}

std::vector<uint8_t> to_srgb8(const float* linear, size_t n) {
    std::vector<uint8_t> bytes(n);
    for (size_t i = 0; i < n; ++i) bytes[i] = linear_to_srgb8(linear[i]);
    return bytes;
}

} // namespace lobe
