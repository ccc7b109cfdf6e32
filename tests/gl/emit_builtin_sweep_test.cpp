// The hyperbolic, rounding, fma and ldexp builtins on llvmpipe over ordinary ranges (the hard-case
// cross-check, emit_hard_cases_test.cpp, covers their special values): the helpers built on llvmpipe's
// exp and log stay within the ULP allowance the differential tester uses for them
// (lang/testgen/gl_tolerance.h, docs/glsl.md); trunc, round, roundEven, fma and ldexp are bit-exact.
#include "lang/pipeline.h"
#include "lang/testgen/gl_tolerance.h"
#include "tests/gl/emit_util.h"
#include "tests/gl/gl_test_util.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace lobe::test {
namespace {

using glsl::Target;

struct Sweep {
    const char* expression; // of a, b, c = P.x, P.y, P.z
    Op op;                  // whose allowance applies (0 ulps: bit-exact)
    double lo, hi;          // a uniform in [lo, hi] (b and c in [-10, 10], b scaled for ldexp)
    bool log_scale;         // |a| log-uniform in [lo, hi] with a random sign
};
constexpr Sweep kSweeps[] = {
    {"sinh(a)", Op::Sinh, -12, 12, false},
    {"sinh(a)", Op::Sinh, 1e-6, 89, true},
    {"cosh(a)", Op::Cosh, -12, 12, false},
    {"cosh(a)", Op::Cosh, 1e-6, 89, true},
    {"tanh(a)", Op::Tanh, -12, 12, false},
    {"tanh(a)", Op::Tanh, 1e-6, 12, true},
    {"asinh(a)", Op::Asinh, -100, 100, false},
    {"asinh(a)", Op::Asinh, 1e-6, 1e30, true},
    {"acosh(a)", Op::Acosh, 1, 100, false},
    {"acosh(a)", Op::Acosh, 1, 1e30, true},
    {"acosh(1.0 + a)", Op::Acosh, 1e-7, 1, true}, // near 1, where acosh grows as sqrt(2 (x - 1))
    {"atanh(a)", Op::Atanh, -1, 1, false},
    {"atanh(a)", Op::Atanh, 1e-6, 1, true},
    {"atanh(1.0 - abs(a))", Op::Atanh, 6e-8, 1, true}, // near 1, where (1 + x) / (1 - x) is large
    {"trunc(a)", Op::Trunc, -100, 100, false},
    {"round(a * 0.5) * 2.0", Op::Round, -100, 100, false},
    {"roundEven(a)", Op::RoundEven, -100, 100, false},
    {"fma(a, b, c)", Op::Fma, -10, 10, false},
    {"ldexp(a, int(b * 14.0))", Op::Ldexp, -10, 10, false},
};

void sweep(Target target) {
    ASSERT_TRUE(gl::test::require_context());
    std::mt19937 rng(12);
    std::printf("%-26s %-16s %8s %6s  worst\n", "expression", "range", "points", "ulps");
    for (const Sweep& s : kSweeps) {
        SCOPED_TRACE(std::string(s.expression) + " on " + std::string(glsl::target_name(target)));
        std::uniform_real_distribution<double> u(0, 1), bc(-10, 10);
        std::vector<glm::vec3> points;
        for (int k = 0; k < 2048; ++k) {
            double a = s.lo + (s.hi - s.lo) * u(rng);
            if (s.log_scale)
                a = (u(rng) < 0.5 ? -1 : 1) * std::exp(std::log(s.lo) + (std::log(s.hi / s.lo)) * u(rng));
            if (s.op == Op::Round || s.op == Op::RoundEven) a = std::round(a * 4) / 4; // halfway cases too
            points.push_back({float(a), float(bc(rng)), float(bc(rng))});
        }
        const std::string source = abc_material("sw", s.expression);
        std::string error;
        Module m = library_module(lower_material(source, "sw", &error), &error);
        ASSERT_TRUE(error.empty()) << error;
        glsl::LibraryShader lib = glsl::emit_library(m, {target, {}});
        std::vector<glm::vec3> got = run_on_llvmpipe(lib, points, &error);
        ASSERT_TRUE(error.empty()) << error;
        const int64_t allowed = testgen::gl_op_allowance(s.op);
        int64_t worst = 0;
        std::string where;
        for (size_t k = 0; k < points.size(); ++k) {
            const float want = evaluate_at(m, points[k]).x, have = got[k].x;
            if (want != 0 && std::fabs(want) < std::numeric_limits<float>::min() && have == 0)
                continue; // FTZ
            const int64_t d = ulp_distance(want, have);
            if (d > worst)
                worst = d, where = "a=" + std::to_string(points[k].x) + " b=" + std::to_string(points[k].y);
        }
        char range[40];
        std::snprintf(range, sizeof range, "%s[%g, %g]", s.log_scale ? "log " : "", s.lo, s.hi);
        std::printf("%-26s %-16s %8zu %6lld  %s\n", s.expression, range, points.size(), (long long)worst,
                    where.c_str());
        EXPECT_LE(worst, allowed) << "worst at " << where;
    }
}

TEST(GlEmitBuiltinSweep, Glsl450WithinTheAllowances) {
    sweep(Target::Glsl450);
}

TEST(GlEmitBuiltinSweep, Essl300WithinTheAllowances) {
    sweep(Target::Essl300);
}

} // namespace
} // namespace lobe::test
