#include "lang/ir/eval_op.h"

#include <algorithm>
#include <cassert>

#include "lang/ir/semantics.h"

namespace lobe {

Constant round_to(Constant c, Precision p) {
    if (p == Precision::Float && is_float_based(c.type))
        for (int k = 0; k < width(c.type); ++k) c.v[k] = static_cast<float>(c.v[k]);
    return c;
}

namespace {

template <class T> struct Eval {
    static void load(const Constant& c, T* out) {
        for (int k = 0; k < width(c.type); ++k) out[k] = static_cast<T>(c.v[k]);
    }
    static int32_t ival(const Constant& c) { return static_cast<int32_t>(c.v[0]); }

    static T cw1(Op op, T a) {
        switch (op) {
        case Op::Neg: return -a;
        case Op::Abs: return sem::abs(a);
        case Op::Sign: return sem::sign(a);
        case Op::Floor: return sem::floor(a);
        case Op::Ceil: return sem::ceil(a);
        case Op::Fract: return sem::fract(a);
        case Op::Sqrt: return sem::sqrt(a);
        case Op::InverseSqrt: return sem::inversesqrt(a);
        case Op::Exp: return sem::exp(a);
        case Op::Exp2: return sem::exp2(a);
        case Op::Log: return sem::log(a);
        case Op::Log2: return sem::log2(a);
        case Op::Sin: return sem::sin(a);
        case Op::Cos: return sem::cos(a);
        case Op::Tan: return sem::tan(a);
        case Op::Asin: return sem::asin(a);
        case Op::Acos: return sem::acos(a);
        case Op::Atan: return sem::atan(a);
        case Op::Radians: return sem::radians(a);
        case Op::Degrees: return sem::degrees(a);
        default: assert(false); return a;
        }
    }
    static T cw2(Op op, T a, T b) {
        switch (op) {
        case Op::Add: return a + b;
        case Op::Sub: return a - b;
        case Op::Mul: return a * b;
        case Op::Div: return sem::div(a, b);
        case Op::Atan2: return sem::atan2(a, b);
        case Op::Pow: return sem::pow(a, b);
        case Op::Mod: return sem::mod(a, b);
        case Op::Min: return sem::min(a, b);
        case Op::Max: return sem::max(a, b);
        case Op::Step: return sem::step(a, b);
        default: assert(false); return a;
        }
    }
    static T cw3(Op op, T a, T b, T c) {
        switch (op) {
        case Op::Clamp: return sem::clamp(a, b, c);
        case Op::Mix: return sem::mix(a, b, c);
        case Op::Smoothstep: return sem::smoothstep(a, b, c);
        default: assert(false); return a;
        }
    }

    static Constant run(Op op, int imm, Type result, std::span<const Constant> args) {
        Constant out{result, {}};
        const int n = args.empty() ? 0 : width(args[0].type);
        T a[4] = {}, b[4] = {}, c[4] = {}, r[4] = {};
        if (args.size() > 0 && is_float_based(args[0].type)) load(args[0], a);
        if (args.size() > 1 && is_float_based(args[1].type)) load(args[1], b);
        if (args.size() > 2 && is_float_based(args[2].type)) load(args[2], c);
        auto store = [&](const T* vals, int count) {
            for (int k = 0; k < count; ++k) out.v[k] = static_cast<double>(vals[k]);
        };
        const uint32_t flags = op_info(op).flags;

        // int arithmetic
        if ((flags & CW) && !args.empty() && args[0].type == Type::Int) {
            int32_t x = ival(args[0]), y = args.size() > 1 ? ival(args[1]) : 0, v = 0;
            switch (op) {
            case Op::Neg: v = sem::ineg(x); break;
            case Op::Add: v = sem::iadd(x, y); break;
            case Op::Sub: v = sem::isub(x, y); break;
            case Op::Mul: v = sem::imul(x, y); break;
            case Op::Div: v = sem::idiv(x, y); break;
            default: assert(false);
            }
            return Constant::i(v);
        }
        if (flags & CW) {
            for (int k = 0; k < n; ++k) {
                switch (args.size()) {
                case 1: r[k] = cw1(op, a[k]); break;
                case 2: r[k] = cw2(op, a[k], b[k]); break;
                default: r[k] = cw3(op, a[k], b[k], c[k]); break;
                }
            }
            store(r, n);
            return out;
        }
        switch (op) {
        case Op::Rem: return Constant::i(sem::irem(ival(args[0]), ival(args[1])));
        case Op::Lt:
        case Op::Le:
        case Op::Gt:
        case Op::Ge: {
            // int and float scalars; ints compare exactly as doubles
            double x = args[0].v[0], y = args[1].v[0];
            if (args[0].type == Type::Float) x = static_cast<double>(a[0]), y = static_cast<double>(b[0]);
            bool v = op == Op::Lt ? x < y : op == Op::Le ? x <= y : op == Op::Gt ? x > y : x >= y;
            return Constant::b(v);
        }
        case Op::Eq:
        case Op::Ne: {
            bool eq = true;
            for (int k = 0; k < width(args[0].type); ++k) {
                double x = args[0].v[k], y = args[1].v[k];
                if (is_float_based(args[0].type))
                    x = static_cast<double>(a[k]), y = static_cast<double>(b[k]);
                eq = eq && x == y;
            }
            return Constant::b(op == Op::Eq ? eq : !eq);
        }
        case Op::And: return Constant::b(args[0].v[0] != 0 && args[1].v[0] != 0);
        case Op::Or: return Constant::b(args[0].v[0] != 0 || args[1].v[0] != 0);
        case Op::Xor: return Constant::b((args[0].v[0] != 0) != (args[1].v[0] != 0));
        case Op::Not: return Constant::b(args[0].v[0] == 0);
        case Op::Select: return args[0].v[0] != 0 ? args[1] : args[2];
        case Op::Convert: {
            const Constant& x = args[0];
            switch (result) {
            case Type::Bool: return Constant::b(x.v[0] != 0); // NaN -> true, as C++ and GLSL's bool(NaN)
            case Type::Int:
                if (x.type == Type::Float) return Constant::i(sem::to_int(a[0]));
                return Constant::i(static_cast<int32_t>(x.v[0]));
            case Type::Float: {
                T v = x.type == Type::Float ? a[0] : static_cast<T>(x.v[0]);
                return Constant::f(static_cast<double>(v));
            }
            default: assert(false); return x;
            }
        }
        case Op::Splat: return Constant::splat(result, static_cast<double>(a[0]));
        case Op::Construct: {
            int k = 0;
            for (const auto& arg : args)
                for (int j = 0; j < width(arg.type); ++j)
                    out.v[k++] = static_cast<double>(static_cast<T>(arg.v[j]));
            return out;
        }
        case Op::Swizzle: {
            for (int k = 0; k < swizzle_count(imm); ++k) r[k] = a[swizzle_comp(imm, k)];
            store(r, swizzle_count(imm));
            return out;
        }
        case Op::Insert: {
            for (int k = 0; k < n; ++k) r[k] = a[k];
            for (int k = 0; k < swizzle_count(imm); ++k)
                r[swizzle_comp(imm, k)] = width(args[1].type) > 1 ? b[k] : b[0];
            store(r, n);
            return out;
        }
        case Op::ExtractDyn: {
            int i = std::clamp<int32_t>(ival(args[1]), 0, n - 1);
            return Constant::f(static_cast<double>(a[i]));
        }
        case Op::InsertDyn: {
            int i = std::clamp<int32_t>(ival(args[1]), 0, n - 1);
            for (int k = 0; k < n; ++k) r[k] = a[k];
            r[i] = c[0];
            store(r, n);
            return out;
        }
        case Op::Dot: return Constant::f(static_cast<double>(sem::dot(a, b, n)));
        case Op::Length: return Constant::f(static_cast<double>(sem::length(a, n)));
        case Op::Distance: return Constant::f(static_cast<double>(sem::distance(a, b, n)));
        case Op::Normalize:
            sem::normalize(a, r, n);
            store(r, n);
            return out;
        case Op::Cross:
            sem::cross(a, b, r);
            store(r, 3);
            return out;
        case Op::Reflect:
            sem::reflect(a, b, r, n);
            store(r, n);
            return out;
        case Op::Refract:
            sem::refract(a, b, c[0], r, n);
            store(r, n);
            return out;
        case Op::Faceforward:
            sem::faceforward(a, b, c, r, n);
            store(r, n);
            return out;
        default: assert(false && "not a pure op"); return out;
        }
    }
};

} // namespace

Constant eval_pure_op(Op op, int imm, Type result, std::span<const Constant> args, Precision p) {
    if (p == Precision::Float) return Eval<float>::run(op, imm, result, args);
    return Eval<double>::run(op, imm, result, args);
}

} // namespace lobe
