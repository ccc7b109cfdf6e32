// Expressions over three scalars $a, $b, $c that reach lobe's defined hard cases, and the
// special values to feed them. Shared by the folder test and the interpreter test.
#pragma once
#include <string>
#include <vector>

namespace lobe::test {

inline const std::vector<std::string>& hard_case_expressions() {
    static const std::vector<std::string> exprs = {"$a + $b",
                                                   "$a - $b",
                                                   "$a * $b",
                                                   "$a / $b",
                                                   "pow($a, $b)",
                                                   "mod($a, $b)",
                                                   "min($a, $b)",
                                                   "max($a, $b)",
                                                   "clamp($a, $b, $c)",
                                                   "mix($a, $b, $c)",
                                                   "step($a, $b)",
                                                   "smoothstep($a, $b, $c)",
                                                   "atan($a, $b)",
                                                   "sqrt($a)",
                                                   "inversesqrt($a)",
                                                   "log($a)",
                                                   "log2($a)",
                                                   "exp($a)",
                                                   "exp2($a)",
                                                   "sin($a)",
                                                   "cos($a)",
                                                   "tan($a)",
                                                   "asin($a)",
                                                   "acos($a)",
                                                   "atan($a)",
                                                   "abs($a)",
                                                   "sign($a)",
                                                   "floor($a)",
                                                   "ceil($a)",
                                                   "fract($a)",
                                                   "radians($a)",
                                                   "degrees($a)",
                                                   "normalize(vec3($a, $b, $c)).x",
                                                   "normalize(vec3($a, $b, $c)).z",
                                                   "length(vec3($a, $b, $c))",
                                                   "distance(vec2($a, $b), vec2($c))",
                                                   "dot(vec3($a, $b, $c), vec3($c, $a, $b))",
                                                   "cross(vec3($a, $b, $c), vec3($c, $a, $b)).y",
                                                   "reflect(vec3($a, $b, $c), vec3(0.0, 1.0, 0.0)).y",
                                                   "refract(vec3($a, $b, $c), vec3(0.0, 1.0, 0.0), 1.5).x",
                                                   "faceforward(vec3($a), vec3($b), vec3($c)).x",
                                                   "float(int($a))",
                                                   "$a < $b ? $a : $b",
                                                   "float($a == $b)",
                                                   "float($a >= $b)",
                                                   "float(int($a) / int($b))",
                                                   "float(int($a) % int($b))",
                                                   "float(bool($a))",
                                                   "sinh($a)",
                                                   "cosh($a)",
                                                   "tanh($a)",
                                                   "asinh($a)",
                                                   "acosh($a)",
                                                   "atanh($a)",
                                                   "trunc($a)",
                                                   "round($a)",
                                                   "roundEven($a)",
                                                   "fma($a, $b, $c)",
                                                   "ldexp($a, int($b) * 40)",
                                                   "float(isnan($a * $b))",
                                                   "float(isinf($a + $b))",
                                                   "hc_modf_fract($a)",
                                                   "hc_modf_whole($a)",
                                                   "hc_modf_whole3(vec3($c, $b, $a)).z",
                                                   "hc_frexp_mant($a)",
                                                   "hc_frexp_exp($a)",
                                                   "hc_frexp_mant3(vec3($c, $a, $b)).y",
                                                   "hc_frexp_exp3(vec3($b, $c, $a)).z",
                                                   "hc_frexp_exp4(vec4($b, $a, $c, $a)).y"};
    return exprs;
}

// File-scope helpers the expressions may call: the builtins with an out argument (modf, frexp) need a
// variable to write, which an expression alone cannot declare. Prepended to every test's source.
inline const std::string& hard_case_prelude() {
    static const std::string prelude =
        "float hc_modf_fract(float x) { float i; return modf(x, i); }\n"
        "float hc_modf_whole(float x) { float i; modf(x, i); return i; }\n"
        "vec3 hc_modf_whole3(vec3 x) { vec3 i; modf(x, i); return i; }\n"
        "float hc_frexp_mant(float x) { int e; return frexp(x, e); }\n"
        "float hc_frexp_exp(float x) { int e; frexp(x, e); return float(e); }\n"
        // vector frexp: the scalar's hard cases in every component position
        "vec3 hc_frexp_mant3(vec3 x) { ivec3 e; return frexp(x, e); }\n"
        "vec3 hc_frexp_exp3(vec3 x) { ivec3 e; frexp(x, e); return vec3(e); }\n"
        "vec4 hc_frexp_exp4(vec4 x) { ivec4 e; frexp(x, e); return vec4(e); }\n";
    return prelude;
}

inline const std::vector<double>& hard_case_values() {
    static const std::vector<double> values = {0.0, -0.0, 1.0,    -1.0,  2.5, -2.5,
                                               0.5, 1e30, -1e-30, 1e-45, 3.0, 1e39};
    return values;
}

inline std::string substitute(std::string s, const std::string& a, const std::string& b,
                              const std::string& c) {
    for (auto [key, val] : {std::pair<const char*, std::string>{"$a", a}, {"$b", b}, {"$c", c}})
        for (size_t at; (at = s.find(key)) != std::string::npos;) s.replace(at, 2, val);
    return s;
}

} // namespace lobe::test
