// What lobe reports about non-finite and negative radiance, read from a render's stats. The contract
// (issue 10 item 3): RenderStats::numerics, one MaterialNumerics {material, shaded, nan, inf, negative}
// per material key. Written against the member's presence, so the suite builds before and after it lands:
// without it, nothing is reported (nullopt) and every `reported` case fails, as it should.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

namespace lobe::hard_cases {

// Samples (or vertices, faces) reported NaN, Inf or negative, over every material, or only `material`'s
// when it is not empty; nullopt when the stats have no such counts.
template <class Stats>
std::optional<uint64_t> reported_bad_samples(const Stats& stats, const std::string& material) {
    if constexpr (requires { stats.numerics; }) {
        uint64_t n = 0;
        for (const auto& m : stats.numerics)
            if (material.empty() || m.material == material) n += m.nan + m.inf + m.negative;
        return n;
    } else {
        (void)stats;
        (void)material;
        return std::nullopt;
    }
}

} // namespace lobe::hard_cases
