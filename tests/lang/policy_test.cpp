// The double policy is a reference: its arithmetic is double, so against an analytic oracle its
// error is only that of the program's float constants (lobe literals are float values, as in GLSL:
// the stdlib's PI and the quadrature weight pi/K are float-rounded, 5.5e-8 together), the same for
// every sample count, while the exact (float) policy's rounding error grows with the sample count.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lang/ir/eval.h"
#include "lang/pipeline.h"
#include "tests/lang/test_util.h"

namespace lobe {
namespace {

// Lambert (albedo rho) under a uniform environment of radiance L: the reflection equation's
// hemisphere integral gives rho * L at every point, whatever N and V (the cosine-distributed
// quadrature weights pi/K times the BRDF rho/pi sum to rho exactly).
double worst_relative_error(MathPolicy policy, int K) {
    auto c = test::compile_ok("");
    const MaterialDecl* mat = c->find_material("lambert");
    PipelineOptions po;
    po.reflection = {false, false, K};
    po.math = policy;
    Module m = prepare_material(c->lower(*mat), po).module;
    const double rho[3] = {0.8, 0.3, 0.55}, L[3] = {0.3, 0.4, 0.55};
    std::mt19937 rng(5);
    std::normal_distribution<double> n(0, 1);
    double worst = 0;
    for (int trial = 0; trial < 20; ++trial) {
        double v[3] = {n(rng), n(rng), n(rng)};
        double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        EvalInputs in;
        in.params = {Constant{Type::Vec3, {rho[0], rho[1], rho[2], 0}}};
        const Constant N{Type::Vec3, {v[0] / len, v[1] / len, v[2] / len, 0}};
        for (GlobalId g : {GlobalId::N, GlobalId::Ng}) in.globals[static_cast<int>(g)] = N;
        in.globals[static_cast<int>(GlobalId::V)] = N;
        in.globals[static_cast<int>(GlobalId::T)] = Constant{Type::Vec3, {1, 0, 0, 0}};
        in.globals[static_cast<int>(GlobalId::B)] = Constant{Type::Vec3, {0, 1, 0, 0}};
        in.globals[static_cast<int>(GlobalId::Environment)] = Constant{Type::Vec3, {L[0], L[1], L[2], 0}};
        EvalResult r = evaluate(m, in, policy);
        EXPECT_TRUE(r.ok) << r.error;
        for (int k = 0; k < 3; ++k) {
            // the oracle with the inputs as the module sees them (parameters and globals are float values)
            const double want = double(float(rho[k])) * double(float(L[k]));
            worst = std::max(worst, std::fabs(r.value.v[k] - want) / want);
        }
    }
    return worst;
}

TEST(DoublePolicy, LambertUnderAUniformSkyIsRhoTimesL) {
    const double d16 = worst_relative_error(MathPolicy::Double, 16);
    EXPECT_LT(d16, 6e-8);     // the float constants' representation error only
    for (int K : {256, 4096}) // ... whatever the sample count
        EXPECT_NEAR(worst_relative_error(MathPolicy::Double, K), d16, 1e-12) << K << " directions";
    const double e4096 = worst_relative_error(MathPolicy::Exact, 4096);
    EXPECT_LT(e4096, 1e-4);     // float rounding accumulated over 4096 samples
    EXPECT_GT(e4096, 10 * d16); // and the double policy is the better reference by far
}

} // namespace
} // namespace lobe
