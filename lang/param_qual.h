// GLSL's parameter qualifiers: `in` (the default: the function gets a copy), `out` (the function's
// final value of the parameter is copied into the argument, an l-value, when it returns) and `inout`
// (both). docs/language.md, "Functions".
#pragma once
#include <cstdint>
#include <string_view>

namespace lobe {

enum class ParamQual : uint8_t { In, Out, InOut };

inline std::string_view param_qual_name(ParamQual q) {
    return q == ParamQual::Out ? "out" : q == ParamQual::InOut ? "inout" : "in";
}
// The caller's argument receives the parameter's final value.
inline bool copies_out(ParamQual q) {
    return q != ParamQual::In;
}

} // namespace lobe
