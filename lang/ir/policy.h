// Arithmetic policies: which scalar type and which elementary functions the op semantics run in.
// One semantics table (ir/op_table.h) is instantiated per policy by the constant folder, the
// reference evaluator and the batched interpreter, so folding = execution holds in each policy;
// lobe's hard-case rules (ir/semantics.h) hold in every policy.
//   exact  float32, fixed evaluation order, no contraction, the C library's functions (<= 1 ulp);
//          bit-reproducible. The default.
//   fast   float32, SLEEF's vectorized approximations of exp exp2 log log2 sin cos tan asin acos
//          atan atan2 pow (ir/fast_math.h gives each bound); everything else as exact.
//   double everything in double precision: the reference.
#pragma once
#include <cstdint>
#include <optional>
#include <string_view>

#include "lang/ir/fast_math.h"
#include "lang/ir/semantics.h"

namespace lobe {

enum class MathPolicy : uint8_t { Exact, Fast, Double };

namespace sem {
template <class T_, class Lib_> struct Policy {
    using T = T_;     // the working scalar type
    using Lib = Lib_; // the elementary functions
};
using ExactPolicy = Policy<float, Libm>;
using FastPolicy = Policy<float, FastLib>;
using DoublePolicy = Policy<double, Libm>;
} // namespace sem

// Calls f(P{}) with the policy type for `m`: the one place a run-time policy becomes a type.
template <class F> decltype(auto) with_policy(MathPolicy m, F&& f) {
    switch (m) {
    case MathPolicy::Fast: return f(sem::FastPolicy{});
    case MathPolicy::Double: return f(sem::DoublePolicy{});
    case MathPolicy::Exact: break;
    }
    return f(sem::ExactPolicy{});
}

inline std::string_view policy_name(MathPolicy m) {
    return m == MathPolicy::Fast ? "fast" : m == MathPolicy::Double ? "double" : "exact";
}
inline std::optional<MathPolicy> policy_from_name(std::string_view s) {
    if (s == "exact") return MathPolicy::Exact;
    if (s == "fast") return MathPolicy::Fast;
    if (s == "double") return MathPolicy::Double;
    return std::nullopt;
}

} // namespace lobe
