#include "lang/glsl/literal.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace lobe::glsl {

std::string float_literal(float x) {
    if (!std::isfinite(x)) {
        char buf[48];
        std::snprintf(buf, sizeof buf, "uintBitsToFloat(0x%08Xu)", std::bit_cast<uint32_t>(x));
        return buf;
    }
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, x); // shortest round-trip form
    std::string s(buf, r.ptr);
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
}

std::string int_literal(int32_t x) {
    if (x == std::numeric_limits<int32_t>::min()) return "(-2147483647 - 1)";
    return std::to_string(x);
}

std::string constant_text(const Constant& c) {
    // one component of scalar type `s`
    auto comp = [](Type s, double v) {
        if (s == Type::Bool) return std::string(v != 0 ? "true" : "false");
        if (s == Type::Int) return int_literal(static_cast<int32_t>(v));
        return float_literal(static_cast<float>(v));
    };
    const Type s = scalar_of(c.type);
    const int n = width(c.type);
    if (s == Type::Error || n == 0) return "<error>";
    if (n == 1) return comp(s, c.v[0]);
    std::string out(type_name(c.type));
    bool splat = true;
    for (int k = 1; k < n; ++k) splat = splat && comp(s, c.v[k]) == comp(s, c.v[0]);
    out += "(";
    for (int k = 0; k < (splat ? 1 : n); ++k) out += (k ? ", " : "") + comp(s, c.v[k]);
    return out + ")";
}

} // namespace lobe::glsl
