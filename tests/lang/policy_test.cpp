// The double policy is a reference: its arithmetic is double and a material lowered for it keeps
// its literals and builtin constants (the stdlib's PI, the quadrature weight pi/K) in double, so
// against an analytic oracle it is exact to within 1e-9 relative at every sample count, while the
// exact (float) policy's rounding error grows with the sample count. Parameters and shading inputs
// are float data in every policy (the oracle takes them as the module sees them).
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
    Module m = prepare_material(c->lower(*mat, policy), po).module;
    // float values, as parameters and shading inputs are in every policy
    const double rho[3] = {double(0.8f), double(0.3f), double(0.55f)}, L[3] = {double(0.3f), double(0.4f), double(0.55f)};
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
            const double want = rho[k] * L[k];
            worst = std::max(worst, std::fabs(r.value.v[k] - want) / want);
        }
    }
    return worst;
}

TEST(DoublePolicy, LambertUnderAUniformSkyIsRhoTimesL) {
    double worst_double = 0;
    for (int K : {1, 16, 256, 4096, 65536}) {
        const double d = worst_relative_error(MathPolicy::Double, K);
        EXPECT_LT(d, 1e-9) << K << " directions";
        worst_double = std::max(worst_double, d);
    }
    const double e4096 = worst_relative_error(MathPolicy::Exact, 4096);
    EXPECT_LT(e4096, 1e-4);                // float rounding accumulated over 4096 samples
    EXPECT_GT(e4096, 1000 * worst_double); // and the double policy is the better reference by far
}

// The white furnace: rho = 1 under a unit sky reflects exactly 1, in every environment scheme that
// is exact for Lambert (cosine, hammersley, and lobe, which is cosine for Lambert).
TEST(DoublePolicy, LambertFurnaceIsOne) {
    auto c = test::compile_ok("");
    const MaterialDecl* mat = c->find_material("lambert");
    for (EnvScheme scheme : {EnvScheme::Cosine, EnvScheme::Hammersley, EnvScheme::Lobe}) {
        PipelineOptions po;
        po.reflection = {false, false, 1024, scheme};
        po.math = MathPolicy::Double;
        Module m = prepare_material(c->lower(*mat, MathPolicy::Double), po).module;
        EvalInputs in;
        in.params = {Constant{Type::Vec3, {1, 1, 1, 0}}};
        const Constant N{Type::Vec3, {0, 0, 1, 0}};
        in.globals[static_cast<int>(GlobalId::N)] = in.globals[static_cast<int>(GlobalId::V)] = N;
        in.globals[static_cast<int>(GlobalId::T)] = Constant{Type::Vec3, {1, 0, 0, 0}};
        in.globals[static_cast<int>(GlobalId::B)] = Constant{Type::Vec3, {0, 1, 0, 0}};
        in.globals[static_cast<int>(GlobalId::Environment)] = Constant{Type::Vec3, {1, 1, 1, 0}};
        EvalResult r = evaluate(m, in, MathPolicy::Double);
        ASSERT_TRUE(r.ok) << r.error;
        EXPECT_NEAR(r.value.v[0], 1.0, 1e-9) << env_scheme_name(scheme);
    }
}

} // namespace
} // namespace lobe
