#include "lang/passes/reflection.h"

#include <cmath>
#include <stdexcept>

#include "lang/ir/builder.h"

namespace lobe {

Module wrap_brdf(const Module& m, const ReflectionOptions& opts) {
    if (m.form != MaterialForm::Brdf) throw std::invalid_argument("wrap_brdf: not a brdf-form material");
    Module out = m;
    int brdf = m.entry;
    Function f;
    f.name = "reflect";
    f.ret = Type::Vec3;
    f.values.assign(1, Type::Void);
    f.loc = m.loc;
    Builder b(f);
    ValueId N = b.global(GlobalId::N, Type::Vec3);
    ValueId V = b.global(GlobalId::V, Type::Vec3);
    int c = b.var("c", Type::Vec3);
    b.store(c, b.vec3(0, 0, 0));
    if (opts.ambient) {
        ValueId amb = b.global(GlobalId::Ambient, Type::Vec3);
        ValueId fr = b.call(brdf, Type::Vec3, {N, V, N});
        ValueId e = b.op(Op::Mul, {amb, b.splat(b.f(M_PI), Type::Vec3)});
        b.store(c, b.op(Op::Add, {b.load(c), b.op(Op::Mul, {e, fr})}));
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
        ValueId T = b.global(GlobalId::T, Type::Vec3);
        ValueId B = b.global(GlobalId::B, Type::Vec3);
        ValueId weight = b.op(Op::Mul, {env, b.splat(b.f(M_PI / K), Type::Vec3)});
        int k = b.var("k", Type::Int);
        b.store(k, b.konst(Constant::i(0)));
        const double golden = M_PI * (3.0 - std::sqrt(5.0));
        b.loop(
            K,
            [&] {
                ValueId kv = b.load(k);
                b.if_(b.op(Op::Not, {b.op(Op::Lt, {kv, b.konst(Constant::i(K))})}), [&] { b.brk(); });
                ValueId kf = b.convert(kv, Type::Float);
                ValueId u = b.op(Op::Div, {b.op(Op::Add, {kf, b.f(0.5)}), b.f(K)});
                ValueId r = b.op(Op::Sqrt, {u});
                ValueId phi = b.op(Op::Mul, {kf, b.f(golden)});
                ValueId x = b.op(Op::Mul, {r, b.op(Op::Cos, {phi})});
                ValueId y = b.op(Op::Mul, {r, b.op(Op::Sin, {phi})});
                ValueId z = b.op(Op::Sqrt, {b.op(Op::Sub, {b.f(1), u})});
                ValueId dir = b.op(Op::Add, {b.op(Op::Add, {b.op(Op::Mul, {T, b.splat(x, Type::Vec3)}),
                                                            b.op(Op::Mul, {B, b.splat(y, Type::Vec3)})}),
                                             b.op(Op::Mul, {N, b.splat(z, Type::Vec3)})});
                ValueId fr = b.call(brdf, Type::Vec3, {dir, V, N});
                b.store(c, b.op(Op::Add, {b.load(c), b.op(Op::Mul, {weight, fr})}));
            },
            [&] {
                b.store(k, b.op(Op::Add, {b.load(k), b.konst(Constant::i(1))}));
            });
    }
    b.ret(b.load(c));
    out.functions.push_back(std::move(f));
    out.entry = static_cast<int>(out.functions.size() - 1);
    out.form = MaterialForm::Surface;
    return out;
}

} // namespace lobe
