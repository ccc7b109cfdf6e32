// The GLSL helpers of the hyperbolic functions, round, fma, ldexp, isnan, isinf, modf and frexp: each
// computes what the function of the same name in lang/ir/semantics.h defines. The CPU calls the C library for
// sinh..atanh; GLSL's built-ins for them are written by Mesa as exp/log formulas that cancel near 0
// (sinh(1e-5) off by 0.6 %), so the helpers use a short series where the formula cancels, the formula
// elsewhere, and a form that cannot overflow early near the top of the range. Their distance from the C
// library on llvmpipe (exp and log are not correctly rounded there) is measured in
// tests/gl/emit_hard_cases_test.cpp and listed in docs/glsl.md.
#include "lang/glsl/helper_def.h"

namespace lobe::glsl {

std::vector<HelperDef> hyperbolic_rounding_helpers() {
    return {
        {"lobe_sinh",
         HelperShape::Componentwise,
         1,
         R"(float lobe_sinh(float x) {
    // sinh(x) rounds to x for |x| < 2^-12 (NaN stays NaN); below 0.5 the Taylor series, where
    // (e^x - e^-x) / 2 cancels; from 88 on (e^(x/2))^2 / 2, as e^x alone overflows before sinh does
    float a = abs(x);
    if (!(a >= 0.000244140625)) return x;
    float r;
    if (a < 0.5) {
        float s = a * a;
        r = a + a * s * (0.166666667 + s * (0.00833333333 + s * (0.000198412698 + s * 0.00000275573192)));
    } else if (a < 88.0) {
        float e = exp(a);
        r = 0.5 * (e - 1.0 / e);
    } else {
        float e = exp(0.5 * a);
        r = (0.5 * e) * e;
    }
    return x < 0.0 ? -r : r;
}
)",
         nullptr,
         {}},
        {"lobe_cosh",
         HelperShape::Componentwise,
         1,
         R"(float lobe_cosh(float x) {
    // (e^x + e^-x) / 2; from 88 on (e^(x/2))^2 / 2 (NaN stays NaN)
    float a = abs(x);
    if (a < 88.0) {
        float e = exp(a);
        return 0.5 * (e + 1.0 / e);
    }
    float e = exp(0.5 * a);
    return (0.5 * e) * e;
}
)",
         nullptr,
         {}},
        {"lobe_tanh",
         HelperShape::Componentwise,
         1,
         R"(float lobe_tanh(float x) {
    // tanh rounds to +-1 beyond 9.02 (and is +-1 at +-inf, where sinh / cosh would be NaN)
    if (abs(x) > 9.5) return x < 0.0 ? -1.0 : 1.0;
    return lobe_sinh(x) / lobe_cosh(x);
}
)",
         nullptr,
         {{"lobe_sinh", 1}, {"lobe_cosh", 1}}},
        {"lobe_asinh",
         HelperShape::Componentwise,
         1,
         R"(float lobe_asinh(float x) {
    // asinh(x) rounds to x for |x| < 2^-12; below 0.125 the series, where log(x + sqrt(x^2 + 1))
    // cancels; from 2^62 on log(x) + log(2), as x * x overflows
    float a = abs(x);
    if (!(a >= 0.000244140625)) return x;
    float r;
    if (a < 0.125) {
        float s = a * a;
        r = a - a * s * (0.166666667 - s * (0.075 - s * 0.0446428571));
    } else if (a < 4.61168602e18) {
        r = log(a + sqrt(a * a + 1.0));
    } else {
        r = log(a) + 0.693147181;
    }
    return x < 0.0 ? -r : r;
}
)",
         nullptr,
         {}},
        {"lobe_acosh",
         HelperShape::Componentwise,
         1,
         R"(float lobe_acosh(float x) {
    // lobe: 0 for x < 1 (the argument raised to 1; NaN stays NaN). Below 1.0625 the series in d = x - 1
    // (exact), where log(x + sqrt(x^2 - 1)) takes the log of a value near 1; from 2^62 on log(x) + log(2)
    float c = x < 1.0 ? 1.0 : x;
    float d = c - 1.0;
    if (d < 0.0625)
        return sqrt(2.0 * d) * (1.0 - d * (0.0833333333 - d * (0.01875 - d * (0.00558035714 - d * 0.00189887153))));
    if (c < 4.61168602e18) return log(c + sqrt((c - 1.0) * (c + 1.0)));
    return log(c) + 0.693147181;
}
)",
         nullptr,
         {}},
        {"lobe_atanh",
         HelperShape::Componentwise,
         1,
         R"(float lobe_atanh(float x) {
    // lobe: the argument clamped to +-(1 - 2^-24), the largest float below 1 (not with clamp(): NaN stays
    // NaN); atanh(x) rounds to x for |x| < 2^-12; below 0.125 the series, where the logarithm cancels
    float c = x < -0.99999994 ? -0.99999994 : (x > 0.99999994 ? 0.99999994 : x);
    float a = abs(c);
    if (!(a >= 0.000244140625)) return c;
    float r;
    if (a < 0.125) {
        float s = a * a;
        r = a + a * s * (0.333333333 + s * (0.2 + s * (0.142857143 + s * 0.111111111)));
    } else {
        r = 0.5 * log((1.0 + a) / (1.0 - a));
    }
    return c < 0.0 ? -r : r;
}
)",
         nullptr,
         {}},
        {"lobe_round",
         HelperShape::Componentwise,
         1,
         R"(float lobe_round(float x) {
    // lobe: halfway cases away from zero (GLSL's round may go either way); x - trunc(x) is exact
    float t = trunc(x);
    if (abs(x - t) >= 0.5) return x < 0.0 ? t - 1.0 : t + 1.0;
    return t;
}
)",
         nullptr,
         {}},
        {"lobe_fma",
         HelperShape::Componentwise,
         3,
         R"(float lobe_fma(float a, float b, float c) {
    // lobe: a * b + c rounded twice (fma() may fuse, and is not in GLSL 3.30 or ES 3.00)
    return a * b + c;
}
)",
         nullptr,
         {}},
        {"lobe_ldexp",
         HelperShape::Fixed,
         2,
         R"(float lobe_ldexp(float x, int e) {
    // lobe: x * 2^e rounded once, +-inf on overflow (GLSL: undefined; ldexp() needs 4.00 or ES 3.10).
    // On the bits, so that a driver cannot regroup constant powers of two into 0 or inf (glsl330 and
    // essl300 have no precise: ldexp(inf, -300) gave 0): 0, inf and NaN are their own result; a
    // denormal x is normalized first; a result below the normal range is one multiplication by 2^-64,
    // which rounds once.
    uint b = floatBitsToUint(x);
    int ex = int((b >> 23) & 0xFFu);
    if (ex == 255 || (b & 0x7FFFFFFFu) == 0u) return x;
    int n = clamp(e, -400, 400);
    if (ex == 0) {
        b = floatBitsToUint(x * 16777216.0);
        ex = int((b >> 23) & 0xFFu);
        n -= 24;
    }
    n += ex;
    if (n >= 255) return uintBitsToFloat((b & 0x80000000u) | 0x7F800000u);
    if (n >= 1) return uintBitsToFloat((b & 0x807FFFFFu) | (uint(n) << 23));
    if (n < -63) return uintBitsToFloat(b & 0x80000000u);
    return uintBitsToFloat((b & 0x807FFFFFu) | (uint(n + 64) << 23)) * 5.42101086e-20;
}
)",
         nullptr,
         {}},
        {"lobe_isnan",
         HelperShape::Fixed,
         1,
         R"(bool lobe_isnan(float x) {
    // on the bits: a driver may fold isnan(x) and x != x to false
    return (floatBitsToUint(x) & 0x7FFFFFFFu) > 0x7F800000u;
}
)",
         nullptr,
         {}},
        {"lobe_isinf",
         HelperShape::Fixed,
         1,
         R"(bool lobe_isinf(float x) {
    return (floatBitsToUint(x) & 0x7FFFFFFFu) == 0x7F800000u;
}
)",
         nullptr,
         {}},
        {"lobe_modf",
         HelperShape::Componentwise,
         1,
         R"(float lobe_modf(float x) {
    // lobe: modf's fraction x - trunc(x) (exact) with the sign of x, +-0 for +-inf (GLSL: undefined)
    uint sign = floatBitsToUint(x) & 0x80000000u;
    if ((floatBitsToUint(x) & 0x7FFFFFFFu) == 0x7F800000u) return uintBitsToFloat(sign);
    return uintBitsToFloat((floatBitsToUint(x - trunc(x)) & 0x7FFFFFFFu) | sign);
}
)",
         nullptr,
         {}},
        {"lobe_frexp_mant",
         HelperShape::Componentwise,
         1,
         R"(float lobe_frexp_mant(float x) {
    // lobe: x = m * 2^e, 0.5 <= |m| < 1, on the bits (frexp() needs 4.00 or ES 3.10); 0, inf and NaN
    // are their own mantissa; a denormal is scaled by 2^24 first
    uint b = floatBitsToUint(x);
    uint ex = (b >> 23) & 0xFFu;
    if (ex == 0xFFu || (b & 0x7FFFFFFFu) == 0u) return x;
    if (ex == 0u) b = floatBitsToUint(x * 16777216.0);
    return uintBitsToFloat((b & 0x807FFFFFu) | 0x3F000000u);
}
)",
         nullptr,
         {}},
        {"lobe_frexp_exp",
         HelperShape::Componentwise,
         1,
         R"(float lobe_frexp_exp(float x) {
    // lobe: frexp's exponent, as a float; 0 for 0, inf and NaN
    uint b = floatBitsToUint(x);
    int ex = int((b >> 23) & 0xFFu);
    if (ex == 255 || (b & 0x7FFFFFFFu) == 0u) return 0.0;
    if (ex == 0) return float(int((floatBitsToUint(x * 16777216.0) >> 23) & 0xFFu) - 150);
    return float(ex - 126);
}
)",
         nullptr,
         {}},
    };
}

} // namespace lobe::glsl
