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
    int32_t ia[4] = {}, ib[4] = {}, ic[4] = {}; // int and bool components (exact)

    Eval(Op o, int i, Type r, std::span<const Constant> as) : op(o), imm(i), result(r), args(as) {
        T* dst[3] = {a, b, c};
        int32_t* idst[3] = {ia, ib, ic};
        for (size_t k = 0; k < args.size() && k < 3; ++k)
            for (int j = 0; j < width(args[k].type); ++j) {
                if (is_float_based(args[k].type))
                    dst[k][j] = static_cast<T>(args[k].v[j]);
                else
                    idst[k][j] = static_cast<int32_t>(args[k].v[j]);
            }
    }
    int n() const { return args.empty() ? 0 : width(args[0].type); }
    int32_t ival(size_t k) const { return static_cast<int32_t>(args[k].v[0]); }
    bool bval(size_t k) const { return args[k].v[0] != 0; }
    bool int_args() const { return !args.empty() && is_int_based(args[0].type); }
    // component j of operand k as the op reads it: floats rounded to T, ints and bools exact
    double comp(size_t k, int j) const {
        return is_float_based(args[k].type) ? static_cast<double>(static_cast<T>(args[k].v[j]))
                                            : args[k].v[j];
    }
    Constant vec(const T* r, int count) const {
        Constant out{result, {}};
        for (int k = 0; k < count; ++k) out.v[k] = static_cast<double>(r[k]);
        return out;
    }
    template <class F> Constant per_comp(int count, F f) const { // out.v[k] = f(k)
        Constant out{result, {}};
        for (int k = 0; k < count; ++k) out.v[k] = static_cast<double>(f(k));
        return out;
    }

    template <class S> Constant operator()(S) const {
        constexpr Shape shape = S::shape;
        T r[4] = {};
        const int w = n();
        if constexpr (shape == Shape::Arith1 || shape == Shape::Arith2) {
            if (int_args()) {
                if constexpr (shape == Shape::Arith1)
                    return per_comp(w, [&](int k) { return S::fi(ia[k]); });
                else
                    return per_comp(w, [&](int k) { return S::fi(ia[k], ib[k]); });
            }
            for (int k = 0; k < w; ++k) {
                if constexpr (shape == Shape::Arith1)
                    r[k] = S::template f<P>(a[k]);
                else
                    r[k] = S::template f<P>(a[k], b[k]);
            }
            return vec(r, w);
        } else if constexpr (shape == Shape::Int2) {
            return per_comp(w, [&](int k) { return S::fi(ia[k], ib[k]); });
        } else if constexpr (shape == Shape::Cw1 || shape == Shape::Lib1) {
            if constexpr (kHasIntForm<S>)
                if (int_args()) return per_comp(w, [&](int k) { return S::fi(ia[k]); });
            for (int k = 0; k < w; ++k) r[k] = S::template f<P>(a[k]);
            return vec(r, w);
        } else if constexpr (shape == Shape::Cw2 || shape == Shape::Lib2) {
            if constexpr (kHasIntForm<S>)
                if (int_args()) return per_comp(w, [&](int k) { return S::fi(ia[k], ib[k]); });
            for (int k = 0; k < w; ++k) r[k] = S::template f<P>(a[k], b[k]);
            return vec(r, w);
        } else if constexpr (shape == Shape::Cw3) {
            if constexpr (kHasIntForm<S>)
                if (int_args()) return per_comp(w, [&](int k) { return S::fi(ia[k], ib[k], ic[k]); });
            for (int k = 0; k < w; ++k) r[k] = S::template f<P>(a[k], b[k], c[k]);
            return vec(r, w);
        } else if constexpr (shape == Shape::Ldexp) {
            for (int k = 0; k < w; ++k) r[k] = S::template f<P>(a[k], ib[k]);
            return vec(r, w);
        } else if constexpr (shape == Shape::Pred) {
            return per_comp(w, [&](int k) { return S::f(a[k]) ? 1.0 : 0.0; });
        } else if constexpr (shape == Shape::Cmp) {
            if (!is_float_based(args[0].type)) // int, and bool for equal / notEqual
                return per_comp(w, [&](int k) { return S::f(ia[k], ib[k]) ? 1.0 : 0.0; });
            return per_comp(w, [&](int k) { return S::f(a[k], b[k]) ? 1.0 : 0.0; });
        } else if constexpr (shape == Shape::Equal) {
            bool eq;
            if (is_float_based(args[0].type))
                eq = sem::all_equal(a, b, w);
            else // int and bool: the exact values
                eq = sem::all_equal(ia, ib, w);
            return Constant::b(eq != S::negate);
        } else if constexpr (shape == Shape::Logic2) {
            return per_comp(w, [&](int k) { return S::f(ia[k] != 0, ib[k] != 0) ? 1.0 : 0.0; });
        } else if constexpr (shape == Shape::Logic1) {
            return per_comp(w, [&](int k) { return S::f(ia[k] != 0) ? 1.0 : 0.0; });
        } else if constexpr (shape == Shape::Reduce) {
            bool x[4] = {};
            for (int k = 0; k < w; ++k) x[k] = ia[k] != 0;
            return Constant::b(S::f(x, w));
        } else if constexpr (shape == Shape::Select) {
            if (width(args[0].type) == 1) return bval(0) ? args[1] : args[2];
            // a bvecN selector: per component, the operand not chosen is never read
            return per_comp(width(result), [&](int k) { return args[ia[k] != 0 ? 1 : 2].v[k]; });
        } else if constexpr (shape == Shape::Convert) {
            const Type from = scalar_of(args[0].type);
            return per_comp(width(result), [&](int k) -> double {
                const T x = a[k];
                const int32_t i = ia[k];
                switch (scalar_of(result)) {
                case Type::Bool:
                    return (from == Type::Float ? sem::to_bool(x)
                            : from == Type::Int ? sem::int_to_bool(i)
                                                : i != 0)
                               ? 1.0
                               : 0.0;
                case Type::Int:
                    return from == Type::Float  ? sem::to_int(x)
                           : from == Type::Bool ? sem::bool_to_int(i != 0)
                                                : i;
                case Type::Float:
                    return static_cast<double>(from == Type::Float ? x
                                               : from == Type::Int ? sem::int_to_float<T>(i)
                                                                   : sem::bool_to_float<T>(i != 0));
                default: assert(false); return 0.0;
                }
            });
        } else if constexpr (shape == Shape::ExtractDyn) {
            return Constant{result, {comp(0, sem::clamp_index(ival(1), w)), 0, 0, 0}};
        } else if constexpr (shape == Shape::InsertDyn) {
            const int at = sem::clamp_index(ival(1), w);
            return per_comp(w, [&](int k) { return k == at ? comp(2, 0) : comp(0, k); });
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
        case Op::Splat: return Constant::splat(result, comp(0, 0));
        case Op::Construct: {
            int k = 0;
            for (size_t j = 0; j < args.size(); ++j)
                for (int i = 0; i < width(args[j].type); ++i) out.v[k++] = comp(j, i);
            return out;
        }
        case Op::Swizzle:
            for (int k = 0; k < swizzle_count(imm); ++k) out.v[k] = comp(0, swizzle_comp(imm, k));
            return out;
        default: // Insert
            for (int k = 0; k < n(); ++k) out.v[k] = comp(0, k);
            for (int k = 0; k < swizzle_count(imm); ++k)
                out.v[swizzle_comp(imm, k)] = comp(1, width(args[1].type) > 1 ? k : 0);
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
