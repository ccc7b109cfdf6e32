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
// float-exact unit vector (what the rasterizer hands both policies)
Vec unit_float(Vec a) {
    Vec n = scale(a, 1 / len(a));
    return {double(float(n.x)), double(float(n.y)), double(float(n.z))};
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

} // namespace
} // namespace lobe
