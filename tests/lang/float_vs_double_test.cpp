// The exact (float) policy against the double policy on every stdlib brdf material, at random
// inputs and at hard-case inputs, held to an error bound DERIVED per material by first-order forward
// error analysis (not fitted to what was measured). u = 2^-24 is float's unit roundoff; glibc's float
// functions are within 1 ulp (<= 2u relative); both policies see the same float inputs and the same
// float-rounded constants, so the difference is the float arithmetic's error alone.
//
// Building blocks (L, V, N unit; every bound is absolute):
//   normalize(x) of a vector x of length s whose components carry one rounding each (x = L + V):
//       each component of the result within (4 + 2/s) u (the sum of 3 rounded squares, the square
//       root and the division: 4u; the input's rounding, amplified by 1/s: 2u/s);
//   dot(a, b) of unit vectors with component errors ea, eb:   sqrt(3) (ea + eb) + 3u;
//   pow(x, n), x in [0, 1] with error d:                     n·d·x^(n-1) + 2u·x^n  (<= n d + 2u).
// The stdlib materials are kd/π + ks · Knorm · lobe, so the bound is
//   kd·2u/π + ks · (Knorm · e_lobe + Knorm · lobe · 6u)   with e_lobe from pow's bound,
// and the measured worst ratio error/bound is recorded (gtest property) for docs/accuracy.md.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <fstream>
#include <algorithm>
#include <random>

#include "lang/ir/eval.h"
#include "tests/lang/test_util.h"

namespace lobe {
namespace {

constexpr double u = 1.0 / (1 << 24);

struct Vec {
    double x, y, z;
};
double dot(Vec a, Vec b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
Vec add(Vec a, Vec b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
Vec scale(Vec a, double s) {
    return {a.x * s, a.y * s, a.z * s};
}
double len(Vec a) {
    return std::sqrt(dot(a, a));
}
// x rounded to float through round_to, one component at a time: g++ 12.2's SLP vectorizer drops
// the round trip double(float(x)) on two lanes of straight-line code like {double(float(a)), ...}
// (found by lang/analysis/accuracy_sampling.cpp; the inputs here were not float before)
double to_float(double x) {
    return round_to(Constant::f(x), MathPolicy::Exact).v[0];
}
// float-exact unit vector (what the rasterizer hands both policies)
Vec unit_float(Vec a) {
    Vec n = scale(a, 1 / len(a));
    return {to_float(n.x), to_float(n.y), to_float(n.z)};
}
Constant konst(Vec a) {
    return Constant{Type::Vec3, {a.x, a.y, a.z, 0}};
}

enum class Lobe { None, Phong, Blinn };
struct MaterialCase {
    const char* name;
    Lobe lobe;
    // the lobe's normalization Knorm(n) (1 for the un-normalized ones)
    double (*knorm)(double n);
};

double one(double) {
    return 1;
}
double phong_norm(double n) {
    return (n + 2) / (2 * M_PI);
}
double rtr_norm(double n) {
    return (n + 8) / (8 * M_PI);
}
double exact_norm(double n) {
    return (n + 2) * (n + 4) / (8 * M_PI * (std::exp2(-n / 2) + n));
}

const MaterialCase kMaterials[] = {
    {"lambert", Lobe::None, one},
    {"phong", Lobe::Phong, one},
    {"phong_normalized", Lobe::Phong, phong_norm},
    {"blinn_phong", Lobe::Blinn, rtr_norm},
    {"blinn_phong_exact", Lobe::Blinn, exact_norm},
};

// The derived bound on |f_float - f_double| for one channel.
double derived_bound(const MaterialCase& m, Vec L, Vec V, Vec N, double kd, double ks, double n) {
    double b = kd * 2 * u / M_PI + 2 * u * (kd / M_PI + ks); // the diffuse term and the final sum
    if (m.lobe == Lobe::None) return b;
    double x, dx; // the lobe's cosine and its error
    if (m.lobe == Lobe::Phong) {
        // R = -L + 2(L·N)N: L·N within 3u, each component of 2(L·N)N within 2(3u + u) + u, the sum u more
        const double eR = 10 * u;
        Vec R = add(scale(L, -1), scale(N, 2 * dot(L, N)));
        x = dot(R, V);
        dx = std::sqrt(3.0) * eR + 3 * u;
    } else {
        // H = normalize(L + V): L + V within u per component, normalize adds (4 + 2/|L+V|) u
        Vec s = add(L, V);
        const double ls = len(s);
        if (ls < 1e-3) return INFINITY; // H undefined near L = -V: the hard-case suite's business
        const double eH = (4 + 2 / ls) * u;
        x = dot(N, scale(s, 1 / ls));
        dx = std::sqrt(3.0) * eH + 3 * u;
    }
    // mean value theorem over [x - dx, x + dx]: pow's slope n·t^(n-1) is largest at t = x + dx (the
    // clamp max(x, 0) only flattens it), so this holds to every order, not just the first
    const double xm = std::max(x + dx, 0.0);
    const double lobe = std::pow(xm, n);
    const double e_lobe = n * dx * std::pow(xm, n - 1) + 2 * u * lobe;
    const double K = m.knorm(n);
    return b + ks * (K * e_lobe + K * lobe * 6 * u) + ks * K * 4 * u; // Knorm itself: a few roundings
}

struct Measured {
    double worst_ratio = 0;
    int points = 0;
};

Measured compare(const MaterialCase& mc, const std::vector<std::array<Vec, 3>>& inputs, double n) {
    static auto c = test::compile_ok("");
    const MaterialDecl* mat = c->find_material(mc.name);
    EXPECT_NE(mat, nullptr) << mc.name;
    Module m = c->lower(*mat);
    const double kd = 0.5, ks = 0.5;
    EvalInputs in;
    in.params = {Constant{Type::Vec3, {kd, kd, kd, 0}}};
    if (mc.lobe != Lobe::None) {
        in.params.push_back(Constant{Type::Vec3, {ks, ks, ks, 0}});
        in.params.push_back(Constant::f(float(n)));
    }
    Measured out;
    for (const auto& [L, V, N] : inputs) {
        in.args = {konst(L), konst(V), konst(N)};
        in.globals[static_cast<int>(GlobalId::N)] = konst(N);
        in.globals[static_cast<int>(GlobalId::V)] = konst(V);
        EvalResult f = evaluate(m, in, MathPolicy::Exact), d = evaluate(m, in, MathPolicy::Double);
        EXPECT_TRUE(f.ok && d.ok) << f.error << d.error;
        const double bound = derived_bound(mc, L, V, N, kd, mc.lobe == Lobe::None ? 0 : ks, double(float(n)));
        if (!std::isfinite(bound)) continue;
        const double err = std::fabs(f.value.v[0] - d.value.v[0]);
        EXPECT_LE(err, bound) << mc.name << " n=" << n << " L.N=" << dot(L, N) << " V.N=" << dot(V, N)
                              << ": float " << f.value.v[0] << ", double " << d.value.v[0];
        out.worst_ratio = std::max(out.worst_ratio, err / bound);
        ++out.points;
    }
    return out;
}

// Random directions in the upper hemisphere of N, plus the hard cases of the reflection equation:
// grazing L and V, L = V, L the mirror of V (the lobe's peak), L almost -V.
std::vector<std::array<Vec, 3>> inputs(int count) {
    std::mt19937 rng(11);
    std::normal_distribution<double> g(0, 1);
    std::vector<std::array<Vec, 3>> out;
    auto upper = [&](Vec N) {
        for (;;) {
            Vec v = unit_float({g(rng), g(rng), g(rng)});
            if (dot(v, N) > 0) return v;
        }
    };
    for (int i = 0; i < count; ++i) {
        Vec N = unit_float({g(rng), g(rng), g(rng)});
        Vec V = upper(N), L = upper(N);
        out.push_back({L, V, N});
        Vec R = unit_float(add(scale(V, -1), scale(N, 2 * dot(V, N))));
        out.push_back({R, V, N}); // the mirror direction: the lobe's peak, where pow's slope is largest
        out.push_back({V, V, N});
    }
    const Vec N{0, 0, 1};
    for (double c : {1e-7, 1e-4, 0.01, 0.5, 0.999999}) {
        const double s = std::sqrt(1 - c * c);
        out.push_back({unit_float({s, 0, c}), unit_float({-s, 0, c}), N}); // mirror pair at grazing
        out.push_back({unit_float({s, 0, c}), unit_float({0, s, c}), N});
        out.push_back({unit_float({s, 0, c}), unit_float({-s, 1e-3, c}), N});
    }
    return out;
}

TEST(FloatVsDouble, StdlibMaterialsStayWithinTheirDerivedBounds) {
    const auto in = inputs(3000);
    for (const MaterialCase& mc : kMaterials)
        for (double n : {1.0, 32.0, 400.0, 10000.0}) {
            if (mc.lobe == Lobe::None && n > 1) continue;
            Measured m = compare(mc, in, n);
            EXPECT_GT(m.points, 8000) << mc.name;
            // the bound is not vacuous: the measured error comes within a factor 1000 of it somewhere
            EXPECT_GT(m.worst_ratio, 1e-3) << mc.name << " n=" << n;
            RecordProperty(std::string(mc.name) + "_n" + std::to_string(int(n)),
                           std::to_string(m.worst_ratio));
        }
}

// ---- the example materials and the stdlib's surface-form phong_classic ----
// More building blocks (c a cosine with error dc; values and errors per channel 0):
//   Schlick's F = f0 + (1 - f0) m^5, m = 1 - saturate(c):  dm <= dc + u, and m^5 (m2·m2·m) within
//   5 (m + dm)^4 dm + 4u (m + dm)^5, so dF <= (1 - f0)(dm5 + u m^5) + u F + u;
//   H = normalize(L + V) within eH = (4 + 2/|L + V|) u per component, so V·H within sqrt(3) eH + 3u.

struct Schlick {
    double F, dF;
};
Schlick schlick(double c, double dc, double f0) {
    const double m = 1 - std::clamp(c, 0.0, 1.0), dm = dc + u, mm = m + dm;
    const double m5 = std::pow(m, 5), dm5 = 5 * std::pow(mm, 4) * dm + 4 * u * std::pow(mm, 5);
    const double F = f0 + (1 - f0) * m5;
    return {F, (1 - f0) * (dm5 + u * m5) + u * F + u};
}

struct Blinn { // K(n) · max(N·H, 0)^n and its error (the stdlib bound above)
    double value, err;
};
Blinn blinn_exact(Vec L, Vec V, Vec N, double n, double eH) {
    Vec s = add(L, V);
    const double x = dot(N, scale(s, 1 / len(s))), dx = std::sqrt(3.0) * eH + 3 * u;
    const double xm = std::max(x + dx, 0.0), K = exact_norm(n), lobe = std::pow(xm, n);
    const double e_lobe = n * dx * std::pow(xm, n - 1) + 2 * u * lobe;
    return {K * std::pow(std::max(x, 0.0), n), K * e_lobe + K * lobe * 6 * u + K * 4 * u};
}

struct Point {
    Vec L, V, N, T, B;
};

struct ExampleCase {
    const char* name; // examples/materials/NAME.lobe, or a stdlib material
    std::vector<Constant> params;
    // the bound on |float - double| of channel 0, or +inf where the point is within the error of a
    // branch (an if, a clamp to the horizon) whose two sides differ
    double (*bound)(const Point& p);
};

double eH_of(const Point& p) {
    const double ls = len(add(p.L, p.V));
    return ls < 1e-3 ? INFINITY : (4 + 2 / ls) * u;
}

// metal: F(V·H; f0 = 0.29) · blinn_exact(n = 400)
double metal_bound(const Point& p) {
    const double eH = eH_of(p);
    if (!std::isfinite(eH)) return INFINITY;
    Vec s = add(p.L, p.V);
    const Schlick F = schlick(dot(p.V, scale(s, 1 / len(s))), std::sqrt(3.0) * eH + 3 * u, 0.29);
    const Blinn b = blinn_exact(p.L, p.V, p.N, 400, eH);
    return F.F * b.err + b.value * F.dF + 2 * u * F.F * b.value;
}

// plastic (ior 1.5, shininess 180, specular 1, base 0.7): (1 - F(N·L))(1 - F(N·V)) base/π + F(V·H) blinn
double plastic_bound(const Point& p) {
    const double eH = eH_of(p);
    if (!std::isfinite(eH)) return INFINITY;
    const double f0 = 0.04, base = double(0.7f);
    const Schlick Fi = schlick(dot(p.N, p.L), 3 * u, f0), Fo = schlick(dot(p.N, p.V), 3 * u, f0);
    const double df0 = 4 * u * f0; // f0_from_ior in float
    const double T = (1 - Fi.F) * (1 - Fo.F), dT = Fi.dF + Fo.dF + 2 * df0 + 3 * u;
    Vec s = add(p.L, p.V);
    const Schlick F = schlick(dot(p.V, scale(s, 1 / len(s))), std::sqrt(3.0) * eH + 3 * u, f0);
    const Blinn b = blinn_exact(p.L, p.V, p.N, 180, eH);
    const double diffuse = T * base / M_PI, d_diffuse = base / M_PI * dT + 3 * u * diffuse;
    const double high = F.F * b.value, d_high = F.F * b.err + b.value * (F.dF + df0) + 3 * u * high;
    return d_diffuse + d_high + u * (diffuse + high);
}

// ward_brushed (rho_d 0.02, rho_s 0.85, alpha_t 0.3, alpha_b 0.05):
//   rho_d/π + rho_s exp(-(ht² + hb²)/hn²) / (4π αt αb sqrt(N·L N·V)), ht = H·T/αt, hb = H·B/αb, hn = H·N
double ward_bound(const Point& p) {
    const double ndl = dot(p.N, p.L), ndv = dot(p.N, p.V);
    if (ndl <= 4 * u || ndv <= 4 * u) return INFINITY; // the branch to 0 at the horizon
    const double eH = eH_of(p);
    if (!std::isfinite(eH)) return INFINITY;
    const double at = double(0.3f), ab = double(0.05f), rd = double(0.02f), rs = double(0.85f);
    Vec s = add(p.L, p.V), H = scale(s, 1 / len(s));
    const double dd = std::sqrt(3.0) * eH + 3 * u; // a dot product with H
    const double ht = dot(H, p.T) / at, hb = dot(H, p.B) / ab, hn = dot(H, p.N);
    const double dht = dd / at + u * std::fabs(ht), dhb = dd / ab + u * std::fabs(hb);
    const double S = ht * ht + hb * hb,
                 dS = 2 * std::fabs(ht) * dht + dht * dht + 2 * std::fabs(hb) * dhb + dhb * dhb + 2 * u * S;
    const double Q = hn * hn, dQ = 2 * std::fabs(hn) * dd + dd * dd + u * Q;
    if (Q <= 2 * dQ) return INFINITY;
    const double A = S / Q, dA = (dS + A * dQ) / (Q - dQ) + u * A;
    const double E = std::exp(-A), dE = E * std::expm1(dA) + 2 * u * E;
    const double D = 4 * M_PI * at * ab * std::sqrt(ndl * ndv),
                 rel_D = (3 * u / ndl + 3 * u / ndv) / 2 + 6 * u;
    const double spec = E / D, d_spec = (dE + E * rel_D * (1 + rel_D)) / D + u * spec;
    return 2 * u * rd / M_PI + rs * d_spec + 2 * u * (rd / M_PI + rs * spec);
}

// phong_classic (surface form; kd 0.7, ks 0.5, n 32, one light of colour 1, no ambient):
//   N·L > 0 ? kd N·L + ks max(R·V, 0)^n : 0, R = reflect(-L, N)
double phong_classic_bound(const Point& p) {
    const double ndl = dot(p.N, p.L);
    if (std::fabs(ndl) <= 4 * u) return INFINITY; // the `if (ndl > 0)` branch
    if (ndl < 0) return 0;
    const double kd = double(0.7f), ks = 0.5, n = 32;
    Vec R = add(scale(p.L, -1), scale(p.N, 2 * ndl));
    const double x = dot(R, p.V), dx = std::sqrt(3.0) * 10 * u + 3 * u;
    const double xm = std::max(x + dx, 0.0), lobe = std::pow(xm, n);
    const double e_lobe = n * dx * std::pow(xm, n - 1) + 2 * u * lobe;
    const double f = kd * ndl + ks * std::pow(std::max(x, 0.0), n);
    return kd * 3 * u + ks * e_lobe + 3 * u * f;
}

// gooch (kd 0.6, cool 0, warm 0.45, alpha 0.25, beta 0.5, n 60, outline 0.2; one light of colour 1):
//   V·N < outline ? 0 : saturate(mix(k_cool, k_warm, (1 + N·L)/2) + max(R·V, 0)^n). saturate is
//   1-Lipschitz: it never enlarges an error.
double gooch_bound(const Point& p) {
    const double ndv = dot(p.V, p.N);
    if (std::fabs(ndv - double(0.2f)) <= 4 * u) return INFINITY; // the silhouette branch
    if (ndv < double(0.2f)) return 0;
    const double kc = 0.25 * double(0.6f), kw = double(0.45f) + 0.5 * double(0.6f);
    const double ndl = dot(p.N, p.L), t = 0.5 * (1 + ndl), dt = 0.5 * (3 * u + u) + u * t;
    const double mixv = kc * (1 - t) + kw * t,
                 d_mix = std::fabs(kw - kc) * dt + 4 * u * (kc + kw) + 4 * u * mixv;
    Vec R = add(scale(p.L, -1), scale(p.N, 2 * ndl));
    const double x = dot(R, p.V), dx = std::sqrt(3.0) * 10 * u + 3 * u, n = 60;
    const double xm = std::max(x + dx, 0.0);
    const double e_lobe = n * dx * std::pow(xm, n - 1) + 2 * u * std::pow(xm, n);
    return d_mix + e_lobe + 2 * u * (mixv + std::pow(xm, n));
}

// toon (bands 3, highlight_size 0.04, rim_width 0.25; one light of colour 1, no ambient): piecewise
// constant in N·L, N·H and V·N, so away from its thresholds (where the two policies may rightly pick
// different bands) only the final mix and sums round: a few u of the colour.
double toon_bound(const Point& p) {
    auto near = [](double x, double threshold, double dx) { return std::fabs(x - threshold) <= dx + u; };
    const double ndl = std::clamp(dot(p.N, p.L), 0.0, 1.0), dn = 3 * u;
    for (int i = 0; i <= 3; ++i)
        if (near(ndl, double(float(i) / 3.0f), dn)) return INFINITY;
    const double eH = eH_of(p);
    if (!std::isfinite(eH)) return INFINITY;
    Vec s = add(p.L, p.V);
    const double ndh = dot(p.N, scale(s, 1 / len(s)));
    if (near(ndh, double(1.0f - 0.04f), std::sqrt(3.0) * eH + 3 * u)) return INFINITY;
    const double edge = 1 - std::clamp(dot(p.V, p.N), 0.0, 1.0);
    if (near(edge, double(1.0f - 0.25f), 4 * u) || near(edge, double(1.0f - 1.25f * 0.25f), 4 * u))
        return INFINITY;
    return 8 * u * 3.0; // the colour is below 3 (base + highlight + rim)
}

Vec perpendicular(Vec N) {
    Vec a = std::fabs(N.x) < 0.9 ? Vec{1, 0, 0} : Vec{0, 1, 0};
    Vec t = add(a, scale(N, -dot(a, N)));
    return unit_float(t);
}
Vec cross(Vec a, Vec b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

std::string read_file(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(FloatVsDouble, ExampleMaterialsAndPhongClassicStayWithinTheirDerivedBounds) {
    auto vec = [](double a, double b, double c) { return Constant{Type::Vec3, {a, b, c, 0}}; };
    const ExampleCase cases[] = {
        {"metal", {vec(0.29, 0.29, 0.29), Constant::f(400)}, metal_bound},
        {"plastic", {vec(0.7, 0.7, 0.7), Constant::f(1.5), Constant::f(180), Constant::f(1)}, plastic_bound},
        {"ward_brushed",
         {vec(0.02, 0.02, 0.02), vec(0.85, 0.85, 0.85), Constant::f(0.3), Constant::f(0.05)},
         ward_bound},
        {"phong_classic",
         {vec(0.1, 0.1, 0.1), vec(0.7, 0.7, 0.7), vec(0.5, 0.5, 0.5), Constant::f(32)},
         phong_classic_bound},
        {"gooch",
         {vec(0.6, 0.6, 0.6), vec(0, 0, 0.55), vec(0.45, 0.45, 0), Constant::f(0.25), Constant::f(0.5),
          Constant::f(60), Constant::f(0.2)},
         gooch_bound},
        {"toon",
         {vec(0.25, 0.55, 0.95), vec(0.05, 0.08, 0.25), Constant::i(3), vec(1, 1, 1), Constant::f(0.04),
          vec(0.9, 0.95, 1.0), Constant::f(0.25)},
         toon_bound},
    };
    const auto points = inputs(3000);
    for (const ExampleCase& ec : cases) {
        const std::string name = ec.name;
        const bool stdlib = name == "phong_classic";
        auto c = test::compile_ok(
            stdlib ? "" : read_file(std::string(LOBE_SOURCE_DIR) + "/examples/materials/" + name + ".lobe"));
        const MaterialDecl* mat = c->find_material(name);
        ASSERT_NE(mat, nullptr) << name;
        Module m = c->lower(*mat);
        EvalInputs in;
        for (const Constant& p : ec.params) in.params.push_back(round_to(p, MathPolicy::Exact));
        double worst = 0;
        int checked = 0;
        for (const auto& [L, V, N] : points) {
            const Vec T = perpendicular(N), B = unit_float(cross(N, T));
            const Point p{L, V, N, T, B};
            const double bound = ec.bound(p);
            if (!std::isfinite(bound)) continue;
            in.globals[static_cast<int>(GlobalId::N)] = in.globals[static_cast<int>(GlobalId::Ng)] = konst(N);
            in.globals[static_cast<int>(GlobalId::V)] = konst(V);
            in.globals[static_cast<int>(GlobalId::T)] = konst(T);
            in.globals[static_cast<int>(GlobalId::B)] = konst(B);
            if (m.form == MaterialForm::Brdf)
                in.args = {konst(L), konst(V), konst(N)};
            else
                in.lights = {EvalLight{konst(L), Constant{Type::Vec3, {1, 1, 1, 0}}, Constant::f(INFINITY)}};
            EvalResult f = evaluate(m, in, MathPolicy::Exact), d = evaluate(m, in, MathPolicy::Double);
            ASSERT_TRUE(f.ok && d.ok) << f.error << d.error;
            const double err = std::fabs(f.value.v[0] - d.value.v[0]);
            EXPECT_LE(err, bound) << name << " L.N=" << dot(L, N) << " V.N=" << dot(V, N) << ": float "
                                  << f.value.v[0] << ", double " << d.value.v[0];
            if (bound > 0) worst = std::max(worst, err / bound);
            ++checked;
        }
        EXPECT_GT(checked, 5000) << name;
        if (name != "toon") { // not vacuous (toon: piecewise constant)
            EXPECT_GT(worst, 1e-3) << name;
        }
        RecordProperty(name, std::to_string(worst));
    }
}

} // namespace
} // namespace lobe
