// The semantic cross-check of the GLSL helpers: every expression of tests/lang/hard_cases.h over every
// combination of the special values, emitted as a library-form material, run on llvmpipe with the inputs
// as uniforms (no compiler folds them), and compared with the reference evaluator.
//  - Exact (same bits, any NaN = any NaN) unless kBounds below allows some ULPs: llvmpipe's exp, log,
//    pow, sin, atan... are not correctly rounded.
//  - Exempt, by name: inputs that are denormal as floats, and denormal results llvmpipe gives as 0 (it
//    flushes them to zero, docs/gl.md), and
//    sin/cos/tan of |x| >= 2^16 (llvmpipe's argument reduction: finite, but unrelated to the true value).
//  - Never exempt: a NaN or an infinity where lobe defines a finite result.
#include "lang/pipeline.h"
#include "tests/gl/emit_util.h"
#include "tests/gl/gl_test_util.h"
#include "tests/lang/hard_cases.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>

namespace lobe::test {
namespace {

using glsl::Target;

struct Allowance {
    const char* expression;
    int64_t ulps;       // largest ULP distance allowed over the checked inputs
    bool nan_to_number; // lobe gives NaN, llvmpipe a number
    bool zero_sign;     // the results are zeros of opposite signs
};
// Measured on llvmpipe (Mesa 22.3.6, LLVM 15); docs/glsl.md explains them. The last four come from Mesa's
// value-changing simplifications, which lobe's folder refuses: a * 0 -> 0, a * b + a * c -> a * (b + c)
// (the expressions below share operands) and select(a < b, a, b) -> fmin.
constexpr Allowance kAllowances[] = {
    {"pow($a, $b)", 16, false, false}, // exp2(y * log2(x)): grows with |y log2(x)| (here up to 100)
    {"exp($a)", 1, false, false},
    {"exp2($a)", 2, false, false},
    {"log($a)", 1, false, false},
    {"log2($a)", 1, false, false},
    {"sin($a)", 1, false, false},
    {"cos($a)", 1, false, false},
    {"tan($a)", 2, false, false},
    {"asin($a)", 24, false, false}, // through atan(y, x); llvmpipe's asin is off by up to 2e-4
    {"acos($a)", 16, false, false},
    {"atan($a)", 64, false, false}, // llvmpipe's atan: about 4e-6 absolute error
    {"atan($a, $b)", 400, false,
     false}, // tiny quotients (3 / 1e30): llvmpipe's atan has ~2e-5 relative error
    // helpers_hyperbolic_rounding.cpp, through llvmpipe's exp and log
    {"sinh($a)", 1, false, false},
    {"cosh($a)", 1, false, false},
    {"tanh($a)", 1, false, false},
    {"asinh($a)", 2, false, false},
    {"acosh($a)", 1, false, false},
    {"dot(vec3($a, $b, $c), vec3($c, $a, $b))", 8, true, true}, // a*c + b*a: factored
    {"reflect(vec3($a, $b, $c), vec3(0.0, 1.0, 0.0)).y", 0, true, true},
    {"refract(vec3($a, $b, $c), vec3(0.0, 1.0, 0.0), 1.5).x", 0, true, true},
    {"$a < $b ? $a : $b", 0, false, true},
};

Allowance allowance(const std::string& expression) {
    for (const Allowance& a : kAllowances)
        if (expression == a.expression) return a;
    return {"", 0, false, false};
}

bool trig(const std::string& e) {
    return e == "sin($a)" || e == "cos($a)" || e == "tan($a)";
}

bool denormal(float x) {
    return x != 0.0f && std::fabs(x) < std::numeric_limits<float>::min();
}

struct Stats {
    int64_t max_ulps = 0;
    std::string worst;
    int checked = 0, exempt = 0, sign_of_zero = 0, nan_to_number = 0;
};

std::string show(float x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", double(x));
    return buf;
}

void cross_check(Target target) {
    ASSERT_TRUE(gl::test::require_context());
    std::vector<glm::vec3> points;
    for (double a : hard_case_values())
        for (double b : hard_case_values())
            for (double c : hard_case_values()) points.push_back({float(a), float(b), float(c)});
    std::map<std::string, Stats> all;
    for (const std::string& e : hard_case_expressions()) {
        SCOPED_TRACE(e + " on " + std::string(glsl::target_name(target)));
        const std::string source = hard_case_prelude() + abc_material("hc", substitute(e, "a", "b", "c"));
        std::string error;
        Module m = library_module(lower_material(source, "hc", &error), &error);
        ASSERT_TRUE(error.empty()) << error;
        glsl::LibraryShader lib = glsl::emit_library(m, {target, {}});
        ASSERT_EQ(lib.signature, "vec3 hc_surface(vec3 P)");
        std::vector<glm::vec3> got = run_on_llvmpipe(lib, points, &error);
        ASSERT_TRUE(error.empty()) << error;
        Stats& s = all[e];
        const Allowance allowed = allowance(e);
        for (size_t k = 0; k < points.size(); ++k) {
            const glm::vec3 p = points[k];
            const float want = evaluate_at(m, p).x, have = got[k].x;
            const std::string where = e + " at a=" + show(p.x) + " b=" + show(p.y) + " c=" + show(p.z) +
                                      ": lobe " + show(want) + ", llvmpipe " + show(have);
            if (denormal(p.x) || denormal(p.y) || denormal(p.z)) {
                ++s.exempt;
                continue;
            }
            if (std::isfinite(want)) {
                EXPECT_TRUE(std::isfinite(have)) << where;
            }
            if (denormal(want) && have == 0.0f) { // llvmpipe flushes a denormal result to zero too
                ++s.exempt;
                continue;
            }
            if (trig(e) && std::fabs(p.x) >= 65536.0f) {
                ++s.exempt;
                continue;
            }
            ++s.checked;
            if (same_bits(want, have)) continue;
            if (std::isnan(want) && !std::isnan(have)) {
                ++s.nan_to_number;
                if (!allowed.nan_to_number) ADD_FAILURE() << "a number for lobe's NaN: " << where;
                continue;
            }
            const int64_t d = ulp_distance(want, have);
            if (d == 0) {
                ++s.sign_of_zero;
                if (!allowed.zero_sign) ADD_FAILURE() << "sign of zero differs: " << where;
                continue;
            }
            if (d > s.max_ulps) s.max_ulps = d, s.worst = where;
            if (d > allowed.ulps)
                ADD_FAILURE() << where << " (" << d << " ulps, allowed " << allowed.ulps << ")";
        }
    }
    std::printf("%-56s %7s %6s %5s %4s %5s\n", "expression", "checked", "exempt", "ulps", "+-0", "NaN->");
    for (const auto& [e, s] : all)
        std::printf("%-56s %7d %6d %5lld %4d %5d  %s\n", e.c_str(), s.checked, s.exempt,
                    (long long)s.max_ulps, s.sign_of_zero, s.nan_to_number, s.worst.c_str());
}

TEST(GlEmitHardCases, Glsl450MatchesTheEvaluator) {
    cross_check(Target::Glsl450);
}

TEST(GlEmitHardCases, Essl300MatchesTheEvaluator) {
    cross_check(Target::Essl300);
}

} // namespace
} // namespace lobe::test
