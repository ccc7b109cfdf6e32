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
    switch (c.type) {
    case Type::Bool: return c.v[0] != 0 ? "true" : "false";
    case Type::Int: return int_literal(static_cast<int32_t>(c.v[0]));
    case Type::Float: return float_literal(static_cast<float>(c.v[0]));
    case Type::Vec2:
    case Type::Vec3:
    case Type::Vec4: {
        std::string s(type_name(c.type));
        const int n = width(c.type);
        bool splat = true;
        for (int k = 1; k < n; ++k)
            splat = splat && std::bit_cast<uint32_t>(static_cast<float>(c.v[k])) ==
                                 std::bit_cast<uint32_t>(static_cast<float>(c.v[0]));
        s += "(";
        for (int k = 0; k < (splat ? 1 : n); ++k)
            s += (k ? ", " : "") + float_literal(static_cast<float>(c.v[k]));
        return s + ")";
    }
    default: return "<error>";
    }
}

} // namespace lobe::glsl
