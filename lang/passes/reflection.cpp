#include "lang/passes/reflection.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lang/ir/builder.h"

namespace lobe {

namespace {

struct SchemeEntry {
    EnvScheme id;
    std::string_view name, doc;
};
constexpr SchemeEntry kSchemes[] = {
#define X(id, name, doc) {EnvScheme::id, name, doc},
    LOBE_ENV_SCHEMES(X)
#undef X
};

ValueId ic(Builder& b, int v) {
    return b.konst(Constant::i(v));
}

// One step of the Park-Miller minimal standard generator, s' = 16807 s mod (2^31 - 1), by Schrage's
// method: every intermediate stays below 2^31, so 32-bit ints compute it exactly on both back ends.
ValueId park_miller(Builder& b, ValueId s) {
    ValueId hi = b.op(Op::Div, {s, ic(b, 127773)});
    ValueId lo = b.op(Op::Sub, {s, b.op(Op::Mul, {hi, ic(b, 127773)})});
    ValueId t = b.op(Op::Sub, {b.op(Op::Mul, {lo, ic(b, 16807)}), b.op(Op::Mul, {hi, ic(b, 2836)})});
    return b.op(Op::Select, {b.op(Op::Gt, {t, ic(b, 0)}), t, b.op(Op::Add, {t, ic(b, 2147483647)})});
}

// Advances the generator held in variable `state` and returns a uniform number in [0, 1): the
// state's top 24 bits (s / 128 < 2^24 converts to float exactly) times 2^-24.
ValueId draw(Builder& b, int state) {
    ValueId s = park_miller(b, b.load(state));
    b.store(state, s);
    return b.op(Op::Mul, {b.convert(b.op(Op::Div, {s, ic(b, 128)}), Type::Float), b.f(std::ldexp(1.0, -24))});
}

// The base-2 radical inverse of k < 2^bits (bit-reversed k / 2^bits), unrolled: exact in float.
ValueId radical_inverse(Builder& b, ValueId k, int bits) {
    ValueId acc = b.f(0);
    double scale = 0.5;
    for (int i = 0; i < bits; ++i, scale *= 0.5) {
        ValueId half = b.op(Op::Div, {k, ic(b, 2)});
        ValueId bit = b.op(Op::Sub, {k, b.op(Op::Mul, {half, ic(b, 2)})});
        acc = b.op(Op::Add, {acc, b.op(Op::Mul, {b.convert(bit, Type::Float), b.f(scale)})});
        k = half;
    }
    return acc;
}

struct TangentFrame {
    ValueId T, B, N;
};

// T x + B y + N z: a direction given in the tangent frame.
ValueId to_world(Builder& b, const TangentFrame& f, ValueId x, ValueId y, ValueId z) {
    return b.op(Op::Add, {b.op(Op::Add, {b.op(Op::Mul, {f.T, b.splat(x, Type::Vec3)}),
                                         b.op(Op::Mul, {f.B, b.splat(y, Type::Vec3)})}),
                          b.op(Op::Mul, {f.N, b.splat(z, Type::Vec3)})});
}

// The cosine-distributed golden-angle spiral's k-th of K directions: u = (k + 0.5)/K, r = sqrt(u),
// φ = k · golden angle, ω = T r cos φ + B r sin φ + N sqrt(1 − u) (pdf cos θ / π).
ValueId spiral_direction(Builder& b, const TangentFrame& fr, ValueId kf, int K) {
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    ValueId u = b.op(Op::Div, {b.op(Op::Add, {kf, b.f(0.5)}), b.f(K)});
    ValueId r = b.op(Op::Sqrt, {u});
    ValueId phi = b.op(Op::Mul, {kf, b.f(golden)});
    ValueId x = b.op(Op::Mul, {r, b.op(Op::Cos, {phi})});
    ValueId y = b.op(Op::Mul, {r, b.op(Op::Sin, {phi})});
    ValueId z = b.op(Op::Sqrt, {b.op(Op::Sub, {b.f(1), u})});
    return to_world(b, fr, x, y, z);
}

// Uniform over the hemisphere from (u1, u2) in [0,1)^2: cos θ = u1, φ = 2π u2 (pdf 1 / 2π).
ValueId uniform_direction(Builder& b, const TangentFrame& fr, ValueId u1, ValueId u2) {
    ValueId r = b.op(Op::Sqrt, {b.op(Op::Max, {b.op(Op::Sub, {b.f(1), b.op(Op::Mul, {u1, u1})}), b.f(0)})});
    ValueId phi = b.op(Op::Mul, {u2, b.f(2 * M_PI)});
    ValueId x = b.op(Op::Mul, {r, b.op(Op::Cos, {phi})}); // statements: C++ leaves argument order open
    ValueId y = b.op(Op::Mul, {r, b.op(Op::Sin, {phi})});
    return to_world(b, fr, x, y, u1);
}

// A counted loop `for (k = 0; k < K; ++k) body(k)` in the IR's structured form.
void counted_loop(Builder& b, const char* name, int K, const std::function<void(ValueId)>& body) {
    int k = b.var(name, Type::Int);
    b.store(k, ic(b, 0));
    b.loop(
        K,
        [&] {
            ValueId kv = b.load(k);
            b.if_(b.op(Op::Not, {b.op(Op::Lt, {kv, ic(b, K)})}), [&] { b.brk(); });
            body(kv);
        },
        [&] {
            b.store(k, b.op(Op::Add, {b.load(k), ic(b, 1)}));
        });
}

// The largest divisor of K not above sqrt(K): the stratified grid is n x (K / n).
int grid_rows(int K) {
    int n = static_cast<int>(std::sqrt(static_cast<double>(K)));
    while (n > 1 && K % n != 0) --n;
    return std::max(n, 1);
}

int bits_for(int K) {
    int bits = 1;
    while ((1 << bits) < K) ++bits;
    return bits;
}

} // namespace

std::string_view env_scheme_name(EnvScheme s) {
    return kSchemes[static_cast<int>(s)].name;
}
std::string_view env_scheme_doc(EnvScheme s) {
    return kSchemes[static_cast<int>(s)].doc;
}
std::optional<EnvScheme> env_scheme_from_name(std::string_view name) {
    for (const auto& e : kSchemes)
        if (e.name == name) return e.id;
    return std::nullopt;
}
std::string env_scheme_names() {
    std::string out;
    for (const auto& e : kSchemes) out += (out.empty() ? "" : ", ") + std::string(e.name);
    return out;
}

std::vector<std::string> env_scheme_list() {
    std::vector<std::string> out;
    for (const auto& e : kSchemes) out.emplace_back(e.name);
    return out;
}

EnvScheme effective_env_scheme(const Module& m, EnvScheme asked) {
    if (asked == EnvScheme::Lobe && (m.sample_fn < 0 || m.pdf_fn < 0)) return EnvScheme::Cosine;
    return asked;
}

Module wrap_brdf(const Module& m, const ReflectionOptions& opts) {
    if (m.form != MaterialForm::Brdf) throw std::invalid_argument("wrap_brdf: not a brdf-form material");
    Module out = m;
    int brdf = m.entry;
    Function f;
    f.name = "reflect";
    f.ret = Type::Vec3;
    f.values.assign(1, Type::Void);
    f.loc = m.loc;
    Builder b(f, m.math); // the pipeline sets the policy first: weights such as π/K at its precision
    ValueId N = b.global(GlobalId::N, Type::Vec3);
    ValueId V = b.global(GlobalId::V, Type::Vec3);
    int c = b.var("c", Type::Vec3);
    b.store(c, b.vec3(0, 0, 0));
    // c += term(), with c loaded before the term is built (the IR's order, pinned by golden files)
    auto accumulate = [&](const std::function<ValueId()>& term) {
        ValueId cur = b.load(c);
        b.store(c, b.op(Op::Add, {cur, term()}));
    };
    if (opts.ambient) {
        ValueId amb = b.global(GlobalId::Ambient, Type::Vec3);
        ValueId fr = b.call(brdf, Type::Vec3, {N, V, N});
        ValueId e = b.op(Op::Mul, {amb, b.splat(b.f(M_PI), Type::Vec3)});
        accumulate([&] { return b.op(Op::Mul, {e, fr}); });
    }
    if (opts.lights) {
        b.foreach_light([&] {
            ValueId L = b.light(LightFieldId::L, Type::Vec3);
            ValueId col = b.light(LightFieldId::Color, Type::Vec3);
            ValueId fr = b.call(brdf, Type::Vec3, {L, V, N});
            ValueId ndl = b.op(Op::Max, {b.op(Op::Dot, {N, L}), b.f(0)});
            ValueId term = b.op(Op::Mul, {b.op(Op::Mul, {col, fr}), b.splat(ndl, Type::Vec3)});
            b.store(c, b.op(Op::Add, {b.load(c), term}));
        });
    }
    if (opts.env_samples > 0) {
        const int K = opts.env_samples;
        ValueId env = b.global(GlobalId::Environment, Type::Vec3);
        const TangentFrame frame{b.global(GlobalId::T, Type::Vec3), b.global(GlobalId::B, Type::Vec3), N};
        const EnvScheme scheme = effective_env_scheme(m, opts.env_scheme);
        // env · brdf(ω) · weight: the estimator's term for one direction
        auto add_sample = [&](ValueId dir, ValueId weight) {
            ValueId fr = b.call(brdf, Type::Vec3, {dir, V, N});
            accumulate([&] { return b.op(Op::Mul, {weight, fr}); });
        };
        int state = -1;
        if (scheme == EnvScheme::Random || scheme == EnvScheme::Stratified) {
            state = b.var("rng", Type::Int);
            b.store(state, ic(b, std::clamp(opts.env_seed, 1, 2147483646)));
        }
        switch (scheme) {
        case EnvScheme::Cosine: { // pdf cos θ / π: weight π / K, exact for Lambert
            ValueId weight = b.op(Op::Mul, {env, b.splat(b.f(M_PI / K), Type::Vec3)});
            counted_loop(b, "k", K, [&](ValueId kv) {
                add_sample(spiral_direction(b, frame, b.convert(kv, Type::Float), K), weight);
            });
            break;
        }
        case EnvScheme::Random:
        case EnvScheme::Stratified:
        case EnvScheme::Hammersley: { // pdf 1 / 2π: weight 2π cos θ / K
            const int rows = grid_rows(K), cols = K / rows;
            counted_loop(b, "k", K, [&](ValueId kv) {
                ValueId u1, u2;
                if (scheme == EnvScheme::Random) {
                    u1 = draw(b, state);
                    u2 = draw(b, state);
                } else if (scheme == EnvScheme::Stratified) {
                    ValueId row = b.op(Op::Div, {kv, ic(b, cols)});
                    ValueId col = b.op(Op::Sub, {kv, b.op(Op::Mul, {row, ic(b, cols)})});
                    u1 = b.op(Op::Div,
                              {b.op(Op::Add, {b.convert(row, Type::Float), draw(b, state)}), b.f(rows)});
                    u2 = b.op(Op::Div,
                              {b.op(Op::Add, {b.convert(col, Type::Float), draw(b, state)}), b.f(cols)});
                } else {
                    u1 = b.op(Op::Div, {b.op(Op::Add, {b.convert(kv, Type::Float), b.f(0.5)}), b.f(K)});
                    u2 = radical_inverse(b, kv, bits_for(K));
                }
                ValueId dir = uniform_direction(b, frame, u1, u2);
                ValueId w = b.op(Op::Mul, {u1, b.f(2 * M_PI / K)});
                add_sample(dir, b.op(Op::Mul, {env, b.splat(w, Type::Vec3)}));
            });
            break;
        }
        case EnvScheme::Lobe: {
            // Balance heuristic over Kc cosine and Kl lobe directions: each direction ω, from either
            // technique, weighs cos θ / (Kc cos θ / π + Kl pdf_brdf(ω)). A non-finite quotient is 0
            // (lobe's div), so a direction below the horizon or of zero density adds nothing.
            const int Kl = K / 2, Kc = K - Kl;
            auto mis_sample = [&](ValueId dir) {
                ValueId cosine = b.op(Op::Max, {b.op(Op::Dot, {N, dir}), b.f(0)});
                ValueId pdf = b.call(m.pdf_fn, Type::Float, {dir, V, N});
                ValueId den =
                    b.op(Op::Add, {b.op(Op::Mul, {cosine, b.f(Kc / M_PI)}), b.op(Op::Mul, {pdf, b.f(Kl)})});
                ValueId w = b.op(Op::Div, {cosine, den});
                ValueId weight = b.op(Op::Mul, {env, b.splat(w, Type::Vec3)});
                add_sample(dir, weight);
            };
            counted_loop(b, "k", Kc, [&](ValueId kv) {
                mis_sample(spiral_direction(b, frame, b.convert(kv, Type::Float), Kc));
            });
            if (Kl > 0)
                counted_loop(b, "j", Kl, [&](ValueId jv) {
                    // a rank-1 lattice in [0,1)^2: ((j + 0.5) / Kl, frac(j · golden ratio)), the fraction
                    // in 15-bit fixed point so that ints compute it exactly (j < 2^15)
                    ValueId u1 =
                        b.op(Op::Div, {b.op(Op::Add, {b.convert(jv, Type::Float), b.f(0.5)}), b.f(Kl)});
                    ValueId frac = b.op(Op::Rem, {b.op(Op::Mul, {jv, ic(b, 20252)}), ic(b, 32768)});
                    ValueId u2 = b.op(Op::Mul, {b.convert(frac, Type::Float), b.f(1.0 / 32768)});
                    ValueId u = b.construct(Type::Vec2, {u1, u2});
                    mis_sample(b.call(m.sample_fn, Type::Vec3, {u, V, N}));
                });
            break;
        }
        }
    }
    b.ret(b.load(c));
    out.functions.push_back(std::move(f));
    out.entry = static_cast<int>(out.functions.size() - 1);
    out.form = MaterialForm::Surface;
    return out;
}

} // namespace lobe
