// One IR function (call-free: after the inline pass) as one GLSL function. Values become temporaries
// `tN`, or are written inline into their single use when that keeps the meaning (a pure value used once
// in the same region, a load with no store to its variable before the use) and the expression stays
// short; variables become zero-initialized locals `l_<name>`; `if` is if/else; `loop max N` is a bounded
// `for` with the latch emitted before each `continue` and at the end of the body; `foreach_light` loops
// over the light uniforms through lobe_sample_light.
#pragma once

#include "lang/glsl/helpers.h"
#include "lang/glsl/names.h"
#include "lang/ir/eval.h"
#include "lang/ir/ir.h"

#include <array>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace lobe::glsl {

// IR the GLSL back end cannot write (a call left, a global the chosen form does not provide).
struct EmitError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct FunctionEnv {
    std::vector<std::string> args;                 // GLSL name of argument k (IR value k + 1)
    std::array<std::string, kGlobalCount> globals; // GLSL expression of each shading global; "" = none
    std::vector<std::string> params;               // uniform name of each material parameter
    std::string light_point;                       // where lights are sampled (P); "" = no light loops
    const NameTable* names = nullptr;              // names taken at file scope
    HelperSet* helpers = nullptr;
    std::function<std::string(Span)> locate; // "file:line" for comments; may be empty
    MathPolicy math = MathPolicy::Exact;     // Fast: op_glsl_fast's built-ins (lang/glsl/helpers.h)
    // "precise " (glsl450, exact policy) or "": the qualifier of every float temporary, local and
    // returned value, so that the driver keeps lobe's order of evaluation (docs/glsl.md, "precise")
    std::string precise;
};

// `signature` followed by the body in braces, indented by 4 spaces per level.
std::string emit_function(const Function& fn, const std::string& signature, const FunctionEnv& env);

// The GLSL spelling of a value type ("float", "vec3", ...).
std::string_view glsl_type(Type t);

} // namespace lobe::glsl
