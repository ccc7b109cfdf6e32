#include "lang/ir/eval_op.h"

#include <cassert>

#include "lang/ir/op_table.h"

namespace lobe {

Constant round_to(Constant c, MathPolicy p) {
    if (p != MathPolicy::Double && is_float_based(c.type))
        for (int k = 0; k < width(c.type); ++k) c.v[k] = static_cast<float>(c.v[k]);
    return c;
}

namespace {

// One op on constants in policy P: operands are read into arrays of P::T (ints and bools as
// exact values), the op's semantics function is applied, the result stored back as doubles.
template <class P> struct Eval {
    using T = typename P::T;
    Op op;
    int imm;
    Type result;
    std::span<const Constant> args;
    T a[4] = {}, b[4] = {}, c[4] = {};

    Eval(Op o, int i, Type r, std::span<const Constant> as) : op(o), imm(i), result(r), args(as) {
        T* dst[3] = {a, b, c};
        for (size_t k = 0; k < args.size() && k < 3; ++k)
            if (is_float_based(args[k].type))
                for (int j = 0; j < width(args[k].type); ++j) dst[k][j] = static_cast<T>(args[k].v[j]);
    }
    int n() const { return args.empty() ? 0 : width(args[0].type); }
    int32_t ival(size_t k) const { return static_cast<int32_t>(args[k].v[0]); }
    bool bval(size_t k) const { return args[k].v[0] != 0; }
    Constant vec(const T* r, int count) const {
        Constant out{result, {}};
        for (int k = 0; k < count; ++k) out.v[k] = static_cast<double>(r[k]);
        return out;
    }

    template <class S> Constant operator()(S) const {
        constexpr Shape shape = S::shape;
        T r[4] = {};
        const int w = n();
        if constexpr (shape == Shape::Arith1 || shape == Shape::Arith2) {
            if (args[0].type == Type::Int) {
                if constexpr (shape == Shape::Arith1)
                    return Constant::i(S::fi(ival(0)));
                else
                    return Constant::i(S::fi(ival(0), ival(1)));
            }
            for (int k = 0; k < w; ++k) {
                if constexpr (shape == Shape::Arith1)
                    r[k] = S::template f<P>(a[k]);
                else
                    r[k] = S::template f<P>(a[k], b[k]);
            }
            return vec(r, w);
        } else if constexpr (shape == Shape::Int2) {
            return Constant::i(S::fi(ival(0), ival(1)));
        } else if constexpr (shape == Shape::Cw1 || shape == Shape::Lib1) {
            for (int k = 0; k < w; ++k) r[k] = S::template f<P>(a[k]);
            return vec(r, w);
        } else if constexpr (shape == Shape::Cw2 || shape == Shape::Lib2) {
            for (int k = 0; k < w; ++k) r[k] = S::template f<P>(a[k], b[k]);
            return vec(r, w);
        } else if constexpr (shape == Shape::Cw3) {
            for (int k = 0; k < w; ++k) r[k] = S::template f<P>(a[k], b[k], c[k]);
            return vec(r, w);
        } else if constexpr (shape == Shape::Ldexp) {
            return Constant::f(static_cast<double>(S::template f<P>(a[0], ival(1))));
        } else if constexpr (shape == Shape::Pred) {
            return Constant::b(S::f(a[0]));
        } else if constexpr (shape == Shape::Cmp) {
            if (args[0].type == Type::Int) return Constant::b(S::f(ival(0), ival(1)));
            return Constant::b(S::f(a[0], b[0]));
        } else if constexpr (shape == Shape::Equal) {
            bool eq;
            if (is_float_based(args[0].type)) {
                eq = sem::all_equal(a, b, w);
            } else { // int and bool: the exact values
                int32_t x[4], y[4];
                for (int k = 0; k < w; ++k)
                    x[k] = static_cast<int32_t>(args[0].v[k]), y[k] = static_cast<int32_t>(args[1].v[k]);
                eq = sem::all_equal(x, y, w);
            }
            return Constant::b(eq != S::negate);
        } else if constexpr (shape == Shape::Logic2) {
            return Constant::b(S::f(bval(0), bval(1)));
        } else if constexpr (shape == Shape::Logic1) {
            return Constant::b(S::f(bval(0)));
        } else if constexpr (shape == Shape::Select) {
            return bval(0) ? args[1] : args[2];
        } else if constexpr (shape == Shape::Convert) {
            const Type from = args[0].type;
            switch (result) {
            case Type::Bool:
                return Constant::b(from == Type::Float ? sem::to_bool(a[0])
                                   : from == Type::Int ? sem::int_to_bool(ival(0))
                                                       : bval(0));
            case Type::Int:
                return Constant::i(from == Type::Float  ? sem::to_int(a[0])
                                   : from == Type::Bool ? sem::bool_to_int(bval(0))
                                                        : ival(0));
            case Type::Float: {
                T v = from == Type::Float ? a[0]
                      : from == Type::Int ? sem::int_to_float<T>(ival(0))
                                          : sem::bool_to_float<T>(bval(0));
                return Constant::f(static_cast<double>(v));
            }
            default: assert(false); return args[0];
            }
        } else if constexpr (shape == Shape::ExtractDyn) {
            return Constant::f(static_cast<double>(a[sem::clamp_index(ival(1), w)]));
        } else if constexpr (shape == Shape::InsertDyn) {
            for (int k = 0; k < w; ++k) r[k] = a[k];
            r[sem::clamp_index(ival(1), w)] = c[0];
            return vec(r, w);
        } else if constexpr (shape == Shape::Vec) {
            S::template f<P>(a, b, c, r, w);
            return vec(r, width(result));
        } else if constexpr (shape == Shape::Shuffle) {
            return shuffle();
        } else {
            assert(false && "not a pure op");
            return Constant{result, {}};
        }
    }

    // Splat, construct, swizzle, insert: components move; float components are rounded to T.
    Constant shuffle() const {
        Constant out{result, {}};
        switch (op) {
        case Op::Splat: return Constant::splat(result, static_cast<double>(a[0]));
        case Op::Construct: {
            int k = 0;
            for (const auto& arg : args)
                for (int j = 0; j < width(arg.type); ++j)
                    out.v[k++] = static_cast<double>(static_cast<T>(arg.v[j]));
            return out;
        }
        case Op::Swizzle:
            for (int k = 0; k < swizzle_count(imm); ++k)
                out.v[k] = static_cast<double>(a[swizzle_comp(imm, k)]);
            return out;
        default: // Insert
            for (int k = 0; k < n(); ++k) out.v[k] = static_cast<double>(a[k]);
            for (int k = 0; k < swizzle_count(imm); ++k)
                out.v[swizzle_comp(imm, k)] = static_cast<double>(width(args[1].type) > 1 ? b[k] : b[0]);
            return out;
        }
    }
};

} // namespace

Constant eval_pure_op(Op op, int imm, Type result, std::span<const Constant> args, MathPolicy p) {
    return with_policy(p, [&](auto policy) {
        using P = decltype(policy);
        return visit_op(op, Eval<P>(op, imm, result, args));
    });
}

} // namespace lobe
