#include "lang/constant.h"

#include <charconv>
#include <cmath>
#include <cstring>

namespace lobe {

static bool same_bits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

bool Constant::operator==(const Constant& o) const {
    if (type != o.type) return false;
    for (int k = 0; k < width(type); ++k)
        if (!same_bits(v[k], o.v[k])) return false;
    return true;
}

bool Constant::is_splat_of(double x) const {
    for (int k = 0; k < width(type); ++k)
        if (!same_bits(v[k], x)) return false;
    return width(type) > 0;
}

std::string format_number(double x, bool as_float_type) {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    char buf[64];
    std::to_chars_result r;
    float f = static_cast<float>(x);
    if (static_cast<double>(f) == x)
        r = std::to_chars(buf, buf + sizeof buf, f);
    else
        r = std::to_chars(buf, buf + sizeof buf, x);
    std::string s(buf, r.ptr);
    if (as_float_type && s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
}

std::string Constant::to_string() const {
    auto comp = [](Type s, double x) {
        if (s == Type::Bool) return std::string(x != 0 ? "true" : "false");
        return format_number(x, s == Type::Float);
    };
    const Type s = scalar_of(type);
    if (s == Type::Error) return "<error>";
    if (width(type) == 1) return comp(s, v[0]);
    std::string out(type_name(type));
    out += "(";
    for (int k = 0; k < width(type); ++k) {
        if (k) out += ", ";
        out += comp(s, v[k]);
    }
    return out + ")";
}

} // namespace lobe
