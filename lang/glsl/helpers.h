// How each IR op is written in GLSL, and the `lobe_*` helper functions that reproduce lobe's defined hard
// cases (lang/ir/semantics.h) where GLSL leaves results undefined or drivers disagree. Both tables live in
// helpers.cpp, one entry per op in the order of lang/ir/ops.def, so that the op table stays the one list.
// A helper is emitted only when the shader uses it, with its dependencies first; componentwise helpers
// get genType overloads (vec2..vec4) that apply the scalar helper per component.
#pragma once

#include "lang/ir/ops.h"
#include "lang/types.h"

#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lobe::glsl {

enum class OpForm : uint8_t {
    Special, // written by the emitter (constants, variables, shuffles, conversions, control flow)
    Prefix,  // `OP a`
    Infix,   // `a OP b`
    Call,    // `NAME(a, ...)`: a GLSL built-in that is exact enough, or a lobe_* helper
    Scale,   // `a * K` with K = `factor` rounded to float (radians, degrees)
};

struct OpGlsl {
    Op op;
    OpForm form;
    std::string_view text;     // operator or function name for float-based (and bool) operands
    std::string_view int_text; // for int operands; empty = the op has no int form or uses `text`
    double factor = 0.0;       // Scale
};

const OpGlsl& op_glsl(Op op);
// Under the fast policy, the GLSL built-in that replaces an op's helper where the helper only fixes
// the order of evaluation (dot, length, distance, cross, mix, reflect, faceforward): the driver may then
// reassociate and contract, within GLSL's own precision rules. Empty for every op whose helper defines a hard
// case (division, normalize(0), pow, log, sqrt, min/max,
// ...): those hold in every policy.
std::string_view op_glsl_fast(Op op);
// The GLSL built-in that computes an op per component on vector operands where its scalar form is an
// operator (lessThan for lt, not for not, ...); empty for the other ops.
std::string_view op_glsl_vector(Op op);
// Whether `name` (a helper or a GLSL built-in) has an overload for operands of type t; where not (an int
// helper on ivecN, a scalar-only helper on vecN), the emitter applies the scalar one per component.
bool helper_has_overload(std::string_view name, Type t);

// Every helper's name, and the other fixed names the helpers declare (a struct): reserved in every shader.
const std::vector<std::string_view>& helper_names();
bool is_helper(std::string_view name);

// The helpers one shader uses.
class HelperSet {
  public:
    // Records helper `name` used at width `width` (1 = float or int, 2..4 = vecN); a GLSL built-in name is
    // ignored. Dependencies are added when the definitions are written.
    void use(std::string_view name, int width = 1);
    bool used(std::string_view name) const;
    // The definitions, each dependency before its users, in a fixed order; empty when none is used.
    std::string definitions() const;

  private:
    std::set<std::pair<int, int>> used_; // (index in the helper table, width)
};

} // namespace lobe::glsl
