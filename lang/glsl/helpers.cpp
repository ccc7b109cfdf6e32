// The GLSL side of every IR op, next to the helper functions that define lobe's hard cases. Each helper
// is a transcription of the function of the same name in lang/ir/semantics.h (or lang/light_model.h
// and runtime/render/tangent_frame.h), with two kinds of changes, both commented where they occur:
//  - an undefined GLSL case is never reached: the guard that lobe's definition implies is tested before the
//    operation (b == 0 before a / b), not after it;
//  - where a GLSL built-in is not exact on llvmpipe, or drivers may compute it another way (dot, length,
//    normalize, mix, radians, ...), the arithmetic is written out in lobe's order of evaluation, which
//    llvmpipe then performs exactly (its + - * / and sqrt are correctly rounded, with no contraction).
// min/max are written as compare-and-select with an explicit NaN test: Mesa turns a bare
// `b < a ? b : a` into fmin, which differs for NaN and for +0/-0 (docs/glsl.md, "Helpers").
#include "lang/glsl/helpers.h"

#include "lang/glsl/helper_def.h"

#include <algorithm>
#include <cassert>
#include <functional>
#include <map>
#include <stdexcept>

namespace lobe::glsl {
namespace {

// ---- the op table, in the order of lang/ir/ops.def ----
constexpr OpGlsl kOps[] = {
    {Op::Const, OpForm::Special, "", ""},
    {Op::Param, OpForm::Special, "", ""},
    {Op::Global, OpForm::Special, "", ""},
    {Op::LightField, OpForm::Special, "", ""},
    {Op::Load, OpForm::Special, "", ""},
    {Op::Store, OpForm::Special, "", ""},
    {Op::LoadGlobalVar, OpForm::Special, "", ""},
    {Op::StoreGlobalVar, OpForm::Special, "", ""},
    {Op::Call, OpForm::Special, "", ""},
    // int + - * and negation wrap in GLSL (low-order 32 bits), as lobe's int arithmetic does
    {Op::Neg, OpForm::Prefix, "-", "-"},
    {Op::Add, OpForm::Infix, "+", "+"},
    {Op::Sub, OpForm::Infix, "-", "-"},
    {Op::Mul, OpForm::Infix, "*", "*"},
    {Op::Div, OpForm::Call, "lobe_div", "lobe_idiv"},
    {Op::Rem, OpForm::Call, "", "lobe_irem"},
    {Op::Lt, OpForm::Infix, "<", "<"},
    {Op::Le, OpForm::Infix, "<=", "<="},
    {Op::Gt, OpForm::Infix, ">", ">"},
    {Op::Ge, OpForm::Infix, ">=", ">="},
    {Op::EqualCw, OpForm::Infix, "==", "=="}, // vectors: equal(), notEqual() (op_glsl_vector)
    {Op::NotEqualCw, OpForm::Infix, "!=", "!="},
    {Op::Eq, OpForm::Infix, "==", "=="}, // vectors: true when all components are equal, as in lobe
    {Op::Ne, OpForm::Infix, "!=", "!="},
    {Op::And, OpForm::Infix, "&&", ""},
    {Op::Or, OpForm::Infix, "||", ""},
    {Op::Xor, OpForm::Infix, "^^", ""},
    {Op::Not, OpForm::Prefix, "!", ""}, // bvecN: not()
    {Op::Any, OpForm::Call, "any", ""},
    {Op::All, OpForm::Call, "all", ""},
    {Op::Select, OpForm::Special, "", ""},
    {Op::Convert, OpForm::Special, "", ""}, // float -> int through lobe_to_int
    {Op::Splat, OpForm::Special, "", ""},
    {Op::Construct, OpForm::Special, "", ""},
    {Op::Swizzle, OpForm::Special, "", ""},
    {Op::Insert, OpForm::Special, "", ""},
    {Op::ExtractDyn, OpForm::Special, "", ""}, // v[clamp(i, 0, n - 1)]
    {Op::InsertDyn, OpForm::Special, "", ""},
    // exact built-ins: abs, floor, ceil; exp, exp2, sin, cos, tan are defined for every input (their
    // accuracy on llvmpipe is in docs/glsl.md)
    // int abs wraps (lobe_iabs); GLSL's int sign, min and max are exact; clamp is min(max()) (lobe_iclamp)
    {Op::Abs, OpForm::Call, "abs", "lobe_iabs"},
    {Op::Sign, OpForm::Call, "lobe_sign", "sign"},
    {Op::Floor, OpForm::Call, "floor", ""},
    {Op::Ceil, OpForm::Call, "ceil", ""},
    {Op::Fract, OpForm::Call, "lobe_fract", ""},
    {Op::Sqrt, OpForm::Call, "lobe_sqrt", ""},
    {Op::InverseSqrt, OpForm::Call, "lobe_inversesqrt", ""},
    {Op::Exp, OpForm::Call, "exp", ""},
    {Op::Exp2, OpForm::Call, "exp2", ""},
    {Op::Log, OpForm::Call, "lobe_log", ""},
    {Op::Log2, OpForm::Call, "lobe_log2", ""},
    {Op::Sin, OpForm::Call, "sin", ""},
    {Op::Cos, OpForm::Call, "cos", ""},
    {Op::Tan, OpForm::Call, "tan", ""},
    {Op::Asin, OpForm::Call, "lobe_asin", ""},
    {Op::Acos, OpForm::Call, "lobe_acos", ""},
    {Op::Atan, OpForm::Call, "lobe_atan", ""},
    {Op::Atan2, OpForm::Call, "lobe_atan2", ""},
    {Op::Radians, OpForm::Scale, "", "", 0.017453292519943295769}, // sem::radians: x * T(pi / 180)
    {Op::Degrees, OpForm::Scale, "", "", 57.295779513082320877},
    {Op::Pow, OpForm::Call, "lobe_pow", ""},
    {Op::Mod, OpForm::Call, "lobe_mod", ""},
    {Op::Min, OpForm::Call, "lobe_min", "min"},
    {Op::Max, OpForm::Call, "lobe_max", "max"},
    {Op::Clamp, OpForm::Call, "lobe_clamp", "lobe_iclamp"},
    {Op::Mix, OpForm::Call, "lobe_mix", ""},
    {Op::Step, OpForm::Call, "lobe_step", ""},
    {Op::Smoothstep, OpForm::Call, "lobe_smoothstep", ""},
    // helpers_hyperbolic_rounding.cpp; trunc and roundEven are exact built-ins (GLSL 1.30, ES 3.00)
    {Op::Sinh, OpForm::Call, "lobe_sinh", ""},
    {Op::Cosh, OpForm::Call, "lobe_cosh", ""},
    {Op::Tanh, OpForm::Call, "lobe_tanh", ""},
    {Op::Asinh, OpForm::Call, "lobe_asinh", ""},
    {Op::Acosh, OpForm::Call, "lobe_acosh", ""},
    {Op::Atanh, OpForm::Call, "lobe_atanh", ""},
    {Op::Trunc, OpForm::Call, "trunc", ""},
    {Op::Round, OpForm::Call, "lobe_round", ""},
    {Op::RoundEven, OpForm::Call, "roundEven", ""},
    {Op::Fma, OpForm::Call, "lobe_fma", ""},
    {Op::Ldexp, OpForm::Call, "lobe_ldexp", ""},
    {Op::IsNan, OpForm::Call, "lobe_isnan", ""},
    {Op::IsInf, OpForm::Call, "lobe_isinf", ""},
    {Op::Modf, OpForm::Call, "lobe_modf", ""},
    {Op::FrexpMant, OpForm::Call, "lobe_frexp_mant", ""},
    {Op::FrexpExp, OpForm::Call, "lobe_frexp_exp", ""},
    {Op::Dot, OpForm::Call, "lobe_dot", ""},
    {Op::Length, OpForm::Call, "lobe_length", ""},
    {Op::Distance, OpForm::Call, "lobe_distance", ""},
    {Op::Normalize, OpForm::Call, "lobe_normalize", ""},
    {Op::Cross, OpForm::Call, "lobe_cross", ""},
    {Op::Reflect, OpForm::Call, "lobe_reflect", ""},
    {Op::Refract, OpForm::Call, "lobe_refract", ""},
    {Op::Faceforward, OpForm::Call, "lobe_faceforward", ""},
    {Op::If, OpForm::Special, "", ""},
    {Op::Loop, OpForm::Special, "", ""},
    {Op::ForeachLight, OpForm::Special, "", ""},
    {Op::Break, OpForm::Special, "", ""},
    {Op::Continue, OpForm::Special, "", ""},
    {Op::Ret, OpForm::Special, "", ""},
};

constexpr bool ops_in_order() {
    for (int k = 0; k < kOpCount; ++k)
        if (static_cast<int>(kOps[k].op) != k) return false;
    return true;
}
static_assert(sizeof(kOps) / sizeof(kOps[0]) == kOpCount, "every op of ops.def needs a line in kOps");
static_assert(ops_in_order(), "kOps must list the ops in the order of ops.def");

// ---- helpers ----
using Shape = HelperShape;

std::string type_of_width(int n) {
    return n == 1 ? "float" : "vec" + std::to_string(n);
}
// Component k of `v` at width n: "v" for a float, "v.x" ... otherwise.
std::string comp(const std::string& v, int n, int k) {
    return n == 1 ? v : v + "." + "xyzw"[k];
}

// sem::dot: a[0]*b[0] + a[1]*b[1] + ..., summed in order x, y, z, w (no FMA)
std::string gen_dot(int n) {
    std::string t = type_of_width(n), s;
    for (int k = 0; k < n; ++k) s += (k ? " + " : "") + comp("a", n, k) + " * " + comp("b", n, k);
    return "float lobe_dot(" + t + " a, " + t + " b) {\n    return " + s + ";\n}\n";
}
// `text` with every "$T" replaced by the GLSL type of width n.
std::string with_type(std::string_view text, int n) {
    const std::string t = type_of_width(n);
    std::string out;
    for (size_t k = 0; k < text.size(); ++k) {
        if (text.compare(k, 2, "$T") == 0) {
            out += t;
            ++k;
        } else {
            out += text[k];
        }
    }
    return out;
}

// sem::length: sqrt(dot(a, a)); dot(a, a) is never negative, so GLSL's sqrt is defined
std::string gen_length(int n) {
    return with_type("float lobe_length($T a) {\n    return sqrt(lobe_dot(a, a));\n}\n", n);
}
std::string gen_distance(int n) {
    return with_type("float lobe_distance($T a, $T b) {\n    return lobe_length(a - b);\n}\n", n);
}
std::string gen_normalize(int n) {
    // the largest |component|: NaN was excluded before (l2 != l2), so GLSL's max is defined
    std::string m = n == 1 ? "b" : "b.x";
    for (int k = 1; k < n; ++k) m = "max(" + m + ", b." + std::string(1, "xyzw"[k]) + ")";
    return with_type(R"($T lobe_normalize($T a) {
    // lobe: a / length(a), rescaled by a power of two when dot(a, a) would under- or overflow
    // (llvmpipe flushes the tiny squares to 0); 0 when a is 0 or not finite
    float l2 = lobe_dot(a, a);
    if (l2 >= 7.88860905e-31 && l2 <= 3.40282347e38) return a / sqrt(l2);
    if (l2 != l2) return $T(0.0);
    $T b = abs(a);
    float m = )" + m + R"(;
    if (!(m > 0.0 && m <= 3.40282347e38)) return $T(0.0);
    int e = (floatBitsToInt(m) >> 23) & 255;
    $T c = a * intBitsToFloat(max(254 - e, 1) << 23);
    return c / sqrt(lobe_dot(c, c));
}
)",
                     n);
}
std::string gen_reflect(int n) {
    return with_type(R"($T lobe_reflect($T i, $T n) {
    float d = 2.0 * lobe_dot(n, i);
    return i - d * n;
}
)",
                     n);
}
std::string gen_refract(int n) {
    return with_type(R"($T lobe_refract($T i, $T n, float eta) {
    float d = lobe_dot(n, i);
    float k = 1.0 - eta * eta * (1.0 - d * d);
    if (k < 0.0) return $T(0.0);
    float s = eta * d + sqrt(k);
    return eta * i - s * n;
}
)",
                     n);
}
std::string gen_faceforward(int n) {
    return with_type(R"($T lobe_faceforward($T n, $T i, $T nref) {
    return lobe_dot(nref, i) < 0.0 ? n : -n;
}
)",
                     n);
}
std::string gen_cross(int) {
    return R"(vec3 lobe_cross(vec3 a, vec3 b) {
    return vec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
)";
}

std::vector<HelperDef> base_helpers() {
    return {
        {"lobe_div",
         Shape::Componentwise,
         2,
         R"(float lobe_div(float a, float b) {
    // lobe: 0 whenever the quotient is not finite (x/0, 0/0, overflow)
    if (b == 0.0) return 0.0;
    float q = a / b;
    return abs(q) <= 3.40282347e38 ? q : 0.0;
}
)",
         nullptr,
         {}},
        {"lobe_idiv",
         Shape::Fixed,
         2,
         R"(int lobe_idiv(int a, int b) {
    // lobe: x / 0 = 0, INT_MIN / -1 = INT_MIN, truncation toward zero. GLSL leaves / on negative ints
    // loosely specified, so divide the magnitudes as uints (uint(-INT_MIN) = 2147483648u).
    if (b == 0) return 0;
    uint q = uint(a < 0 ? -a : a) / uint(b < 0 ? -b : b);
    return (a < 0) != (b < 0) ? -int(q) : int(q);
}
)",
         nullptr,
         {}},
        {"lobe_irem",
         Shape::Fixed,
         2,
         R"(int lobe_irem(int a, int b) {
    // lobe: x % 0 = 0, the sign of the dividend (C++); GLSL's % is undefined for negative operands
    if (b == 0) return 0;
    uint r = uint(a < 0 ? -a : a) % uint(b < 0 ? -b : b);
    return a < 0 ? -int(r) : int(r);
}
)",
         nullptr,
         {}},
        {"lobe_iabs",
         Shape::Fixed,
         1,
         R"(int lobe_iabs(int a) {
    // lobe: abs(INT_MIN) = INT_MIN, as negation wraps (GLSL's abs(int) leaves it open)
    return a < 0 ? -a : a;
}
)",
         nullptr,
         {}},
        {"lobe_iclamp",
         Shape::Fixed,
         3,
         R"(int lobe_iclamp(int x, int lo, int hi) {
    // lobe: min(max(x, lo), hi), so lo > hi gives hi (GLSL's clamp is undefined there)
    return min(max(x, lo), hi);
}
)",
         nullptr,
         {}},
        {"lobe_to_int",
         Shape::Fixed,
         1,
         R"(int lobe_to_int(float x) {
    // lobe: truncation, NaN -> 0, saturating (GLSL's int() is undefined out of range)
    if (x != x) return 0;
    if (x >= 2147483648.0) return 2147483647;
    if (x <= -2147483648.0) return -2147483647 - 1;
    return int(x);
}
)",
         nullptr,
         {}},
        {"lobe_sign",
         Shape::Componentwise,
         1,
         R"(float lobe_sign(float x) {
    // lobe: sign(NaN) = 0 (glslang folds it to 1), sign(-0) = +0. Not as nested ?: which Mesa turns
    // into its fsign (-0 for -0).
    return float(x > 0.0) - float(x < 0.0);
}
)",
         nullptr,
         {}},
        {"lobe_fract",
         Shape::Componentwise,
         1,
         R"(float lobe_fract(float x) {
    // lobe: at most the largest float below 1 (x - floor(x) rounds to 1 for tiny negative x)
    float f = x - floor(x);
    return f < 0.99999994 ? f : (f == f ? 0.99999994 : f);
}
)",
         nullptr,
         {}},
        {"lobe_sqrt",
         Shape::Componentwise,
         1,
         R"(float lobe_sqrt(float x) {
    // lobe: 0 for x < 0 (and NaN)
    return x > 0.0 ? sqrt(x) : 0.0;
}
)",
         nullptr,
         {}},
        {"lobe_inversesqrt",
         Shape::Componentwise,
         1,
         R"(float lobe_inversesqrt(float x) {
    // lobe: 0 for x <= 0; 1 / sqrt(x) as lobe computes it (inversesqrt() is an approximation)
    return x > 0.0 ? 1.0 / sqrt(x) : 0.0;
}
)",
         nullptr,
         {}},
        {"lobe_log",
         Shape::Componentwise,
         1,
         R"(float lobe_log(float x) {
    // lobe: log of the smallest normal float for x <= 0 (and NaN)
    return log(x > 0.0 ? x : 1.17549435e-38);
}
)",
         nullptr,
         {}},
        {"lobe_log2",
         Shape::Componentwise,
         1,
         R"(float lobe_log2(float x) {
    return log2(x > 0.0 ? x : 1.17549435e-38);
}
)",
         nullptr,
         {}},
        {"lobe_asin",
         Shape::Componentwise,
         1,
         R"(float lobe_asin(float x) {
    // lobe: the argument clamped to [-1, 1] (not with clamp(): NaN stays NaN). Through atan(y, x):
    // llvmpipe's asin and acos are off by up to 2e-4. asin(x) rounds to x for |x| < 2^-12.
    float c = x < -1.0 ? -1.0 : (x > 1.0 ? 1.0 : x);
    if (!(abs(c) >= 0.000244140625)) return c;
    return atan(c, sqrt((1.0 - c) * (1.0 + c)));
}
)",
         nullptr,
         {}},
        {"lobe_acos",
         Shape::Componentwise,
         1,
         R"(float lobe_acos(float x) {
    float c = x < -1.0 ? -1.0 : (x > 1.0 ? 1.0 : x);
    if (c != c) return c;
    return atan(sqrt((1.0 - c) * (1.0 + c)), c);
}
)",
         nullptr,
         {}},
        {"lobe_atan",
         Shape::Componentwise,
         1,
         R"(float lobe_atan(float x) {
    // atan(x) rounds to x for |x| < 2^-12, where llvmpipe's atan is off by 2e-5 and loses the sign of -0
    return abs(x) < 0.000244140625 ? x : atan(x);
}
)",
         nullptr,
         {}},
        {"lobe_atan2",
         Shape::Componentwise,
         2,
         R"(float lobe_atan2(float y, float x) {
    // lobe: 0 when both are zero (llvmpipe gives 3pi/4); atan(+-0, x > 0) = +-0 as in C (llvmpipe: +0);
    // atan(+-0, x < 0) = +-pi as in C (llvmpipe: NaN for a literal -0.0)
    if (y == 0.0 && x >= 0.0) return x == 0.0 ? 0.0 : y;
    if (y == 0.0 && x < 0.0) return (floatBitsToUint(y) & 0x80000000u) != 0u ? -3.14159274 : 3.14159274;
    return atan(y, x);
}
)",
         nullptr,
         {}},
        {"lobe_pow",
         Shape::Componentwise,
         2,
         R"(float lobe_pow(float x, float y) {
    // lobe: y = 0 -> 1; x = 0 -> 0; x < 0 with a non-integer y -> 0; x < 0 with an integer y -> the signed
    // power. GLSL's pow (exp2(y * log2(x)) on llvmpipe) is only used for x > 0, and not for x = 1, which
    // it gets wrong for y = +-inf (C's pow(1, y) = 1).
    if (y == 0.0) return 1.0;
    if (x == 0.0) return 0.0;
    if (x < 0.0 && trunc(y) != y) return 0.0;
    float ax = abs(x);
    float r = ax == 1.0 ? 1.0 : pow(ax, y);
    // y is an odd integer; exact for |y| < 2^24, and larger floats are all even (inf gives NaN: even)
    bool odd = x < 0.0 && y - 2.0 * floor(0.5 * y) == 1.0;
    return odd ? -r : r;
}
)",
         nullptr,
         {}},
        {"lobe_mod",
         Shape::Componentwise,
         2,
         R"(float lobe_mod(float x, float y) {
    // lobe: 0 for y = 0; otherwise x - y * floor(x / y) as GLSL defines it, in that order
    return y == 0.0 ? 0.0 : x - y * floor(x / y);
}
)",
         nullptr,
         {}},
        {"lobe_min",
         Shape::Componentwise,
         2,
         R"(float lobe_min(float a, float b) {
    // lobe: a NaN operand yields the other one; min(+0, -0) = +0 and min(-0, +0) = -0 (the first)
    return (b < a || a != a) ? b : a;
}
)",
         nullptr,
         {}},
        {"lobe_max",
         Shape::Componentwise,
         2,
         R"(float lobe_max(float a, float b) {
    return (b > a || a != a) ? b : a;
}
)",
         nullptr,
         {}},
        {"lobe_clamp",
         Shape::Componentwise,
         3,
         R"(float lobe_clamp(float x, float lo, float hi) {
    // lobe: min(max(x, lo), hi), so clamp(NaN, lo, hi) = lo and lo > hi gives hi
    return lobe_min(lobe_max(x, lo), hi);
}
)",
         nullptr,
         {{"lobe_min", 1}, {"lobe_max", 1}}},
        {"lobe_mix",
         Shape::Componentwise,
         3,
         R"(float lobe_mix(float a, float b, float t) {
    return a * (1.0 - t) + b * t;
}
)",
         nullptr,
         {}},
        {"lobe_step",
         Shape::Componentwise,
         2,
         R"(float lobe_step(float edge, float x) {
    return x < edge ? 0.0 : 1.0;
}
)",
         nullptr,
         {}},
        {"lobe_smoothstep",
         Shape::Componentwise,
         3,
         R"(float lobe_smoothstep(float e0, float e1, float x) {
    // lobe: e0 = e1 -> step(e0, x); e0 > e1 is the mirrored Hermite step (GLSL: undefined for e0 >= e1)
    float d = e1 - e0;
    if (d == 0.0) return lobe_step(e0, x);
    float t = lobe_clamp((x - e0) / d, 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}
)",
         nullptr,
         {{"lobe_step", 1}, {"lobe_clamp", 1}}},
        {"lobe_dot", Shape::PerWidth, 2, "", gen_dot, {}},
        {"lobe_length", Shape::PerWidth, 1, "", gen_length, {{"lobe_dot", 0}}},
        {"lobe_distance", Shape::PerWidth, 2, "", gen_distance, {{"lobe_length", 0}}},
        {"lobe_normalize", Shape::PerWidth, 1, "", gen_normalize, {{"lobe_dot", 0}}},
        {"lobe_cross", Shape::PerWidth, 2, "", gen_cross, {}},
        {"lobe_reflect", Shape::PerWidth, 2, "", gen_reflect, {{"lobe_dot", 0}}},
        {"lobe_refract", Shape::PerWidth, 3, "", gen_refract, {{"lobe_dot", 0}}},
        {"lobe_faceforward", Shape::PerWidth, 3, "", gen_faceforward, {{"lobe_dot", 0}}},
        // runtime/render/tangent_frame.h: std::copysign(1.0f, n.z) is the sign bit of n.z (-0 gives -1).
        // The emitted comment still names the file's old path (runtime/interp/onb.h) so that the emitted
        // GLSL, and the golden files, stay byte-identical; change both together.
        {"lobe_orthonormal_basis",
         Shape::Fixed,
         3,
         R"(void lobe_orthonormal_basis(vec3 n, out vec3 t, out vec3 b) {
    // Duff et al. 2017, "Building an Orthonormal Basis, Revisited" (runtime/interp/onb.h)
    float s = floatBitsToInt(n.z) < 0 ? -1.0 : 1.0;
    float a = -1.0 / (s + n.z);
    float c = n.x * n.y * a;
    t = vec3(1.0 + s * n.x * n.x * a, s * c, -s * n.x);
    b = vec3(c, s + n.y * n.y * a, -n.y);
}
)",
         nullptr,
         {}},
        // The CPU renderer's T and B (runtime/render/shade_lanes.cpp): Gram-Schmidt of the mesh tangent
        // against N when tangent.w != 0, B = cross(N, T) * w; else the orthonormal basis around N.
        {"lobe_tangent_frame",
         Shape::Fixed,
         4,
         R"(void lobe_tangent_frame(vec3 n, vec4 tangent, out vec3 t, out vec3 b) {
    if (tangent.w != 0.0) {
        float d = lobe_dot(n, tangent.xyz);
        t = lobe_normalize(tangent.xyz - n * d);
        b = lobe_cross(n, t) * tangent.w;
    } else {
        lobe_orthonormal_basis(n, t, b);
    }
}
)",
         nullptr,
         {{"lobe_dot", 3}, {"lobe_normalize", 3}, {"lobe_cross", 3}, {"lobe_orthonormal_basis", 1}}},
        // lang/light_model.h, sample_light(): the light uniforms are declared by the shader
        {"lobe_sample_light",
         Shape::Fixed,
         2,
         R"(struct lobe_LightSample {
    vec3 L;     // unit vector to the light
    vec3 color; // radiance arriving at the point
    float dist; // distance to the light (+inf for a directional light)
};

lobe_LightSample lobe_sample_light(int i, vec3 P) {
    lobe_LightSample s;
    if (u_light_kind[i] == 0) {
        s.L = -u_light_direction[i];
        s.color = u_light_radiance[i];
        s.dist = uintBitsToFloat(0x7F800000u);
        return s;
    }
    vec3 d = u_light_position[i] - P;
    s.dist = lobe_length(d);
    s.L = lobe_normalize(d);
    float atten = u_light_inverse_square[i] != 0 ? lobe_div(1.0, s.dist * s.dist) : 1.0;
    if (u_light_kind[i] == 2) {
        float cos_angle = -lobe_dot(s.L, u_light_direction[i]);
        atten *= lobe_smoothstep(u_light_cos_outer[i], u_light_cos_inner[i], cos_angle);
    }
    s.color = u_light_radiance[i] * atten;
    return s;
}
)",
         nullptr,
         {{"lobe_length", 3},
          {"lobe_normalize", 3},
          {"lobe_div", 1},
          {"lobe_smoothstep", 1},
          {"lobe_dot", 3}}},
    };
}

const std::vector<HelperDef>& helper_table() {
    static const std::vector<HelperDef> table = [] {
        std::vector<HelperDef> t = base_helpers();
        for (HelperDef& h : hyperbolic_rounding_helpers()) t.push_back(std::move(h));
        return t;
    }();
    return table;
}

int helper_index(std::string_view name) {
    const auto& t = helper_table();
    for (size_t k = 0; k < t.size(); ++k)
        if (t[k].name == name) return static_cast<int>(k);
    return -1;
}

// The vecN overload of a componentwise helper.
std::string componentwise_overload(const HelperDef& h, int n) {
    static const char* kArgs[] = {"a", "b", "c"};
    const std::string t = type_of_width(n);
    std::string sig = t + " " + std::string(h.name) + "(";
    for (int a = 0; a < h.arity; ++a) sig += (a ? ", " : "") + t + " " + kArgs[a];
    std::string body = "    return " + t + "(";
    for (int k = 0; k < n; ++k) {
        body += (k ? ", " : "") + std::string(h.name) + "(";
        for (int a = 0; a < h.arity; ++a) body += (a ? ", " : "") + comp(kArgs[a], n, k);
        body += ")";
    }
    return sig + ") {\n" + body + ");\n}\n";
}

std::string definition(const HelperDef& h, int n) {
    switch (h.shape) {
    case Shape::Componentwise: return n == 1 ? std::string(h.text) : componentwise_overload(h, n);
    case Shape::PerWidth: return h.generate(n);
    case Shape::Fixed: return std::string(h.text);
    }
    return "";
}

} // namespace

const OpGlsl& op_glsl(Op op) {
    return kOps[static_cast<int>(op)];
}

std::string_view op_glsl_vector(Op op) {
    switch (op) { // GLSL's operators take scalars only (== and != compare whole vectors)
    case Op::Lt: return "lessThan";
    case Op::Le: return "lessThanEqual";
    case Op::Gt: return "greaterThan";
    case Op::Ge: return "greaterThanEqual";
    case Op::EqualCw: return "equal";
    case Op::NotEqualCw: return "notEqual";
    case Op::Not: return "not";
    default: return "";
    }
}

bool helper_has_overload(std::string_view name, Type t) {
    const int k = helper_index(name);
    if (k < 0) return true; // a GLSL built-in: genType, genIType and genBType overloads
    if (width(t) == 1) return true;
    return is_float_based(t) && helper_table()[k].shape != Shape::Fixed;
}

std::string_view op_glsl_fast(Op op) {
    switch (op) { // each helper below computes the built-in's own formula in a fixed order
    case Op::Dot: return "dot";
    case Op::Length: return "length";
    case Op::Distance: return "distance";
    case Op::Cross: return "cross";
    case Op::Mix: return "mix";
    case Op::Reflect: return "reflect";
    case Op::Faceforward: return "faceforward";
    default: return "";
    }
}

const std::vector<std::string_view>& helper_names() {
    static const std::vector<std::string_view> names = [] {
        std::vector<std::string_view> out;
        for (const auto& h : helper_table()) out.push_back(h.name);
        out.push_back("lobe_LightSample");
        return out;
    }();
    return names;
}

bool is_helper(std::string_view name) {
    return helper_index(name) >= 0;
}

void HelperSet::use(std::string_view name, int width) {
    const int k = helper_index(name);
    if (k < 0) return; // a GLSL built-in
    const HelperDef& h = helper_table()[k];
    if (h.shape == Shape::Fixed) width = 1;
    if (h.name == "lobe_cross") width = 3;
    used_.insert({k, width});
}

bool HelperSet::used(std::string_view name) const {
    const int k = helper_index(name);
    return std::any_of(used_.begin(), used_.end(), [&](const auto& u) { return u.first == k; });
}

std::string HelperSet::definitions() const {
    std::string out;
    std::set<std::pair<int, int>> done;
    std::function<void(int, int)> visit = [&](int k, int n) {
        const HelperDef& h = helper_table()[k];
        if (h.shape == Shape::Fixed) n = 1;
        if (h.name == "lobe_cross") n = 3;
        if (!done.insert({k, n}).second) return;
        if (h.shape == Shape::Componentwise && n > 1) visit(k, 1);
        for (const Dep& d : h.deps) {
            const int dk = helper_index(d.name);
            if (dk < 0)
                throw std::logic_error("helper " + std::string(h.name) + " depends on unknown " +
                                       std::string(d.name));
            visit(dk, d.width == 0 ? n : d.width);
        }
        out += definition(h, n);
        out += "\n";
    };
    for (const auto& [k, n] : used_) visit(k, n);
    if (!out.empty()) out.pop_back(); // no blank line after the last one
    return out;
}

} // namespace lobe::glsl
