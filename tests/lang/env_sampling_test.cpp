// The environment integral's sampling schemes (lang/passes/reflection.h) against analytic oracles,
// in the double policy so that the measured error is the estimator's, not float rounding:
//   - Lambert under a uniform sky ("furnace"): L_r = rho · L_env exactly;
//   - the exactly normalized Blinn-Phong lobe and the normalized Phong lobe, seen at normal incidence
//     under a uniform sky: directional albedo exactly 1 (stdlib/common.lobe), so L_r = ks · L_env.
// Convergence is measured as the RMS error over seeds (random, stratified) or over sample counts
// (deterministic schemes), and the fitted slope of log error against log N is held to theory:
// random -0.5, stratified -1.0 (a smooth integrand in two dimensions), within +-0.1.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lang/ir/eval.h"
#include "lang/passes/reflection.h"
#include "lang/pipeline.h"
#include "tests/lang/test_util.h"

namespace lobe {
namespace {

Constant vec3(double x, double y, double z) {
    return Constant{Type::Vec3, {x, y, z, 0}};
}

struct Case {
    std::string material = "lambert";
    std::vector<Constant> params; // empty: defaults
    Constant V = vec3(0, 0, 1);
};

// The environment term alone (no lights, no ambient) for a unit sky, at N = (0, 0, 1).
Module environment_module(const Case& s, EnvScheme scheme, int K, int seed) {
    static auto c = test::compile_ok("");
    const MaterialDecl* mat = c->find_material(s.material);
    EXPECT_NE(mat, nullptr) << s.material;
    PipelineOptions po;
    po.reflection.ambient = po.reflection.lights = false;
    po.reflection.env_samples = K;
    po.reflection.env_scheme = scheme;
    po.reflection.env_seed = seed;
    po.math = MathPolicy::Double;
    return prepare_material(c->lower(*mat), po).module;
}

double estimate(const Case& s, EnvScheme scheme, int K, int seed = 1) {
    Module m = environment_module(s, scheme, K, seed);
    EvalInputs in;
    in.params = s.params;
    in.globals[static_cast<int>(GlobalId::N)] = in.globals[static_cast<int>(GlobalId::Ng)] = vec3(0, 0, 1);
    in.globals[static_cast<int>(GlobalId::V)] = s.V;
    in.globals[static_cast<int>(GlobalId::T)] = vec3(1, 0, 0);
    in.globals[static_cast<int>(GlobalId::B)] = vec3(0, 1, 0);
    in.globals[static_cast<int>(GlobalId::Environment)] = vec3(1, 1, 1);
    EvalResult r = evaluate(m, in, MathPolicy::Double);
    EXPECT_TRUE(r.ok) << r.error;
    return r.value.v[0];
}

// RMS error against `exact` over `seeds` seeds (1 seed for deterministic schemes).
double rms_error(const Case& s, EnvScheme scheme, int K, double exact, int seeds) {
    double sum = 0;
    for (int i = 0; i < seeds; ++i) {
        const double e = estimate(s, scheme, K, 1 + 7919 * i) - exact;
        sum += e * e;
    }
    return std::sqrt(sum / seeds);
}

// Least-squares slope of log(error) against log(N).
double slope(const std::vector<int>& Ns, const std::vector<double>& err) {
    double mx = 0, my = 0;
    for (size_t i = 0; i < Ns.size(); ++i) mx += std::log(Ns[i]), my += std::log(err[i]);
    mx /= Ns.size(), my /= Ns.size();
    double sxy = 0, sxx = 0;
    for (size_t i = 0; i < Ns.size(); ++i) {
        const double dx = std::log(Ns[i]) - mx;
        sxy += dx * (std::log(err[i]) - my), sxx += dx * dx;
    }
    return sxy / sxx;
}

Case lambert() {
    return {"lambert", {vec3(0.8, 0.8, 0.8)}, vec3(0, 0, 1)};
}
// kd = 0, ks = 1: only the lobe, whose albedo at normal incidence is exactly 1
Case blinn_exact(double n) {
    return {"blinn_phong_exact", {vec3(0, 0, 0), vec3(1, 1, 1), Constant::f(n)}};
}
Case phong_normalized(double n) {
    return {"phong_normalized", {vec3(0, 0, 0), vec3(1, 1, 1), Constant::f(n)}};
}

TEST(EnvSampling, SchemeNamesRoundTrip) {
    for (const std::string& name : env_scheme_list()) {
        auto s = env_scheme_from_name(name);
        ASSERT_TRUE(s) << name;
        EXPECT_EQ(env_scheme_name(*s), name);
        EXPECT_FALSE(env_scheme_doc(*s).empty());
    }
    EXPECT_FALSE(env_scheme_from_name("spiral"));
}

TEST(EnvSampling, CosineAndHammersleyAreExactForLambert) {
    // cosine: pdf = cos/pi, so every term is rho exactly; Hammersley: the uniform estimator's
    // integrand is linear in u1 = cos(theta) and u1 is the midpoint rule, exact for linear functions
    for (int K : {1, 7, 64, 1000}) {
        EXPECT_NEAR(estimate(lambert(), EnvScheme::Cosine, K), 0.8, 1e-6) << K;
        EXPECT_NEAR(estimate(lambert(), EnvScheme::Hammersley, K), 0.8, 1e-6) << K;
    }
}

TEST(EnvSampling, LobeFallsBackToCosineWithoutSamplingFunctions) {
    auto c = test::compile_ok("");
    Module lam = c->lower(*c->find_material("lambert"));
    Module bp = c->lower(*c->find_material("blinn_phong"));
    EXPECT_EQ(lam.sample_fn, -1);
    EXPECT_EQ(effective_env_scheme(lam, EnvScheme::Lobe), EnvScheme::Cosine);
    EXPECT_GE(bp.sample_fn, 0);
    EXPECT_GE(bp.pdf_fn, 0);
    EXPECT_EQ(effective_env_scheme(bp, EnvScheme::Lobe), EnvScheme::Lobe);
    EXPECT_NEAR(estimate(lambert(), EnvScheme::Lobe, 64), 0.8, 1e-6);
}

// A seeded scheme's RMS error over 48 seeds falls with every N and at the rate theory gives, on a
// Lambert furnace and on an n = 20 lobe.
void expect_convergence(EnvScheme scheme, double theory) {
    const std::vector<int> Ns = {16, 64, 256, 1024};
    for (const Case& s : {lambert(), blinn_exact(20)}) {
        const double exact = s.material == "lambert" ? 0.8 : 1.0;
        std::vector<double> err;
        for (int K : Ns) err.push_back(rms_error(s, scheme, K, exact, 48));
        for (size_t i = 1; i < err.size(); ++i) EXPECT_LT(err[i], err[i - 1]) << s.material << " N=" << Ns[i];
        EXPECT_NEAR(slope(Ns, err), theory, 0.1) << s.material;
    }
}

TEST(EnvSampling, RandomConvergesAtTheMonteCarloRate) {
    expect_convergence(EnvScheme::Random, -0.5);
}

TEST(EnvSampling, StratifiedConvergesAtNToTheMinusOne) {
    expect_convergence(EnvScheme::Stratified, -1.0); // a smooth integrand in two dimensions
}

TEST(EnvSampling, DeterministicSchemesConvergeOnAGlossyLobe) {
    const std::vector<int> Ns = {64, 256, 1024, 4096};
    for (EnvScheme scheme : {EnvScheme::Hammersley, EnvScheme::Cosine}) {
        std::vector<double> err;
        for (int K : Ns) err.push_back(std::fabs(estimate(blinn_exact(20), scheme, K) - 1.0));
        for (size_t i = 1; i < err.size(); ++i)
            EXPECT_LT(err[i], err[i - 1]) << env_scheme_name(scheme) << " N=" << Ns[i];
        EXPECT_LT(slope(Ns, err), -0.9) << env_scheme_name(scheme); // quasi-Monte Carlo: about N^-1 or better
    }
}

TEST(EnvSampling, LobeSamplingFindsANarrowLobe) {
    // n = 400: 64 cosine directions miss the lobe (the blotches of docs/accuracy.md); half of them
    // drawn from the lobe itself, weighed by the balance heuristic, land within 1 %
    for (const Case& s : {blinn_exact(400), phong_normalized(400)}) {
        const double lobe = std::fabs(estimate(s, EnvScheme::Lobe, 64) - 1.0);
        const double cosine = std::fabs(estimate(s, EnvScheme::Cosine, 64) - 1.0);
        EXPECT_LT(lobe, 0.01) << s.material;
        EXPECT_GT(cosine, 10 * lobe) << s.material;
        EXPECT_LT(std::fabs(estimate(s, EnvScheme::Lobe, 4096) - 1.0), 1e-4) << s.material;
    }
}

TEST(EnvSampling, LobeSamplingIsUnbiasedAtObliqueViews) {
    // away from normal incidence there is no closed form: the lobe estimate at 4096 directions must
    // agree with a 65536-direction Hammersley estimate of the same integral
    const double s = std::sqrt(0.5);
    for (Case setup : {blinn_exact(40), phong_normalized(40)}) {
        setup.params[0] = vec3(0.3, 0.3, 0.3); // a diffuse part too: the cosine half carries it
        setup.V = vec3(s, 0, s);
        const double ref = estimate(setup, EnvScheme::Hammersley, 65536);
        EXPECT_NEAR(estimate(setup, EnvScheme::Lobe, 4096), ref, 2e-4 * ref) << setup.material;
    }
}

TEST(EnvSampling, StdlibSamplingDensitiesIntegrateToOne) {
    // pdf_brdf over the sphere by a 2048 x 16 midpoint rule in (cos theta, phi): 1 wherever the
    // sampled directions all lie in the lobe's half space (Phong around the mirror direction; Blinn
    // at normal incidence, where V.H > 0 for every H of the upper hemisphere)
    auto c = test::compile_ok("");
    for (const char* name : {"phong_normalized", "blinn_phong_exact", "blinn_phong", "phong"}) {
        Module m = c->lower(*c->find_material(name));
        ASSERT_GE(m.pdf_fn, 0) << name;
        m.entry = m.pdf_fn;
        EvalInputs in;
        in.params = {vec3(0.5, 0.5, 0.5), vec3(0.5, 0.5, 0.5), Constant::f(30)};
        double sum = 0;
        const int nz = 2048, nphi = 16; // every lobe here is symmetric about N: phi needs few points
        for (int i = 0; i < nz; ++i)
            for (int j = 0; j < nphi; ++j) {
                const double z = -1 + 2 * (i + 0.5) / nz, phi = 2 * M_PI * (j + 0.5) / nphi;
                const double r = std::sqrt(1 - z * z);
                in.args = {vec3(r * std::cos(phi), r * std::sin(phi), z), vec3(0, 0, 1), vec3(0, 0, 1)};
                EvalResult e = evaluate(m, in, MathPolicy::Double);
                ASSERT_TRUE(e.ok) << e.error;
                sum += e.value.v[0];
            }
        EXPECT_NEAR(sum * (2.0 / nz) * (2 * M_PI / nphi), 1.0, 1e-3) << name;
    }
}

} // namespace
} // namespace lobe
