// A compile-time value of any lobe type. Components are stored as double so that the same
// constant serves a float interpreter and a double-precision reference mode; the folder rounds
// each result to the module's working precision (float by default).
#pragma once
#include <array>
#include <string>

#include "lang/types.h"

namespace lobe {

struct Constant {
    Type type = Type::Error;
    std::array<double, 4> v{}; // bool: 0/1, int: exact integer value, float/vecN: components

    static Constant f(double x) { return {Type::Float, {x, 0, 0, 0}}; }
    static Constant i(long long x) { return {Type::Int, {static_cast<double>(x), 0, 0, 0}}; }
    static Constant b(bool x) { return {Type::Bool, {x ? 1.0 : 0.0, 0, 0, 0}}; }
    static Constant splat(Type t, double x) {
        Constant c{t, {}};
        for (int k = 0; k < width(t); ++k) c.v[k] = x;
        return c;
    }
    static Constant zero(Type t) { return splat(t, 0.0); }
    bool operator==(const Constant& o) const; // bitwise on the used components (so -0 != +0, NaN == NaN)
    bool is_splat_of(double x) const;         // every component == x (bitwise)
    std::string to_string() const;            // `1.5`, `vec3(0.5, 0.5, 0.5)`, `true`, `3`
};

// Shortest text that reads back to the same float (or double when not representable as float).
std::string format_number(double x, bool as_float_type);

} // namespace lobe
