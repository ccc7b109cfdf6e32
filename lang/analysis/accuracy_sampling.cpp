#include "lang/analysis/accuracy_sampling.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace lobe {
namespace {

using V3 = std::array<double, 3>;

// splitmix64: a tiny generator whose output is the same everywhere (std's distributions are not).
struct Rng {
    uint64_t s;
    uint64_t next() {
        uint64_t z = (s += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1p-53; } // [0, 1)
    double range(double lo, double hi) { return lo + (hi - lo) * uniform(); }
};

double dot(const V3& a, const V3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
V3 axpy(double a, const V3& x, double b, const V3& y) {
    return {a * x[0] + b * y[0], a * x[1] + b * y[1], a * x[2] + b * y[2]};
}
// x rounded to float, through the evaluator's own rounding (round_to), one component at a time: g++
// 12.2's SLP vectorizer (-O2 and up) drops the round trip double(float(x)) on two lanes of straight-line
// code such as {double(float(a)), double(float(b)), double(float(c))}, which would hand the material
// inputs that are not floats.
double to_float(double x) {
    return round_to(Constant::f(x), MathPolicy::Exact).v[0];
}
V3 to_float(const V3& v) {
    return {to_float(v[0]), to_float(v[1]), to_float(v[2])};
}

// An orthonormal basis (t, b, a) around the unit vector a (Duff et al. 2017, as the renderer builds T, B).
void frame(const V3& a, V3& t, V3& b) {
    const double s = a[2] >= 0 ? 1.0 : -1.0;
    const double k = -1.0 / (s + a[2]);
    t = {1.0 + s * a[0] * a[0] * k, s * a[0] * a[1] * k, -s * a[0]};
    b = {a[0] * a[1] * k, s + a[1] * a[1] * k, -a[1]};
}

V3 on_sphere(Rng& r) {
    const double z = r.range(-1, 1), phi = 2 * M_PI * r.uniform(), s = std::sqrt(std::max(0.0, 1 - z * z));
    return {s * std::cos(phi), s * std::sin(phi), z};
}
// A random unit vector perpendicular to the unit vector a.
V3 perpendicular(const V3& a, Rng& r) {
    V3 t, b;
    frame(a, t, b);
    const double phi = 2 * M_PI * r.uniform();
    return axpy(std::cos(phi), t, std::sin(phi), b);
}
// Uniform over the hemisphere around n (cos θ uniform in [0, 1)).
V3 on_hemisphere(const V3& n, Rng& r) {
    const double c = r.uniform();
    return axpy(c, n, std::sqrt(1 - c * c), perpendicular(n, r));
}
// The unit vector at angle alpha from the unit vector a, toward the unit vector w ⊥ a.
V3 toward(const V3& a, double alpha, const V3& w) {
    return axpy(std::cos(alpha), a, std::sin(alpha), w);
}

// The angle to a hard case: exactly 0 one time in eight, else 2^-e radians, e uniform in [1, 24]
// (log-uniform down to about float's resolution, as floating-point error analysis looks at it).
double approach_angle(Rng& r) {
    if (r.next() % 8 == 0) return 0;
    return std::exp2(-r.range(1, 24));
}

Constant vec3(const V3& v) {
    return Constant{Type::Vec3, {v[0], v[1], v[2], 0}};
}

// One component of a non-bool parameter: its range's ends one time in eight each, else across the range
// (log-uniform where it spans two decades or more of positive values), rounded as the type holds it.
double param_component(const IrParam& p, Rng& r, int k) {
    const bool has_range = p.lo && p.hi;
    double lo = has_range ? p.lo->v[0] : 0, hi = has_range ? p.hi->v[0] : 1;
    if (!has_range && !p.is_color) return p.def.v[k]; // unbounded: the default
    const uint64_t pick = r.next() % 8;
    double x = pick == 0                    ? lo
               : pick == 1                  ? hi
               : (lo > 0 && hi >= 100 * lo) ? std::exp(r.range(std::log(lo), std::log(hi)))
                                            : r.range(lo, hi);
    if (p.type == Type::Int) return std::min(hi, std::floor(x + 0.5));
    return to_float(x);
}

Constant param_value(const IrParam& p, Rng& r) {
    if (p.type == Type::Bool) return Constant::b(r.next() & 1);
    Constant c{p.type, {}};
    for (int k = 0; k < width(p.type); ++k) c.v[k] = param_component(p, r, k);
    return c;
}

// Directions for one sample of `kind`: false when rounding to float left L or V below N's horizon.
bool directions(SampleKind kind, Rng& r, AccuracySample& s) {
    const V3 N = on_sphere(r);
    V3 L = on_hemisphere(N, r), V = on_hemisphere(N, r);
    const double alpha = kind == SampleKind::Uniform ? 0 : approach_angle(r);
    auto facing = [&](const V3& w) { return dot(N, w) < 0 ? V3{-w[0], -w[1], -w[2]} : w; }; // N·w >= 0
    switch (kind) {
    case SampleKind::Uniform: break;
    case SampleKind::GrazingL: L = toward(perpendicular(N, r), alpha, N); break;
    case SampleKind::GrazingV: V = toward(perpendicular(N, r), alpha, N); break;
    case SampleKind::LtoN: L = alpha == 0 ? N : toward(N, alpha, perpendicular(N, r)); break;
    case SampleKind::VtoN: V = alpha == 0 ? N : toward(N, alpha, perpendicular(N, r)); break;
    case SampleKind::LtoV: L = alpha == 0 ? V : toward(V, alpha, facing(perpendicular(V, r))); break;
    case SampleKind::LtoMirror: {
        const V3 R = axpy(2 * dot(N, V), N, -1, V);
        L = toward(R, alpha, facing(perpendicular(R, r)));
        break;
    }
    }
    // rounded to float as the renderer hands them over (L = N etc. stay exactly equal)
    const V3 Nf = to_float(N), Lf = to_float(L), Vf = to_float(V);
    if (dot(Nf, Lf) < 0 || dot(Nf, Vf) < 0) return false;
    for (int k = 0; k < 3; ++k) s.L[k] = Lf[k], s.V[k] = Vf[k], s.N[k] = Nf[k];
    s.kind = kind;
    s.distance = alpha;
    return true;
}

void fill_inputs(const Module& m, Rng& r, AccuracySample& s) {
    EvalInputs& in = s.inputs;
    const V3 N{s.N[0], s.N[1], s.N[2]}, L{s.L[0], s.L[1], s.L[2]}, V{s.V[0], s.V[1], s.V[2]};
    V3 T, B;
    frame(N, T, B);
    auto set = [&](GlobalId g, Constant c) { in.globals[static_cast<int>(g)] = c; };
    auto unit_box = [&](double lo, double hi) {
        return to_float({r.range(lo, hi), r.range(lo, hi), r.range(lo, hi)});
    };
    set(GlobalId::N, vec3(N));
    set(GlobalId::Ng, vec3(N));
    set(GlobalId::V, vec3(V));
    set(GlobalId::T, vec3(to_float(T)));
    set(GlobalId::B, vec3(to_float(B)));
    set(GlobalId::P, vec3(unit_box(-1, 1)));
    set(GlobalId::UV, Constant{Type::Vec2, {to_float(r.uniform()), to_float(r.uniform()), 0, 0}});
    set(GlobalId::Ambient, vec3(unit_box(0, 1)));
    set(GlobalId::Environment, vec3(unit_box(0, 1)));
    EvalLight light;
    light.L = vec3(L);
    light.color = vec3(unit_box(0, 1));
    light.distance = Constant::f(to_float(std::exp(r.range(std::log(1e-2), std::log(1e2)))));
    in.lights = {light};
    if (m.form == MaterialForm::Brdf) in.args = {vec3(L), vec3(V), vec3(N)};
    for (const IrParam& p : m.params) in.params.push_back(param_value(p, r));
}

std::string number(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.8g", x);
    return buf;
}

} // namespace

std::string_view sample_kind_text(SampleKind k) {
    switch (k) {
    case SampleKind::Uniform: return "uniform";
    case SampleKind::GrazingL: return "grazing L (N·L → 0)";
    case SampleKind::GrazingV: return "grazing V (N·V → 0)";
    case SampleKind::LtoN: return "L → N";
    case SampleKind::VtoN: return "V → N";
    case SampleKind::LtoV: return "L → V";
    case SampleKind::LtoMirror: return "L → mirror of V (N·H → 1)";
    }
    return "?";
}

std::vector<AccuracySample> accuracy_samples(const Module& m, int count, uint64_t seed) {
    constexpr SampleKind kApproaches[] = {SampleKind::GrazingL, SampleKind::GrazingV, SampleKind::LtoN,
                                          SampleKind::VtoN,     SampleKind::LtoV,     SampleKind::LtoMirror};
    constexpr int kKinds = 1 + std::size(kApproaches);
    std::vector<AccuracySample> out;
    Rng r{seed};
    const int uniform = (count + 7) / 8;
    for (int i = 0; i < count; ++i) {
        const SampleKind kind = i < uniform ? SampleKind::Uniform : kApproaches[(i - uniform) % (kKinds - 1)];
        AccuracySample s;
        bool ok = false;
        for (int tries = 0; tries < 64 && !ok; ++tries) ok = directions(kind, r, s);
        if (!ok) continue; // practically never: 64 draws all rounded below the horizon
        fill_inputs(m, r, s);
        out.push_back(std::move(s));
    }
    return out;
}

std::string describe_sample(const Module& m, const AccuracySample& s) {
    const V3 N{s.N[0], s.N[1], s.N[2]}, L{s.L[0], s.L[1], s.L[2]}, V{s.V[0], s.V[1], s.V[2]};
    std::string out =
        "N·L = " + number(dot(N, L)) + ", N·V = " + number(dot(N, V)) + ", L·V = " + number(dot(L, V));
    for (size_t k = 0; k < m.params.size() && k < s.inputs.params.size(); ++k)
        out += ", " + m.params[k].name + " = " + s.inputs.params[k].to_string();
    return out;
}

} // namespace lobe
