// The numerics analysis of `lobe check --numerics` (docs/numerics.md): an abstract interpretation of
// a call-free module (inline first) over the interval domain of lang/analysis/range.h. Inputs come
// from the assumptions below; `if` conditions refine the values they test, loops with a small trip
// bound are run trip by trip (larger ones to a fixed point with widening), a light loop runs for one
// abstract light. Every value's result is the join over all the times it is computed, and each
// value records where its possible infinity, NaN or negativity came from (its origin op).
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "lang/analysis/range.h"
#include "lang/ir/ir.h"

namespace lobe {

// What the analysis may assume about the inputs (the renderer's guarantees, docs/numerics.md).
struct NumericsAssumptions {
    // brdf form: the entry's arguments (L, V, N) are unit vectors, V and N the shading globals; the
    // sign of the computed dot(N, L): the renderer multiplies the brdf by max(N·L, 0).
    enum class NdotL { Any, NonNegative, Negative };
    NdotL n_dot_l = NdotL::Any;
    bool n_dot_v = false;   // dot(N, V) >= 0: N turned toward the viewer
    double light_max = 1e4; // light colour, ambient and environment: every component in [0, light_max]
    // Per module parameter: the values it may take instead of its declared range (the report's search
    // for the inputs that cause a problem); unset: the declared range, or the whole type range.
    std::vector<std::optional<range::Itv>> params;
    // The shaded point P, per component (a scene's bounding box); unset: any finite position.
    std::optional<std::array<range::Itv, 3>> position;
    int unroll_limit = 256; // loops with at most this many trips are analysed trip by trip
};

// Where a value's possible infinity, NaN or negativity first arose: the op whose operands could
// not be infinite (NaN, negative) while its result can, or the input that can be.
struct Origins {
    const Inst* inf = nullptr;
    const Inst* nan = nullptr;
    const Inst* neg = nullptr;
};

struct NumericsResult {
    bool analysed = false; // false: the module has calls or no entry (inline first)
    range::AbsVal output;  // the entry's return value
    Origins output_origins;
    std::vector<range::AbsVal> values; // per value of the entry: the join over all its computations
    std::vector<int> unranged_params;  // parameters read that declare no range (whole type range)
};

NumericsResult analyze_numerics(const Module& m, const NumericsAssumptions& a);

// The abstract value of parameter `p` under the assumptions (declared range, override, or type range).
range::AbsVal param_value(const range::Math& math, const IrParam& p, const std::optional<range::Itv>& over);

} // namespace lobe
