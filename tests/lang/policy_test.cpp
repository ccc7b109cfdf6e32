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
    const double rho[3] = {double(0.8f), double(0.3f), double(0.55f)},
                 L[3] = {double(0.3f), double(0.4f), double(0.55f)};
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

// Gauss-Legendre nodes and weights on [a, b] (Newton on the Legendre recurrence, as in Numerical
// Recipes' gauleg): exact for polynomials of degree 2n - 1.
void gauss_legendre(int n, double a, double b, std::vector<double>& x, std::vector<double>& w) {
    x.assign(n, 0), w.assign(n, 0);
    for (int i = 0; i < (n + 1) / 2; ++i) {
        double z = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 0;
        for (int it = 0; it < 100; ++it) {
            double p0 = 1, p1 = 0;
            for (int j = 1; j <= n; ++j) {
                const double p2 = p1;
                p1 = p0;
                p0 = ((2 * j - 1) * z * p1 - (j - 1) * p2) / j;
            }
            dp = n * (z * p0 - p1) / (z * z - 1);
            const double dz = p0 / dp;
            z -= dz;
            if (std::fabs(dz) < 1e-16) break;
        }
        const double m = (a + b) / 2, h = (b - a) / 2;
        x[i] = m - h * z, x[n - 1 - i] = m + h * z;
        w[i] = w[n - 1 - i] = 2 * h / ((1 - z * z) * dp * dp);
    }
}

// The Lambert sphere's image integral: a unit sphere of albedo rho under a directional light of
// irradiance E, seen from direction V at phase angle gamma to the light, sends toward the viewer
//   ∫ L_r (N·V)+ dA = rho/π · E · ∫ (N·L)+ (N·V)+ dΩ = rho/π · E · (2/3)(sin γ + (π − γ) cos γ).
// The material's reflection equation is evaluated in the double policy at Gauss-Legendre nodes of
// the lune where both cosines are positive (in coordinates about L × V the integrand is smooth
// there, so 24 x 24 nodes integrate it to rounding) and the sum is held to 1e-9 relative.
TEST(DoublePolicy, LambertSphereImageIntegral) {
    auto c = test::compile_ok("");
    const MaterialDecl* mat = c->find_material("lambert");
    PipelineOptions po;
    po.reflection = {false, true, 0};
    po.math = MathPolicy::Double;
    Module m = prepare_material(c->lower(*mat, MathPolicy::Double), po).module;
    const double rho = double(0.7f), E = double(2.5f);
    for (double gamma : {0.0, 0.3, M_PI / 2, 2.0, 3.0}) {
        // L = x, V in the xy plane at angle gamma; N = (sin t cos p, sin t sin p, cos t)
        const double Lv[3] = {1, 0, 0}, Vv[3] = {std::cos(gamma), std::sin(gamma), 0};
        std::vector<double> tx, tw, px, pw;
        gauss_legendre(24, 0, M_PI, tx, tw);
        gauss_legendre(24, gamma - M_PI / 2, M_PI / 2, px, pw);
        EvalInputs in;
        in.params = {Constant{Type::Vec3, {rho, rho, rho, 0}}};
        in.lights = {EvalLight{Constant{Type::Vec3, {Lv[0], Lv[1], Lv[2], 0}},
                               Constant{Type::Vec3, {E, E, E, 0}}, Constant::f(INFINITY)}};
        in.globals[static_cast<int>(GlobalId::V)] = Constant{Type::Vec3, {Vv[0], Vv[1], Vv[2], 0}};
        double sum = 0;
        for (int i = 0; i < 24; ++i)
            for (int j = 0; j < 24; ++j) {
                const double N[3] = {std::sin(tx[i]) * std::cos(px[j]), std::sin(tx[i]) * std::sin(px[j]),
                                     std::cos(tx[i])};
                const Constant Nc{Type::Vec3, {N[0], N[1], N[2], 0}};
                in.globals[static_cast<int>(GlobalId::N)] = in.globals[static_cast<int>(GlobalId::Ng)] = Nc;
                EvalResult r = evaluate(m, in, MathPolicy::Double);
                ASSERT_TRUE(r.ok) << r.error;
                const double ndv = N[0] * Vv[0] + N[1] * Vv[1] + N[2] * Vv[2];
                sum += tw[i] * pw[j] * std::sin(tx[i]) * r.value.v[0] * std::max(ndv, 0.0);
            }
        const double want =
            rho / M_PI * E * (2.0 / 3.0) * (std::sin(gamma) + (M_PI - gamma) * std::cos(gamma));
        EXPECT_NEAR(sum / want, 1.0, 1e-9) << "phase angle " << gamma;
    }
}

} // namespace
} // namespace lobe
