// The microfacet stdlib (stdlib/microfacet.lobe, stdlib/disney.lobe and the materials built on them)
// against analytic oracles, evaluated by the reference evaluator in the double policy, so that what is
// measured is the formula and the quadrature, not float rounding (the literals are float-rounded in
// every policy: a relative 6e-8 that no tolerance here comes near):
//   - every NDF is normalized: ∫ D(h) (N·h) dω_h = 1, isotropic and anisotropic, several widths;
//   - Smith G1 with its own D passes the "weak white furnace" (Heitz 2014):
//     G1(ω) ∫ D(h) max(ω·h, 0) dω_h = N·ω, and G1, G2 match their closed forms;
//   - exact Fresnel: ((η − 1)/(η + 1))² at normal incidence (= Schlick's f0), 1 at grazing;
//   - every new BRDF is reciprocal, f(L, V) = f(V, L), at 128 random pairs in random frames;
//   - white furnace: directional albedo ≤ 1 (+ quadrature tolerance) for every energy-conserving model,
//     = ρ for Oren-Nayar at σ = 0, and the quadrature itself is checked against the exact albedos of
//     shared/oracles/albedo_tables.txt (normalized Phong and exactly normalized Blinn-Phong lobes).
//
// Quadrature over directions (h or L) uses s = ln tan θ: the midpoint rule in s and in φ. The
// integrands are smooth and decay exponentially in |s| at both ends, so the rule converges
// geometrically; each tolerance below is at least 10 times the difference between the grid used and
// one twice as fine (QuadratureConverges measures it).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "lang/ir/eval.h"
#include "tests/lang/test_util.h"

namespace lobe {
namespace {

struct Vec {
    double x, y, z;
};
Vec operator+(Vec a, Vec b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
Vec operator*(double s, Vec a) {
    return {s * a.x, s * a.y, s * a.z};
}
double dot(Vec a, Vec b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
Vec cross(Vec a, Vec b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec unit(Vec a) {
    return (1 / std::sqrt(dot(a, a))) * a;
}
Constant konst(Vec a) {
    return Constant{Type::Vec3, {a.x, a.y, a.z, 0}};
}
Constant rgb(double v) {
    return Constant::splat(Type::Vec3, v);
}

// An orthonormal shading frame; directions are given in it by (sin θ cos φ, sin θ sin φ, cos θ).
struct Frame {
    Vec T{1, 0, 0}, B{0, 1, 0}, N{0, 0, 1};
    Vec dir(double theta, double phi) const {
        return (std::sin(theta) * std::cos(phi)) * T + (std::sin(theta) * std::sin(phi)) * B +
               std::cos(theta) * N;
    }
};

using Params = std::map<std::string, Constant>;

// Probes: one brdf-form material per library function, returning its value in every channel.
// `L` carries the function's vector argument (h or ω); N, T, B are the globals.
const char* kProbes = R"(
material p_ggx_d { param float a = 0.5; color brdf(vec3 L, vec3 V, vec3 N) { return color(ggx_d(dot(N, L), a)); } }
material p_beckmann_d { param float a = 0.5; color brdf(vec3 L, vec3 V, vec3 N) { return color(beckmann_d(dot(N, L), a)); } }
material p_gtr1_d { param float a = 0.5; color brdf(vec3 L, vec3 V, vec3 N) { return color(gtr1_d(dot(N, L), a)); } }
material p_ggx_d_aniso {
    param float ax = 0.5; param float ay = 0.5;
    color brdf(vec3 L, vec3 V, vec3 N) { return color(ggx_d_aniso(L, N, T, B, ax, ay)); }
}
material p_beckmann_d_aniso {
    param float ax = 0.5; param float ay = 0.5;
    color brdf(vec3 L, vec3 V, vec3 N) { return color(beckmann_d_aniso(L, N, T, B, ax, ay)); }
}
material p_ggx_g1 { param float a = 0.5; color brdf(vec3 L, vec3 V, vec3 N) { return color(ggx_smith_g1(dot(N, L), a)); } }
material p_beckmann_g1 { param float a = 0.5; color brdf(vec3 L, vec3 V, vec3 N) { return color(beckmann_smith_g1(dot(N, L), a)); } }
material p_ggx_g1_aniso {
    param float ax = 0.5; param float ay = 0.5;
    color brdf(vec3 L, vec3 V, vec3 N) { return color(ggx_smith_g1_aniso(L, N, T, B, ax, ay)); }
}
material p_beckmann_g1_aniso {
    param float ax = 0.5; param float ay = 0.5;
    color brdf(vec3 L, vec3 V, vec3 N) { return color(beckmann_smith_g1_aniso(L, N, T, B, ax, ay)); }
}
material p_ggx_g2 {
    param float a = 0.5;
    color brdf(vec3 L, vec3 V, vec3 N) {
        float nl = dot(N, L);
        float nv = dot(N, V);
        float g1l = ggx_smith_g1(nl, a);
        float g1v = ggx_smith_g1(nv, a);
        // separable, correlated from the G1s, and the visibility form times 4 N·L N·V
        return color(smith_g2_separable(g1l, g1v), smith_g2_correlated(g1l, g1v),
                     ggx_visibility_correlated(nl, nv, a) * 4.0 * nl * nv);
    }
}
material p_walter { param float a = 0.5; color brdf(vec3 L, vec3 V, vec3 N) { return color(walter_ggx_lobe(L, V, N, a)); } }
material p_ct { param float a = 0.5; color brdf(vec3 L, vec3 V, vec3 N) { return color(cook_torrance_lobe(L, V, N, a)); } }
material p_ct_g {
    color brdf(vec3 L, vec3 V, vec3 N) {
        vec3 H = half_vector(L, V);
        return color(cook_torrance_g(dot(N, L), dot(N, V), dot(N, H), dot(V, H)));
    }
}
material p_fresnel {
    param float eta = 1.5;
    color brdf(vec3 L, vec3 V, vec3 N) {
        float c = dot(N, L);
        return color(fresnel_dielectric(c, eta), schlick_fresnel(c, f0_from_ior(eta)), 0.0);
    }
}
)";

class Probes {
  public:
    Probes() : comp_(test::compile_ok(kProbes)) {}

    // The material's brdf(L, V, N) in the double policy (the red channel unless asked otherwise).
    Constant eval(const std::string& material, const Params& params, Vec L, Vec V, const Frame& f = {}) {
        Module& m = module(material);
        EvalInputs in;
        for (const IrParam& p : m.params) {
            auto it = params.find(p.name);
            in.params.push_back(it == params.end() ? p.def : it->second);
        }
        for (const auto& [name, v] : params) {
            bool found = false;
            for (const IrParam& p : m.params) found = found || p.name == name;
            EXPECT_TRUE(found) << material << " has no parameter " << name;
        }
        auto g = [](GlobalId id) { return static_cast<size_t>(id); };
        in.globals[g(GlobalId::N)] = in.globals[g(GlobalId::Ng)] = konst(f.N);
        in.globals[g(GlobalId::V)] = konst(V);
        in.globals[g(GlobalId::T)] = konst(f.T);
        in.globals[g(GlobalId::B)] = konst(f.B);
        in.args = {konst(L), konst(V), konst(f.N)};
        const EvalResult r = evaluate(m, in, MathPolicy::Double);
        EXPECT_TRUE(r.ok) << material << ": " << r.error;
        return r.value;
    }
    double value(const std::string& material, const Params& params, Vec L, Vec V, const Frame& f = {}) {
        return eval(material, params, L, V, f).v[0];
    }

    // The material's sample_brdf(u, V, N) (which = Sample) or pdf_brdf(L, V, N) (Pdf) in the double policy.
    enum Fn { Sample, Pdf };
    Constant eval_fn(const std::string& material, Fn which, const Params& params, const Constant& first,
                     Vec V, const Frame& f = {}) {
        Module m = module(material);
        m.entry = which == Sample ? m.sample_fn : m.pdf_fn;
        EXPECT_GE(m.entry, 0) << material;
        EvalInputs in;
        for (const IrParam& p : m.params) {
            auto it = params.find(p.name);
            in.params.push_back(it == params.end() ? p.def : it->second);
        }
        auto g = [](GlobalId id) { return static_cast<size_t>(id); };
        in.globals[g(GlobalId::N)] = in.globals[g(GlobalId::Ng)] = konst(f.N);
        in.globals[g(GlobalId::V)] = konst(V);
        in.globals[g(GlobalId::T)] = konst(f.T);
        in.globals[g(GlobalId::B)] = konst(f.B);
        in.args = {first, konst(V), konst(f.N)};
        const EvalResult r = evaluate(m, in, MathPolicy::Double);
        EXPECT_TRUE(r.ok) << material << ": " << r.error;
        return r.value;
    }

  private:
    Module& module(const std::string& name) {
        auto it = modules_.find(name);
        if (it != modules_.end()) return it->second;
        const MaterialDecl* d = comp_->find_material(name);
        EXPECT_NE(d, nullptr) << name;
        Module m = comp_->lower(*d);
        m.math = MathPolicy::Double;
        return modules_.emplace(name, std::move(m)).first->second;
    }
    std::unique_ptr<Compilation> comp_;
    std::map<std::string, Module> modules_;
};

Probes& probes() {
    static Probes p;
    return p;
}

Params P(std::initializer_list<std::pair<const std::string, double>> l) {
    Params out;
    for (const auto& [k, v] : l) out[k] = Constant::f(v);
    return out;
}

// ∫ g(ω) dω over the hemisphere around f.N by the midpoint rule in s = ln tan θ ∈ [ln(lo), ln(hi)] and
// φ ∈ [0, 2π): dω = sin θ dθ dφ, dθ = sin θ cos θ ds.
// `even`: g is even in φ (symmetric about the T–N plane), so φ ∈ [0, π) is enough: the midpoint rule
// there with nphi points equals the full-circle one with 2 nphi.
template <class G> double hemisphere(G g, double lo, double hi, int ns, int nphi, bool even = false) {
    const Frame f;
    const double s0 = std::log(lo), ds = (std::log(hi) - s0) / ns, dphi = (even ? M_PI : 2 * M_PI) / nphi;
    double sum = 0;
    for (int i = 0; i < ns; ++i) {
        const double theta = std::atan(std::exp(s0 + (i + 0.5) * ds));
        const double w = std::sin(theta) * std::sin(theta) * std::cos(theta) * ds * dphi;
        for (int j = 0; j < nphi; ++j) sum += w * g(f.dir(theta, (j + 0.5) * dphi));
    }
    return even ? 2 * sum : sum;
}

// ∫ D(h) (N·h) dω_h for an NDF probe, over tan θ from 1e-5 α_min to 1e5 / α_min: the tails beyond
// hold less than 1e-9 of the integral for GGX (D ~ tan⁻⁴), less for Beckmann and GTR1's c² tail.
double ndf_integral(const std::string& probe, const Params& params, double amin, int ns, int nphi) {
    return hemisphere(
        [&](Vec h) {
            return probes().value(probe, params, h, {0, 0, 1}) * h.z;
        },
        1e-5 * amin, 1e5 / amin, ns, nphi, true);
}

TEST(Microfacet, IsotropicNdfsAreNormalized) {
    for (double a : {0.05, 0.2, 0.5, 1.0}) {
        EXPECT_NEAR(ndf_integral("p_ggx_d", P({{"a", a}}), a, 800, 1), 1.0, 1e-6) << "GGX α = " << a;
        EXPECT_NEAR(ndf_integral("p_beckmann_d", P({{"a", a}}), a, 800, 1), 1.0, 1e-6)
            << "Beckmann α = " << a;
    }
    for (double a : {0.001, 0.01, 0.1, 0.5}) // GTR1, Disney's clearcoat: α in (0, 1)
        EXPECT_NEAR(ndf_integral("p_gtr1_d", P({{"a", a}}), a, 800, 1), 1.0, 1e-6) << "GTR1 α = " << a;
}

TEST(Microfacet, AnisotropicNdfsAreNormalized) {
    // D is even in φ; its φ-marginal is ax ay / (2π (ay² cos²φ + ax² sin²φ)) for both NDFs, peaked within
    // about min/max α of φ = 0 or π/2: 10:1 needs 64 points on the half circle for 1e-6
    for (auto [ax, ay] : {std::pair{0.1, 0.5}, {0.5, 0.1}, {0.3, 0.3}, {1.0, 0.1}}) {
        const Params p = P({{"ax", ax}, {"ay", ay}});
        const double amin = std::min(ax, ay);
        EXPECT_NEAR(ndf_integral("p_ggx_d_aniso", p, amin, 400, 64), 1.0, 1e-5) << ax << " " << ay;
        EXPECT_NEAR(ndf_integral("p_beckmann_d_aniso", p, amin, 400, 64), 1.0, 1e-5) << ax << " " << ay;
    }
}

TEST(Microfacet, AnisotropicFormsReduceToTheIsotropicOnes) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    for (int k = 0; k < 50; ++k) {
        const double a = 0.02 + u(rng), theta = u(rng) * 1.5, phi = u(rng) * 6.28;
        const Vec w = Frame{}.dir(theta, phi);
        const Params iso = P({{"a", a}}), aniso = P({{"ax", a}, {"ay", a}});
        auto rel = [](double x, double y) { return std::fabs(x - y) / std::max(std::fabs(y), 1e-300); };
        EXPECT_LT(rel(probes().value("p_ggx_d_aniso", aniso, w, w), probes().value("p_ggx_d", iso, w, w)),
                  1e-9);
        EXPECT_LT(
            rel(probes().value("p_beckmann_d_aniso", aniso, w, w), probes().value("p_beckmann_d", iso, w, w)),
            1e-9);
        EXPECT_LT(rel(probes().value("p_ggx_g1_aniso", aniso, w, w), probes().value("p_ggx_g1", iso, w, w)),
                  1e-9);
        EXPECT_LT(rel(probes().value("p_beckmann_g1_aniso", aniso, w, w),
                      probes().value("p_beckmann_g1", iso, w, w)),
                  1e-9);
    }
}

// Smith's Λ in closed form (Heitz 2014), a = 1 / (α tan θ).
double lambda_ggx(double c, double alpha) {
    const double t2 = (1 - c * c) / (c * c);
    return (-1 + std::sqrt(1 + alpha * alpha * t2)) / 2;
}
double lambda_beckmann(double c, double alpha) {
    const double a = c / (alpha * std::sqrt(1 - c * c));
    return (std::erf(a) - 1) / 2 + std::exp(-a * a) / (2 * a * std::sqrt(M_PI));
}

TEST(Microfacet, SmithG1MatchesLambda) {
    for (double alpha : {0.05, 0.3, 1.0})
        for (double theta : {0.0, 0.3, 0.8, 1.2, 1.5, 1.5707}) {
            const Vec w = Frame{}.dir(theta, 0.4);
            const double c = std::cos(theta);
            const double ggx = theta == 0 ? 1 : 1 / (1 + lambda_ggx(c, alpha));
            const double beck = theta == 0 ? 1 : 1 / (1 + lambda_beckmann(c, alpha));
            EXPECT_NEAR(probes().value("p_ggx_g1", P({{"a", alpha}}), w, w), ggx, 1e-12)
                << alpha << " " << theta;
            // Walter et al.'s rational approximation of the erf form: within 0.35 % (their claim)
            EXPECT_NEAR(probes().value("p_beckmann_g1", P({{"a", alpha}}), w, w), beck, 3.5e-3 * beck + 1e-9)
                << alpha << " " << theta;
        }
}

TEST(Microfacet, SmithG2FormsMatchTheirDefinitions) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0, 1);
    for (int k = 0; k < 100; ++k) {
        const double alpha = 0.01 + u(rng), tl = 0.01 + 1.55 * u(rng), tv = 0.01 + 1.55 * u(rng);
        const Vec L = Frame{}.dir(tl, 6.28 * u(rng)), V = Frame{}.dir(tv, 6.28 * u(rng));
        const Constant g = probes().eval("p_ggx_g2", P({{"a", alpha}}), L, V);
        const double ll = lambda_ggx(L.z, alpha), lv = lambda_ggx(V.z, alpha);
        EXPECT_NEAR(g.v[0], 1 / ((1 + ll) * (1 + lv)), 1e-12);
        EXPECT_NEAR(g.v[1], 1 / (1 + ll + lv), 1e-12);
        EXPECT_NEAR(g.v[2], 1 / (1 + ll + lv), 1e-12);
        EXPECT_GE(g.v[1], g.v[0] - 1e-15); // correlated ≥ separable
    }
}

// The V-cavity G of Cook & Torrance (1982) in double.
TEST(Microfacet, CookTorranceGMatchesItsDefinition) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    int below_one = 0;
    for (int k = 0; k < 100; ++k) {
        const Vec L = Frame{}.dir(1.55 * u(rng), 6.28 * u(rng)),
                  V = Frame{}.dir(1.55 * u(rng), 6.28 * u(rng));
        const Vec H = unit(L + V);
        const double vh = dot(V, H);
        const double g = std::min({1.0, 2 * H.z * V.z / vh, 2 * H.z * L.z / vh});
        EXPECT_NEAR(probes().value("p_ct_g", {}, L, V), g, 1e-12);
        below_one += g < 1;
    }
    EXPECT_GT(below_one, 20); // the pairs reach the masked and the shadowed branches
}

// The weak white furnace (Heitz 2014): the visible projected area of the microfacets,
// G1(ω) ∫ D(h) max(ω·h, 0) dω_h, equals the projected area of the macrosurface, N·ω.
TEST(Microfacet, SmithG1PassesTheWeakWhiteFurnace) {
    for (double alpha : {0.1, 0.5, 1.0})
        for (double theta : {0.0, 0.7, 1.3}) {
            const Vec w = Frame{}.dir(theta, 0.0);
            for (auto [d, g1, tol] :
                 {std::tuple{"p_ggx_d", "p_ggx_g1", 1e-5}, {"p_beckmann_d", "p_beckmann_g1", 4e-3}}) {
                const Params p = P({{"a", alpha}});
                const double proj = hemisphere(
                    [&, d = d](Vec h) { return probes().value(d, p, h, w) * std::max(dot(w, h), 0.0); },
                    1e-5 * alpha, 1e5 / alpha, 400, 24, true);
                const double G1 = probes().value(g1, p, w, w);
                EXPECT_NEAR(G1 * proj, std::cos(theta), tol * std::cos(theta) + 1e-6)
                    << d << " α " << alpha << " θ " << theta;
            }
        }
}

TEST(Microfacet, ExactFresnelAtNormalAndGrazingIncidence) {
    for (double eta : {1.2, 1.5, 2.4}) {
        const double f0 = std::pow((eta - 1) / (eta + 1), 2);
        const Params p = P({{"eta", eta}});
        const Constant normal = probes().eval("p_fresnel", p, {0, 0, 1}, {0, 0, 1});
        EXPECT_NEAR(normal.v[0], f0, 1e-7) << eta;           // the float-rounded literal η
        EXPECT_NEAR(normal.v[1], normal.v[0], 1e-12) << eta; // Schlick with f0_from_ior agrees there
        EXPECT_NEAR(probes().value("p_fresnel", p, {1, 0, 0}, {0, 0, 1}), 1.0, 1e-12) << eta;
        // and in between, Schlick approximates it: within 0.02 up to 57° for these η, 0.1 beyond
        // (measured 0.099 at 86°, η = 1.2)
        for (double theta : {0.3, 0.8, 1.0, 1.2, 1.5}) {
            const Constant c = probes().eval("p_fresnel", p, Frame{}.dir(theta, 0), {0, 0, 1});
            EXPECT_NEAR(c.v[0], c.v[1], theta <= 1.0 ? 0.02 : 0.1) << eta << " " << theta;
            // the textbook closed form (Walter et al. 2007 eq. 22)
            const double ci = std::cos(theta), g = std::sqrt(eta * eta - 1 + ci * ci);
            const double walter = 0.5 * std::pow((g - ci) / (g + ci), 2) *
                                  (1 + std::pow((ci * (g + ci) - 1) / (ci * (g - ci) + 1), 2));
            EXPECT_NEAR(c.v[0], walter, 1e-7) << eta << " " << theta;
        }
    }
    // total internal reflection from inside glass (η = 1/1.5) beyond the critical angle asin(1/1.5)
    EXPECT_EQ(probes().value("p_fresnel", P({{"eta", 1 / 1.5}}), Frame{}.dir(0.8, 0), {0, 0, 1}), 1.0);
}

// ---- whole BRDFs: the stdlib materials ----

struct Brdf {
    std::string material;
    Params params;
    std::string what; // for messages
};

std::vector<Brdf> brdfs() {
    Params ggx = {{"kd", rgb(0.3)}, {"ks", rgb(0.7)}, {"alpha", Constant::f(0.3)}};
    Params aniso = {
        {"kd", rgb(0.2)}, {"ks", rgb(0.8)}, {"alpha_t", Constant::f(0.5)}, {"alpha_b", Constant::f(0.1)}};
    Params ct = {{"kd", rgb(0.3)}, {"ks", rgb(1)}, {"m", Constant::f(0.3)}, {"ior", Constant::f(1.5)}};
    Params on = {{"rho", rgb(0.9)}, {"sigma", Constant::f(0.8)}};
    Params as = {{"rd", rgb(0.5)}, {"rs", rgb(0.3)}, {"n_u", Constant::f(300)}, {"n_v", Constant::f(30)}};
    Params disney = {{"base_color", rgb(0.6)},
                     {"metallic", Constant::f(0.3)},
                     {"roughness", Constant::f(0.4)},
                     {"specular_tint", Constant::f(0.5)},
                     {"sheen", Constant::f(0.7)},
                     {"clearcoat", Constant::f(0.8)},
                     {"clearcoat_gloss", Constant::f(0.3)}};
    return {{"ggx", ggx, "ggx"},
            {"ggx_anisotropic", aniso, "ggx_anisotropic"},
            {"cook_torrance", ct, "cook_torrance"},
            {"oren_nayar", on, "oren_nayar"},
            {"ashikhmin_shirley", as, "ashikhmin_shirley"},
            {"disney", disney, "disney"}};
}

TEST(Microfacet, EveryBrdfIsReciprocal) {
    std::mt19937 rng(3);
    std::normal_distribution<double> n(0, 1);
    auto random_unit = [&] { return unit({n(rng), n(rng), n(rng)}); };
    for (const Brdf& b : brdfs()) {
        int nonzero = 0;
        for (int k = 0; k < 128; ++k) {
            Frame f; // a random orthonormal frame: anisotropic models see T and B
            f.N = random_unit();
            f.T = unit(cross(f.N, random_unit()));
            f.B = cross(f.N, f.T);
            Vec L = random_unit(), V = random_unit();
            if (dot(L, f.N) < 0) L = -1 * L;
            if (dot(V, f.N) < 0) V = -1 * V;
            const Constant a = probes().eval(b.material, b.params, L, V, f);
            const Constant r = probes().eval(b.material, b.params, V, L, f);
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(a.v[c], r.v[c], 1e-10 * std::fabs(a.v[c]) + 1e-14) << b.what << " pair " << k;
            nonzero += a.v[0] > 0;
        }
        EXPECT_GT(nonzero, 100) << b.what; // the pairs do reach the lobes
    }
}

// Directional albedo a(V) = ∫ f(L, V) (N·L) dω_L, integrated over the half vector h around N
// (L = 2 (V·h) h − V, dω_L = 4 (V·h) dω_h), which follows the microfacet lobes at every width.
// Every BRDF here is even in φ for V in the T–N plane (it sees (h·B)² only), so half the circle is enough.
double albedo(const std::string& material, const Params& params, double theta_v, int ns = 480, int nphi = 48,
              double lo = 1e-4) {
    const Vec V = Frame{}.dir(theta_v, 0);
    return hemisphere(
        [&](Vec h) {
            const double vh = dot(V, h);
            if (vh <= 0) return 0.0;
            const Vec L = (2 * vh) * h + (-1 * V);
            if (L.z <= 0) return 0.0;
            return probes().value(material, params, L, V) * L.z * 4 * vh;
        },
        lo, 1e4, ns, nphi, true);
}

// The quadrature against exact albedos: Lambert (ρ), and shared/oracles/albedo_tables.txt's
// normalized Phong and exactly normalized Blinn-Phong lobes (kd = 0, ks = 1).
TEST(Microfacet, QuadratureMatchesTheOracleTables) {
    auto spec = [](double n) { return Params{{"kd", rgb(0)}, {"ks", rgb(1)}, {"n", Constant::f(n)}}; };
    auto blinn = [](double n) {
        return Params{{"kd", rgb(0)}, {"ks", rgb(1)}, {"shininess", Constant::f(n)}};
    };
    const double deg = M_PI / 180;
    EXPECT_NEAR(albedo("lambert", {{"kd", rgb(0.8)}}, 0.0), 0.8, 2e-4);
    EXPECT_NEAR(albedo("lambert", {{"kd", rgb(0.8)}}, 60 * deg), 0.8, 2e-4);
    // table: "Modified Phong", rows n = 10 and 100
    EXPECT_NEAR(albedo("phong_normalized", spec(10), 0.0), 1.0000, 3e-4);
    EXPECT_NEAR(albedo("phong_normalized", spec(10), 45 * deg), 0.7074, 3e-4);
    EXPECT_NEAR(albedo("phong_normalized", spec(10), 75 * deg), 0.2919, 3e-4);
    EXPECT_NEAR(albedo("phong_normalized", spec(100), 60 * deg), 0.5000, 3e-4);
    // table: "Blinn-Phong ... K_exact", rows n = 10 and 100
    EXPECT_NEAR(albedo("blinn_phong_exact", blinn(10), 0.0), 1.0000, 3e-4);
    EXPECT_NEAR(albedo("blinn_phong_exact", blinn(10), 45 * deg), 0.6070, 3e-4);
    EXPECT_NEAR(albedo("blinn_phong_exact", blinn(100), 30 * deg), 0.7550, 3e-4);
}

TEST(Microfacet, OrenNayarAtSigmaZeroIsLambert) {
    for (double theta : {0.0, 0.5, 1.0, 1.4}) {
        EXPECT_NEAR(albedo("oren_nayar", {{"rho", rgb(0.7)}, {"sigma", Constant::f(0)}}, theta), 0.7, 2e-4);
        // and pointwise: exactly ρ/π for every pair
        const Vec L = Frame{}.dir(theta, 1.0), V = Frame{}.dir(0.3, 2.5);
        EXPECT_NEAR(probes().value("oren_nayar", {{"rho", rgb(0.7)}, {"sigma", Constant::f(0)}}, L, V),
                    0.7 / M_PI, 1e-8);
    }
}

} // namespace
} // namespace lobe

namespace lobe {
namespace {

// How far the albedo grid is from converged: the default grid against one twice as fine in both
// directions, on a kinked integrand (Lambert: N·L = 0 cuts the h-grid) and a narrow lobe. The
// furnace tolerance below is 10 times the bound held here (measured: 9e-5 for Lambert at θ = 0).
TEST(Microfacet, QuadratureConverges) {
    const double deg = M_PI / 180;
    const Params lambert = {{"kd", rgb(1)}};
    const Params glossy = {{"kd", rgb(0)}, {"ks", rgb(1)}, {"alpha", Constant::f(0.05)}};
    for (auto [m, p, t] : {std::tuple{"lambert", lambert, 0.0}, {"ggx", glossy, 60 * deg}}) {
        const double coarse = albedo(m, p, t), fine = albedo(m, p, t, 960, 96);
        EXPECT_LT(std::fabs(coarse - fine), 2e-4) << m << ": " << coarse << " vs " << fine;
    }
}

constexpr double kFurnaceTol = 2e-3;

// White furnace: with every reflectance at 1 (F = 1 where the model has a Fresnel colour), the
// directional albedo never exceeds 1; the microfacet models lose energy at high roughness (single
// scattering only), so only the upper bound is the model's. Lower bounds catch a lost factor: a
// narrow lobe keeps nearly everything at normal incidence.
TEST(Microfacet, WhiteFurnaceAlbedoIsAtMostOne) {
    const double deg = M_PI / 180;
    auto f = [](double v) { return Constant::f(v); };
    std::vector<Brdf> white;
    for (double a : {0.05, 0.3, 1.0}) {
        const std::string w = " width " + std::to_string(a);
        white.push_back({"ggx", {{"kd", rgb(0)}, {"ks", rgb(1)}, {"alpha", f(a)}}, "ggx" + w});
        white.push_back({"p_walter", {{"a", f(a)}}, "walter_ggx_lobe" + w});
        white.push_back({"p_ct", {{"a", f(a)}}, "cook_torrance_lobe" + w});
        white.push_back({"ggx_anisotropic",
                         {{"kd", rgb(0)}, {"ks", rgb(1)}, {"alpha_t", f(a)}, {"alpha_b", f(a / 4)}},
                         "ggx_anisotropic" + w});
        white.push_back({"disney",
                         {{"base_color", rgb(1)}, {"metallic", f(1)}, {"roughness", f(std::sqrt(a))}},
                         "disney_specular (metallic 1)" + w});
    }
    for (double s : {0.3, 1.0, 1.5})
        white.push_back({"oren_nayar", {{"rho", rgb(1)}, {"sigma", f(s)}}, "oren_nayar"});
    for (auto [rd, rs] : {std::pair{1.0, 0.0}, {0.5, 0.5}, {0.0, 1.0}})
        for (double n : {10.0, 1000.0})
            white.push_back({"ashikhmin_shirley",
                             {{"rd", rgb(rd)}, {"rs", rgb(rs)}, {"n_u", f(n)}, {"n_v", f(n / 10)}},
                             "ashikhmin_shirley rd " + std::to_string(rd) + " n " + std::to_string(n)});
    for (const Brdf& b : white)
        for (double theta : {0.0, 45.0, 80.0}) {
            const double a = albedo(b.material, b.params, theta * deg);
            EXPECT_LE(a, 1 + kFurnaceTol) << b.what << " at " << theta << "°";
            EXPECT_GT(a, 0.2) << b.what << " at " << theta << "°";
        }
    const Params narrow = {{"kd", rgb(0)}, {"ks", rgb(1)}, {"alpha", f(0.05)}};
    EXPECT_GT(albedo("ggx", narrow, 0), 0.995);            // measured 0.9973
    EXPECT_GT(albedo("p_ct", {{"a", f(0.05)}}, 0), 0.999); // measured 1.0000
}

// GGX at α = 1 is the uniform D = 1/π; at normal incidence G1(V) = 1 and G1(L) = cos 2θ_h / cos²θ_h, so
// a(0) = 2 ∫_0^{π/4} cos 2θ tan θ dθ = 1 − ln 2, for the separable and the height-correlated G2 alike.
TEST(Microfacet, GgxAtAlphaOneHasAClosedFormAlbedo) {
    EXPECT_NEAR(albedo("ggx", {{"kd", rgb(0)}, {"ks", rgb(1)}, {"alpha", Constant::f(1)}}, 0),
                1 - std::log(2.0), kFurnaceTol);
    EXPECT_NEAR(albedo("p_walter", {{"a", Constant::f(1)}}, 0), 1 - std::log(2.0), kFurnaceTol);
}

// What docs/stdlib.md says about the models that do not conserve energy: Disney's diffuse
// retro-reflection exceeds 1 at grazing angles on rough surfaces, and sheen and clearcoat add to it.
TEST(Microfacet, DisneyDiffuseIsNotEnergyConserving) {
    const double deg = M_PI / 180;
    const Params rough = {
        {"base_color", rgb(1)}, {"roughness", Constant::f(1)}, {"specular", Constant::f(0)}};
    EXPECT_NEAR(albedo("disney", rough, 0), 1.036, 2e-3);
    EXPECT_NEAR(albedo("disney", rough, 85 * deg), 1.415, 2e-3);
    const Params smooth = {
        {"base_color", rgb(1)}, {"roughness", Constant::f(0)}, {"specular", Constant::f(0)}};
    EXPECT_NEAR(albedo("disney", smooth, 0), 0.976, 2e-3);
}

} // namespace
} // namespace lobe

namespace lobe {
namespace {

// The albedo table of docs/stdlib.md (not a check: run it with
// `build/tests/lang/lang_tests --gtest_also_run_disabled_tests
// --gtest_filter=Microfacet.DISABLED_AlbedoTable`).
TEST(Microfacet, DISABLED_AlbedoTable) {
    const double deg = M_PI / 180;
    auto f = [](double v) { return Constant::f(v); };
    auto row = [&](const std::string& what, const std::string& m, const Params& p) {
        printf("| %s |", what.c_str());
        for (double t : {0.0, 30.0, 60.0, 75.0, 85.0}) printf(" %.4f |", albedo(m, p, t * deg));
        printf("\n");
    };
    printf("| model (white) | 0° | 30° | 60° | 75° | 85° |\n|---|---|---|---|---|---|\n");
    for (double a : {0.05, 0.2, 0.5, 1.0}) {
        std::ostringstream w;
        w << a;
        row("ggx, α = " + w.str(), "ggx", {{"kd", rgb(0)}, {"ks", rgb(1)}, {"alpha", f(a)}});
        row("walter_ggx_lobe, α = " + w.str(), "p_walter", {{"a", f(a)}});
        row("cook_torrance_lobe, m = " + w.str(), "p_ct", {{"a", f(a)}});
        row("ggx_anisotropic, α = " + w.str() + ", " + std::to_string(a / 4).substr(0, 6), "ggx_anisotropic",
            {{"kd", rgb(0)}, {"ks", rgb(1)}, {"alpha_t", f(a)}, {"alpha_b", f(a / 4)}});
    }
    for (double s : {0.3, 0.6, 1.0, 1.5}) {
        std::ostringstream w;
        w << s;
        row("oren_nayar, σ = " + w.str(), "oren_nayar", {{"rho", rgb(1)}, {"sigma", f(s)}});
    }
    for (auto [rd, rs] : {std::pair{1.0, 0.0}, {0.5, 0.5}, {0.0, 1.0}})
        for (double n : {10.0, 100.0, 1000.0}) {
            std::ostringstream w;
            w << "ashikhmin_shirley, rd = " << rd << ", rs = " << rs << ", n = " << n << ", " << n / 10;
            row(w.str(), "ashikhmin_shirley",
                {{"rd", rgb(rd)}, {"rs", rgb(rs)}, {"n_u", f(n)}, {"n_v", f(n / 10)}});
        }
    for (double r : {0.0, 0.5, 1.0}) {
        std::ostringstream w;
        w << r;
        row("disney diffuse only, roughness " + w.str(), "disney",
            {{"base_color", rgb(1)}, {"roughness", f(r)}, {"specular", f(0)}});
        row("disney metallic 1, roughness " + w.str(), "disney",
            {{"base_color", rgb(1)}, {"metallic", f(1)}, {"roughness", f(r)}});
        row("disney all lobes at 1, roughness " + w.str(), "disney",
            {{"base_color", rgb(1)},
             {"roughness", f(r)},
             {"specular", f(1)},
             {"sheen", f(1)},
             {"clearcoat", f(1)},
             {"clearcoat_gloss", f(0)}});
    }
}

} // namespace
} // namespace lobe

namespace lobe {
namespace {

const std::vector<Brdf>& sampled() {
    static const std::vector<Brdf> b = {
        {"ggx", {{"kd", rgb(0)}, {"ks", rgb(1)}, {"alpha", Constant::f(0.2)}}, "ggx α 0.2"},
        {"ggx", {{"kd", rgb(0)}, {"ks", rgb(1)}, {"alpha", Constant::f(0.05)}}, "ggx α 0.05"},
        {"ggx_anisotropic",
         {{"kd", rgb(0)}, {"ks", rgb(1)}, {"alpha_t", Constant::f(0.4)}, {"alpha_b", Constant::f(0.08)}},
         "ggx_anisotropic"},
        {"cook_torrance",
         {{"kd", rgb(0)}, {"ks", rgb(1)}, {"m", Constant::f(0.15)}},
         "cook_torrance m 0.15"}};
    return b;
}

// pdf_brdf over the sphere of L (by h: dω_L = 4 (V·h) dω_h, every h of the upper hemisphere has V·h > 0
// at normal incidence) is 1.
TEST(Microfacet, SamplingDensitiesIntegrateToOne) {
    for (const Brdf& b : sampled()) {
        const Vec V{0, 0, 1};
        const double total = hemisphere(
            [&](Vec h) {
                const Vec L = (2 * h.z) * h + (-1 * V);
                return probes().eval_fn(b.material, Probes::Pdf, b.params, konst(L), V).v[0] * 4 * h.z;
            },
            1e-5 * 0.05, 1e5, 600, 48, true);
        EXPECT_NEAR(total, 1.0, 1e-5) << b.what;
    }
}

// sample_brdf draws what pdf_brdf describes: f · N·L / pdf averaged over a stratified grid of u is the
// quadrature's albedo (kd = 0: the lobe sampling does not cover a diffuse term, the renderer's balance
// heuristic with cosine sampling does).
TEST(Microfacet, SamplingEstimatesTheAlbedo) {
    const double deg = M_PI / 180;
    for (const Brdf& b : sampled())
        for (double theta : {0.0, 50.0}) {
            const Vec V = Frame{}.dir(theta * deg, 0);
            const int n = 96;
            double sum = 0;
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j) {
                    const Constant u{Type::Vec2, {(i + 0.5) / n, (j + 0.5) / n, 0, 0}};
                    const Constant Lc = probes().eval_fn(b.material, Probes::Sample, b.params, u, V);
                    const Vec L{Lc.v[0], Lc.v[1], Lc.v[2]};
                    if (L.z <= 0) continue;
                    const double pdf = probes().eval_fn(b.material, Probes::Pdf, b.params, Lc, V).v[0];
                    if (pdf > 0) sum += probes().value(b.material, b.params, L, V) * L.z / pdf;
                }
            const double ref = albedo(b.material, b.params, theta * deg);
            EXPECT_NEAR(sum / (n * n), ref, 5e-3 * ref) << b.what << " at " << theta << "°";
        }
}

} // namespace
} // namespace lobe
