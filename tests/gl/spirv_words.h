// Tiny SPIR-V reader for tests: the 32-bit float constants and the opcodes a module contains.
#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace lobe::glsl::test {

constexpr uint32_t kOpExtInst = 12;
constexpr uint32_t kOpTypeFloat = 22;
constexpr uint32_t kOpConstant = 43;

struct SpirvSummary {
    std::vector<uint32_t> float_constants; // bit patterns, in module order
    int ext_inst_count = 0;                // GLSL.std.450 calls left unfolded
};

inline SpirvSummary summarize(std::span<const uint32_t> words) {
    SpirvSummary summary;
    uint32_t float_type = 0;
    for (size_t i = 5; i < words.size();) {
        const uint32_t opcode = words[i] & 0xffffu, count = words[i] >> 16;
        if (count == 0 || i + count > words.size()) break;
        if (opcode == kOpTypeFloat && words[i + 2] == 32) float_type = words[i + 1];
        if (opcode == kOpConstant && words[i + 1] == float_type)
            summary.float_constants.push_back(words[i + 3]);
        if (opcode == kOpExtInst) ++summary.ext_inst_count;
        i += count;
    }
    return summary;
}

inline float bits_to_float(uint32_t bits) {
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

} // namespace lobe::glsl::test
