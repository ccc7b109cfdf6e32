// The semantics of every pure IR op, defined once. The constant folder, the reference evaluator
// and the batched interpreter all call these functions; the GLSL back end reproduces them with
// helper functions. T is the working scalar type (float for the exact and fast policies, double for
// the double policy) and L the library of elementary functions (Libm: the C library; the fast
// policy's SLEEF approximations live in ir/fast_math.h). lang/ir/op_table.h maps every op to these
// functions, and lang/ir/policy.h defines the policies.
//
// Where GLSL leaves a case undefined, lobe defines it (docs/language.md, "Hard cases"):
//   a / b (float)       non-finite quotient -> 0 (so x/0 = 0, 0/0 = 0)
//   a / b, a % b (int)  b == 0 -> 0; INT_MIN / -1 -> INT_MIN
//   pow(x, y)           y == 0 -> 1; x == 0 -> 0; x < 0 and y not an integer -> 0
//   sqrt(x < 0)         0
//   inversesqrt(x <= 0) 0
//   log, log2 (x <= 0)  log of the smallest normal float (in every policy)
//   asin, acos          argument clamped to [-1, 1]
//   atan(0, 0)          0 (for either sign of zero)
//   mod(x, 0)           0
//   min, max, clamp     a NaN operand yields the other operand (clamp(NaN, lo, hi) = lo)
//   smoothstep(e, e, x) step(e, x)
//   sign(NaN)           0
//   fract(x)            x - floor(x), at most the largest value below 1
//   normalize(v)        v / length(v), rescaled by a power of two first when dot(v, v) would
//                       underflow or overflow (so the result is unit for every finite v != 0);
//                       0 when v is 0 or has a NaN or infinite component
//   float -> int        truncation, NaN -> 0, saturating at the int range
//   acosh(x < 1)        0 (the argument raised to 1)
//   atanh(|x| >= 1)     the argument clamped to +-(1 - 2^-24), the largest float below 1: +-8.66433976
//   round(x)            halfway cases away from zero (GLSL: implementation-defined direction)
//   fma(a, b, c)        a * b + c rounded twice, as written without `precise` (GLSL: either)
//   ldexp(x, e)         x * 2^e rounded once: +-inf on overflow, 0 or a denormal on underflow
//   isnan, isinf        the IEEE classification of the value (GLSL: may be false without NaN support)
//   modf(x, out i)      i = trunc(x); the fraction x - i with the sign of x (-0 for -3.0); +-inf gives
//                       i = +-inf and fraction +-0; NaN gives NaN for both
//   frexp(x, out e)     x = m * 2^e with 0.5 <= |m| < 1, denormals included (exact: x's own exponent);
//                       x = +-0, +-inf or NaN gives m = x and e = 0 (GLSL: undefined for inf and NaN)
#pragma once
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace lobe::sem {

// The elementary functions a policy may implement differently. Each is called only through the
// hard-case wrappers below (its argument already made safe, its special results replaced after).
enum class LibFn : uint8_t { Exp, Exp2, Log, Log2, Sin, Cos, Tan, Asin, Acos, Atan, Atan2, Pow };

// The C library: correctly rounded or within 1 ulp (glibc's float and double functions).
struct Libm {
    template <LibFn F, class T> static T call(T a, T b = T(0)) {
        if constexpr (F == LibFn::Exp)
            return std::exp(a);
        else if constexpr (F == LibFn::Exp2)
            return std::exp2(a);
        else if constexpr (F == LibFn::Log)
            return std::log(a);
        else if constexpr (F == LibFn::Log2)
            return std::log2(a);
        else if constexpr (F == LibFn::Sin)
            return std::sin(a);
        else if constexpr (F == LibFn::Cos)
            return std::cos(a);
        else if constexpr (F == LibFn::Tan)
            return std::tan(a);
        else if constexpr (F == LibFn::Asin)
            return std::asin(a);
        else if constexpr (F == LibFn::Acos)
            return std::acos(a);
        else if constexpr (F == LibFn::Atan)
            return std::atan(a);
        else if constexpr (F == LibFn::Atan2)
            return std::atan2(a, b);
        else
            return std::pow(a, b);
    }
    // o[i] = call(a[i], b[i]) for i < n (b may be null for one-argument functions).
    template <LibFn F, class T> static void call_n(const T* a, const T* b, T* o, int n) {
        for (int i = 0; i < n; ++i) o[i] = call<F>(a[i], b ? b[i] : T(0));
    }
};

template <class T> inline T div(T a, T b) {
    T q = a / b;
    return std::isfinite(q) ? q : T(0);
}
inline int32_t idiv(int32_t a, int32_t b) {
    if (b == 0) return 0;
    if (a == std::numeric_limits<int32_t>::min() && b == -1) return a;
    return a / b;
}
inline int32_t irem(int32_t a, int32_t b) {
    if (b == 0 || (a == std::numeric_limits<int32_t>::min() && b == -1)) return 0;
    return a % b;
}
// Wrapping int arithmetic (two's complement), without C++ undefined behaviour.
inline int32_t iadd(int32_t a, int32_t b) {
    return static_cast<int32_t>(static_cast<uint32_t>(a) + static_cast<uint32_t>(b));
}
inline int32_t isub(int32_t a, int32_t b) {
    return static_cast<int32_t>(static_cast<uint32_t>(a) - static_cast<uint32_t>(b));
}
inline int32_t imul(int32_t a, int32_t b) {
    return static_cast<int32_t>(static_cast<uint32_t>(a) * static_cast<uint32_t>(b));
}
inline int32_t ineg(int32_t a) {
    return static_cast<int32_t>(0u - static_cast<uint32_t>(a));
}
// The int forms of abs, sign, min, max and clamp (GLSL's genIType overloads). abs wraps as negation
// does: abs(INT_MIN) = INT_MIN. clamp is min(max(x, lo), hi) as for floats, so lo > hi gives hi.
inline int32_t iabs(int32_t a) {
    return a < 0 ? ineg(a) : a;
}
inline int32_t isign(int32_t a) {
    return (a > 0) - (a < 0);
}
inline int32_t imin(int32_t a, int32_t b) {
    return b < a ? b : a;
}
inline int32_t imax(int32_t a, int32_t b) {
    return b > a ? b : a;
}
inline int32_t iclamp(int32_t x, int32_t lo, int32_t hi) {
    return imin(imax(x, lo), hi);
}

template <class T> inline int32_t to_int(T x) {
    if (!(x == x)) return 0;
    if (x >= T(2147483647.0)) return std::numeric_limits<int32_t>::max();
    if (x <= T(-2147483648.0)) return std::numeric_limits<int32_t>::min();
    return static_cast<int32_t>(x);
}

template <class T> inline T abs(T x) {
    return std::fabs(x);
}
template <class T> inline T sign(T x) {
    return x > T(0) ? T(1) : x < T(0) ? T(-1) : T(0);
}
template <class T> inline T floor(T x) {
    return std::floor(x);
}
template <class T> inline T ceil(T x) {
    return std::ceil(x);
}
template <class T> inline T fract(T x) {
    T f = x - std::floor(x);
    constexpr T below_one = T(1) - std::numeric_limits<T>::epsilon() / T(2);
    return f < below_one ? f : (f == f ? below_one : f);
}
template <class T> inline T sqrt(T x) {
    return x > T(0) ? std::sqrt(x) : T(0);
}
template <class T> inline T inversesqrt(T x) {
    return x > T(0) ? T(1) / std::sqrt(x) : T(0);
}
// ---- the elementary functions with lobe's hard cases: result = post(args, L(pre(args))) ----
// The batched interpreter runs pre, L's batch call and post as three loops; everything else calls
// the composed scalar functions. Both give the same value for every input.
// log, log2 of x <= 0: log of the smallest normal float, in every policy (the double policy is the
// float policies' reference, so it gives the same -87.3 / -126, not double's -708.4 / -1022)
template <class T> inline T log_arg(T x) {
    return x > T(0) ? x : T(std::numeric_limits<float>::min());
}
template <class T> inline T clamp_unit(T x) { // asin, acos
    return x < T(-1) ? T(-1) : x > T(1) ? T(1) : x;
}
template <class T> inline T atan2_post(T y, T x, T r) { // atan(0, 0) = 0 for either sign of zero
    return (y == T(0) && x == T(0)) ? T(0) : r;
}
template <class T> inline T pow_post(T x, T y, T r) {
    if (y == T(0)) return T(1);
    if (x == T(0)) return T(0);
    if (x < T(0) && std::trunc(y) != y) return T(0);
    return r;
}
template <class T, class L = Libm> inline T exp(T x) {
    return L::template call<LibFn::Exp>(x);
}
template <class T, class L = Libm> inline T exp2(T x) {
    return L::template call<LibFn::Exp2>(x);
}
template <class T, class L = Libm> inline T log(T x) {
    return L::template call<LibFn::Log>(log_arg(x));
}
template <class T, class L = Libm> inline T log2(T x) {
    return L::template call<LibFn::Log2>(log_arg(x));
}
template <class T, class L = Libm> inline T sin(T x) {
    return L::template call<LibFn::Sin>(x);
}
template <class T, class L = Libm> inline T cos(T x) {
    return L::template call<LibFn::Cos>(x);
}
template <class T, class L = Libm> inline T tan(T x) {
    return L::template call<LibFn::Tan>(x);
}
template <class T, class L = Libm> inline T asin(T x) {
    return L::template call<LibFn::Asin>(clamp_unit(x));
}
template <class T, class L = Libm> inline T acos(T x) {
    return L::template call<LibFn::Acos>(clamp_unit(x));
}
template <class T, class L = Libm> inline T atan(T x) {
    return L::template call<LibFn::Atan>(x);
}
template <class T, class L = Libm> inline T atan2(T y, T x) {
    return atan2_post(y, x, L::template call<LibFn::Atan2>(y, x));
}
template <class T> inline T radians(T x) {
    return x * T(0.017453292519943295769);
}
template <class T> inline T degrees(T x) {
    return x * T(57.295779513082320877);
}
template <class T, class L = Libm> inline T pow(T x, T y) {
    return pow_post(x, y, L::template call<LibFn::Pow>(x, y));
}
template <class T> inline T mod(T x, T y) {
    if (y == T(0)) return T(0);
    return x - y * std::floor(x / y);
}
// Written as compare-and-select (not std::fmin) so batched loops vectorize; same NaN rule.
template <class T> inline T min(T a, T b) {
    return (b < a || a != a) ? b : a;
}
template <class T> inline T max(T a, T b) {
    return (b > a || a != a) ? b : a;
}
template <class T> inline T clamp(T x, T lo, T hi) {
    return min(max(x, lo), hi);
}
template <class T> inline T mix(T a, T b, T t) {
    return a * (T(1) - t) + b * t;
}
template <class T> inline T step(T edge, T x) {
    return x < edge ? T(0) : T(1);
}
template <class T> inline T smoothstep(T e0, T e1, T x) {
    T d = e1 - e0;
    if (d == T(0)) return step(e0, x);
    T t = clamp((x - e0) / d, T(0), T(1));
    return t * t * (T(3) - T(2) * t);
}
// ---- hyperbolic functions: the C library in every policy (SLEEF is not used for them) ----
template <class T> inline T sinh(T x) {
    return std::sinh(x);
}
template <class T> inline T cosh(T x) {
    return std::cosh(x);
}
template <class T> inline T tanh(T x) {
    return std::tanh(x);
}
template <class T> inline T asinh(T x) {
    return std::asinh(x);
}
template <class T> inline T acosh(T x) { // x < 1: acosh(1) = 0; NaN stays NaN
    return std::acosh(x < T(1) ? T(1) : x);
}
// The largest float below 1, in every policy (the double policy computes the float policies' value).
template <class T> inline T atanh(T x) {
    constexpr T m = T(1) - T(5.9604644775390625e-8); // 1 - 2^-24
    return std::atanh(x < -m ? -m : x > m ? m : x);
}

// ---- rounding, fma, ldexp, classification ----
template <class T> inline T trunc(T x) {
    return std::trunc(x);
}
template <class T> inline T round(T x) { // halfway cases away from zero
    return std::round(x);
}
template <class T> inline T round_even(T x) { // halfway cases to the even integer
    return std::nearbyint(x);
}
template <class T> inline T fma(T a, T b, T c) { // two roundings: lobe builds with -ffp-contract=off
    return a * b + c;
}
template <class T> inline T ldexp(T x, int32_t e) {
    return std::ldexp(x, e);
}
template <class T> inline bool isnan(T x) {
    return x != x;
}
template <class T> inline bool isinf(T x) {
    return std::fabs(x) == std::numeric_limits<T>::infinity();
}
// modf's fraction (the integer part is trunc): x - trunc(x) is exact; it takes x's sign, and is +-0
// for +-inf (where x - trunc(x) would be NaN)
template <class T> inline T modf_fract(T x) {
    return isinf(x) ? std::copysign(T(0), x) : std::copysign(x - std::trunc(x), x);
}
// frexp: the mantissa and the exponent (as a T, exact) of x = m * 2^e; 0, inf and NaN are their own
// mantissa with exponent 0
template <class T> inline T frexp_mant(T x) {
    if (x == T(0) || !std::isfinite(x)) return x;
    int e = 0;
    return std::frexp(x, &e);
}
template <class T> inline T frexp_exp(T x) {
    if (x == T(0) || !std::isfinite(x)) return T(0);
    int e = 0;
    std::frexp(x, &e);
    return T(e);
}

// ---- conversions, dynamic indexing, equality ----
template <class T> inline bool to_bool(T x) { // NaN -> true, as C++ and GLSL's bool(NaN)
    return x != T(0);
}
template <class T> inline T bool_to_float(bool b) {
    return b ? T(1) : T(0);
}
inline int32_t bool_to_int(bool b) {
    return b ? 1 : 0;
}
inline bool int_to_bool(int32_t i) {
    return i != 0;
}
template <class T> inline T int_to_float(int32_t i) {
    return static_cast<T>(i);
}
// v[i] and insert v[i] = x for a dynamic index: i clamped to [0, n - 1].
inline int clamp_index(int32_t i, int n) {
    return i < 0 ? 0 : i > n - 1 ? n - 1 : i;
}
// any() and all() of n bools (bvecN).
inline bool any_of(const bool* a, int n) {
    bool r = false;
    for (int k = 0; k < n; ++k) r = r || a[k];
    return r;
}
inline bool all_of(const bool* a, int n) {
    bool r = true;
    for (int k = 0; k < n; ++k) r = r && a[k];
    return r;
}
// Vector ==: true when every component is equal (float: IEEE ==, so -0 == 0 and NaN != NaN).
template <class T> inline bool all_equal(const T* a, const T* b, int n) {
    bool eq = true;
    for (int k = 0; k < n; ++k) eq = eq && a[k] == b[k];
    return eq;
}

// ---- geometric ops on n-component vectors (arrays), components in order x, y, z, w ----
template <class T> inline T dot(const T* a, const T* b, int n) {
    T s = a[0] * b[0];
    for (int k = 1; k < n; ++k) s += a[k] * b[k];
    return s;
}
template <class T> inline T length(const T* a, int n) {
    return std::sqrt(dot(a, a, n));
}
template <class T> inline T distance(const T* a, const T* b, int n) {
    T d[4] = {};
    for (int k = 0; k < n; ++k) d[k] = a[k] - b[k];
    return length(d, n);
}
// The power of two s with s * m in [1, 2) for a positive finite m (2^-126 or 2^-1022 at the top,
// where s * m < 4): from the exponent bits, so it is exact and the same in GLSL (lobe_normalize).
template <class T> inline T pow2_inverse_scale(T m) {
    if constexpr (sizeof(T) == 4) {
        const int32_t e = static_cast<int32_t>((std::bit_cast<uint32_t>(m) >> 23) & 0xffu);
        return std::bit_cast<float>(static_cast<uint32_t>(std::max(254 - e, 1)) << 23);
    } else {
        const int64_t e = static_cast<int64_t>((std::bit_cast<uint64_t>(m) >> 52) & 0x7ffu);
        return std::bit_cast<double>(static_cast<uint64_t>(std::max<int64_t>(2046 - e, 1)) << 52);
    }
}
template <class T> inline void normalize(const T* a, T* out, int n) {
    // Branch-free (selects only), so that loops over lanes vectorize. `direct`: dot(a, a) in
    // [2^-100, max], where every square that underflowed is below rounding; otherwise a is first
    // scaled by a power of two (exact: for an ordinary vector it would give the same bits).
    constexpr T kLow = T(7.888609052210118e-31); // 2^-100
    constexpr T kMax = std::numeric_limits<T>::max();
    const T l2 = dot(a, a, n);
    T m = T(0);
    for (int k = 0; k < n; ++k) m = std::fabs(a[k]) > m ? std::fabs(a[k]) : m;
    const bool direct = l2 >= kLow && l2 <= kMax;
    const bool ok = direct || (l2 == l2 && m > T(0) && m <= kMax); // not 0, no NaN, no inf
    const T s = direct ? T(1) : ok ? pow2_inverse_scale(m) : T(0);
    T c[4] = {};
    for (int k = 0; k < n; ++k) c[k] = a[k] * s;
    const T len = ok ? std::sqrt(direct ? l2 : dot(c, c, n)) : T(1);
    for (int k = 0; k < n; ++k) out[k] = ok ? c[k] / len : T(0);
}
template <class T> inline void cross(const T* a, const T* b, T* out) {
    T x = a[1] * b[2] - a[2] * b[1];
    T y = a[2] * b[0] - a[0] * b[2];
    T z = a[0] * b[1] - a[1] * b[0];
    out[0] = x, out[1] = y, out[2] = z;
}
// GLSL: I - 2 dot(N, I) N
template <class T> inline void reflect(const T* i, const T* nrm, T* out, int n) {
    T d = T(2) * dot(nrm, i, n);
    for (int k = 0; k < n; ++k) out[k] = i[k] - d * nrm[k];
}
// GLSL: k = 1 - eta^2 (1 - dot(N,I)^2); k < 0 -> 0, else eta I - (eta dot(N,I) + sqrt(k)) N
template <class T> inline void refract(const T* i, const T* nrm, T eta, T* out, int n) {
    T d = dot(nrm, i, n);
    T k = T(1) - eta * eta * (T(1) - d * d);
    if (k < T(0)) {
        for (int c = 0; c < n; ++c) out[c] = T(0);
        return;
    }
    T s = eta * d + std::sqrt(k);
    for (int c = 0; c < n; ++c) out[c] = eta * i[c] - s * nrm[c];
}
// GLSL: dot(Nref, I) < 0 ? N : -N
template <class T> inline void faceforward(const T* nrm, const T* i, const T* nref, T* out, int n) {
    bool keep = dot(nref, i, n) < T(0);
    for (int k = 0; k < n; ++k) out[k] = keep ? nrm[k] : -nrm[k];
}

} // namespace lobe::sem
