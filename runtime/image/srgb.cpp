#include "runtime/image/srgb.h"

#include <bit>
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

namespace {

// linear_to_srgb8 is a non-decreasing step function of the float's bits on [0, 1] (positive floats
// order like their bit patterns), so it is described exactly by where it steps. first_bits[k] is the
// smallest bit pattern whose byte is >= k (k = 1..255), found by bisection on linear_to_srgb8
// itself, so the table cannot drift from the formula. A value's byte is then the number of steps at
// or below it; start[] gives, for each top-16-bit bucket of the bit pattern, the byte of the
// bucket's first float, so at most a step or two remains to be counted.
struct Srgb8Table {
    static constexpr uint32_t kOneBits = 0x3F800000u; // 1.0f
    static constexpr int kBucketShift = 16;
    uint32_t first_bits[257]; // [0] = 0, [256] = past every float
    uint8_t start[(kOneBits >> kBucketShift) + 1];

    Srgb8Table() {
        first_bits[0] = 0;
        for (int k = 1; k <= 255; ++k) {
            uint32_t lo = first_bits[k - 1], hi = kOneBits; // byte(hi) = 255 >= k
            while (lo < hi) {
                uint32_t mid = lo + (hi - lo) / 2;
                if (linear_to_srgb8(std::bit_cast<float>(mid)) >= k)
                    hi = mid;
                else
                    lo = mid + 1;
            }
            first_bits[k] = lo;
        }
        first_bits[256] = UINT32_MAX;
        for (uint32_t b = 0; b <= (kOneBits >> kBucketShift); ++b)
            start[b] = linear_to_srgb8(std::bit_cast<float>(b << kBucketShift));
    }

    uint8_t operator()(float linear) const {
        if (!(linear > 0.0f)) return 0; // NaN, zero, negative (and -0)
        if (linear >= 1.0f) return 255;
        const uint32_t bits = std::bit_cast<uint32_t>(linear);
        unsigned k = start[bits >> kBucketShift];
        while (bits >= first_bits[k + 1]) ++k;
        return uint8_t(k);
    }
};

const Srgb8Table& srgb8_table() {
    static const Srgb8Table table; // built on first use: about 8k pow calls, well under a millisecond
    return table;
}

} // namespace

uint8_t linear_to_srgb8_table(float linear) {
    return srgb8_table()(linear);
}

void to_srgb8(const float* linear, size_t n, uint8_t* out) noexcept {
    const Srgb8Table& table = srgb8_table();
    for (size_t i = 0; i < n; ++i) out[i] = table(linear[i]);
}

std::vector<uint8_t> to_srgb8(const float* linear, size_t n) {
    std::vector<uint8_t> bytes(n);
    to_srgb8(linear, n, bytes.data());
    return bytes;
}

} // namespace lobe
