// The one table that says what every IR op computes: OpSem<Op::X> names the semantics functions
// of ir/semantics.h that op X calls, and its shape says how its operands are laid out. The
// constant folder and reference evaluator (ir/eval_op.cpp) and the batched interpreter
// (runtime/interp/interpreter.cpp) both expand visit_op() and instantiate the functions for an
// arithmetic policy (ir/policy.h). visit_op has one case per line of ops.def and names
// OpSem<Op::X> for each, so an op without an entry here does not compile.
//
// Adding an op: a line in ops.def, its semantics function in semantics.h, its OpSem entry here,
// its GLSL helper (lang/glsl/helpers.cpp) and a test. Nothing else.
#pragma once
#include "lang/ir/ops.h"
#include "lang/ir/policy.h"

namespace lobe {

enum class Shape : uint8_t {
    NotPure, // values from outside, memory, calls, control flow: no semantics function
    Shuffle, // splat, construct, swizzle, insert: moves components (free renames in the interpreter)
    Arith1,  // componentwise, int or float: f (float) and fi (int)
    Arith2,
    Int2, // int only: fi
    Cw1,  // componentwise float: f
    Cw2,
    Cw3,
    Lib1,   // componentwise float through the policy's library: post(a, Lib(pre(a)))
    Lib2,   // post(a, b, Lib(a, b))
    Cmp,    // scalar int or float -> bool: f
    Equal,  // all components equal (sem::all_equal); negate for ne
    Logic2, // bool x bool -> bool: f
    Logic1,
    Select,  // cond ? a : b, per component
    Convert, // between bool, int and float (sem::to_int, to_bool, ...)
    ExtractDyn,
    InsertDyn,
    Vec,    // geometric ops on n-component vectors: f(x, y, z, out, n)
    Ldexp,  // (G, int of G's width) -> G, per component: f(x, e)
    Pred,   // G -> bool of G's width, per component: f
    Reduce, // bvecN -> bool: f(components, n) (any, all)
};
// Componentwise float ops that also have an int form (abs sign min max clamp: GLSL's genIType) give it as
// fi, as the Arith shapes do; the folder and the interpreter call fi on int and ivecN operands.
template <class S> constexpr bool kHasIntForm = requires {
    S::has_int_form;
};

template <Op> struct OpSem; // no primary definition: every op must have an entry below

#define LOBE_SHAPE_ONLY(OPN, SHAPE)                                                                          \
    template <> struct OpSem<Op::OPN> { static constexpr Shape shape = Shape::SHAPE; };
LOBE_SHAPE_ONLY(Const, NotPure)
LOBE_SHAPE_ONLY(Param, NotPure)
LOBE_SHAPE_ONLY(Global, NotPure)
LOBE_SHAPE_ONLY(LightField, NotPure)
LOBE_SHAPE_ONLY(Load, NotPure)
LOBE_SHAPE_ONLY(Store, NotPure)
LOBE_SHAPE_ONLY(LoadGlobalVar, NotPure)
LOBE_SHAPE_ONLY(StoreGlobalVar, NotPure)
LOBE_SHAPE_ONLY(Call, NotPure)
LOBE_SHAPE_ONLY(If, NotPure)
LOBE_SHAPE_ONLY(Loop, NotPure)
LOBE_SHAPE_ONLY(ForeachLight, NotPure)
LOBE_SHAPE_ONLY(Break, NotPure)
LOBE_SHAPE_ONLY(Continue, NotPure)
LOBE_SHAPE_ONLY(Ret, NotPure)
LOBE_SHAPE_ONLY(Splat, Shuffle)
LOBE_SHAPE_ONLY(Construct, Shuffle)
LOBE_SHAPE_ONLY(Swizzle, Shuffle)
LOBE_SHAPE_ONLY(Insert, Shuffle)
LOBE_SHAPE_ONLY(Select, Select)
LOBE_SHAPE_ONLY(Convert, Convert)
LOBE_SHAPE_ONLY(ExtractDyn, ExtractDyn)
LOBE_SHAPE_ONLY(InsertDyn, InsertDyn)
#undef LOBE_SHAPE_ONLY

// ---- arithmetic: float and (wrapping) int ----
template <> struct OpSem<Op::Neg> {
    static constexpr Shape shape = Shape::Arith1;
    template <class P, class T> static T f(T a) { return -a; }
    static int32_t fi(int32_t a) { return sem::ineg(a); }
};
#define LOBE_ARITH2(OPN, FEXPR, IFN)                                                                         \
    template <> struct OpSem<Op::OPN> {                                                                      \
        static constexpr Shape shape = Shape::Arith2;                                                        \
        template <class P, class T> static T f(T a, T b) { return FEXPR; }                                   \
        static int32_t fi(int32_t a, int32_t b) { return IFN(a, b); }                                        \
    };
LOBE_ARITH2(Add, a + b, sem::iadd)
LOBE_ARITH2(Sub, a - b, sem::isub)
LOBE_ARITH2(Mul, a* b, sem::imul)
LOBE_ARITH2(Div, sem::div(a, b), sem::idiv)
#undef LOBE_ARITH2
template <> struct OpSem<Op::Rem> {
    static constexpr Shape shape = Shape::Int2;
    static int32_t fi(int32_t a, int32_t b) { return sem::irem(a, b); }
};

// ---- componentwise float math ----
#define LOBE_CW(OPN, SHAPE, FN)                                                                              \
    template <> struct OpSem<Op::OPN> {                                                                      \
        static constexpr Shape shape = Shape::SHAPE;                                                         \
        template <class P, class... T> static auto f(T... a) { return FN(a...); }                            \
    };
LOBE_CW(Floor, Cw1, sem::floor)
LOBE_CW(Ceil, Cw1, sem::ceil)
LOBE_CW(Fract, Cw1, sem::fract)
LOBE_CW(Sqrt, Cw1, sem::sqrt)
LOBE_CW(InverseSqrt, Cw1, sem::inversesqrt)
LOBE_CW(Radians, Cw1, sem::radians)
LOBE_CW(Degrees, Cw1, sem::degrees)
LOBE_CW(Mod, Cw2, sem::mod)
LOBE_CW(Step, Cw2, sem::step)
LOBE_CW(Mix, Cw3, sem::mix)
LOBE_CW(Smoothstep, Cw3, sem::smoothstep)
LOBE_CW(Sinh, Cw1, sem::sinh)
LOBE_CW(Cosh, Cw1, sem::cosh)
LOBE_CW(Tanh, Cw1, sem::tanh)
LOBE_CW(Asinh, Cw1, sem::asinh)
LOBE_CW(Acosh, Cw1, sem::acosh)
LOBE_CW(Atanh, Cw1, sem::atanh)
LOBE_CW(Trunc, Cw1, sem::trunc)
LOBE_CW(Round, Cw1, sem::round)
LOBE_CW(RoundEven, Cw1, sem::round_even)
LOBE_CW(Fma, Cw3, sem::fma)
LOBE_CW(Modf, Cw1, sem::modf_fract)
LOBE_CW(FrexpMant, Cw1, sem::frexp_mant)
LOBE_CW(FrexpExp, Cw1, sem::frexp_exp)
#undef LOBE_CW
#define LOBE_CWI(OPN, SHAPE, FN, IFN)                                                                        \
    template <> struct OpSem<Op::OPN> {                                                                      \
        static constexpr Shape shape = Shape::SHAPE;                                                         \
        static constexpr bool has_int_form = true;                                                           \
        template <class P, class... T> static auto f(T... a) { return FN(a...); }                            \
        template <class... I> static int32_t fi(I... a) { return IFN(a...); }                                \
    };
LOBE_CWI(Abs, Cw1, sem::abs, sem::iabs)
LOBE_CWI(Sign, Cw1, sem::sign, sem::isign)
LOBE_CWI(Min, Cw2, sem::min, sem::imin)
LOBE_CWI(Max, Cw2, sem::max, sem::imax)
LOBE_CWI(Clamp, Cw3, sem::clamp, sem::iclamp)
#undef LOBE_CWI
static_assert(kHasIntForm<OpSem<Op::Clamp>> && !kHasIntForm<OpSem<Op::Floor>>);

// ---- elementary functions: sem::FN = post(args, Lib(pre(args))) ----
// The folder calls the composed function; the interpreter runs pre, the library's batch call and
// post as three loops over the batch (the same value for every input: tests/interp checks it).
#define LOBE_LIB1(OPN, FN, PRE)                                                                              \
    template <> struct OpSem<Op::OPN> {                                                                      \
        static constexpr Shape shape = Shape::Lib1;                                                          \
        static constexpr sem::LibFn fn = sem::LibFn::OPN;                                                    \
        template <class T> static T pre(T a) { return PRE; }                                                 \
        template <class P, class T> static T f(T a) { return sem::FN<T, typename P::Lib>(a); }               \
    };
LOBE_LIB1(Exp, exp, a)
LOBE_LIB1(Exp2, exp2, a)
LOBE_LIB1(Log, log, sem::log_arg(a))
LOBE_LIB1(Log2, log2, sem::log_arg(a))
LOBE_LIB1(Sin, sin, a)
LOBE_LIB1(Cos, cos, a)
LOBE_LIB1(Tan, tan, a)
LOBE_LIB1(Asin, asin, sem::clamp_unit(a))
LOBE_LIB1(Acos, acos, sem::clamp_unit(a))
LOBE_LIB1(Atan, atan, a)
#undef LOBE_LIB1
#define LOBE_LIB2(OPN, FN, POST)                                                                             \
    template <> struct OpSem<Op::OPN> {                                                                      \
        static constexpr Shape shape = Shape::Lib2;                                                          \
        static constexpr sem::LibFn fn = sem::LibFn::OPN;                                                    \
        template <class T> static T post(T a, T b, T r) { return POST(a, b, r); }                            \
        template <class P, class T> static T f(T a, T b) { return sem::FN<T, typename P::Lib>(a, b); }       \
    };
LOBE_LIB2(Atan2, atan2, sem::atan2_post)
LOBE_LIB2(Pow, pow, sem::pow_post)
#undef LOBE_LIB2

template <> struct OpSem<Op::Ldexp> {
    static constexpr Shape shape = Shape::Ldexp;
    template <class P, class T> static T f(T x, int32_t e) { return sem::ldexp(x, e); }
};
template <> struct OpSem<Op::IsNan> {
    static constexpr Shape shape = Shape::Pred;
    template <class T> static bool f(T x) { return sem::isnan(x); }
};
template <> struct OpSem<Op::IsInf> {
    static constexpr Shape shape = Shape::Pred;
    template <class T> static bool f(T x) { return sem::isinf(x); }
};

// ---- comparisons and logic ----
#define LOBE_CMP(OPN, OPERATOR)                                                                              \
    template <> struct OpSem<Op::OPN> {                                                                      \
        static constexpr Shape shape = Shape::Cmp;                                                           \
        template <class V> static bool f(V a, V b) { return a OPERATOR b; }                                  \
    };
LOBE_CMP(Lt, <)
LOBE_CMP(Le, <=)
LOBE_CMP(Gt, >)
LOBE_CMP(Ge, >=)
LOBE_CMP(EqualCw, ==)
LOBE_CMP(NotEqualCw, !=)
#undef LOBE_CMP
template <> struct OpSem<Op::Eq> {
    static constexpr Shape shape = Shape::Equal;
    static constexpr bool negate = false;
};
template <> struct OpSem<Op::Ne> {
    static constexpr Shape shape = Shape::Equal;
    static constexpr bool negate = true;
};
#define LOBE_LOGIC2(OPN, EXPR)                                                                               \
    template <> struct OpSem<Op::OPN> {                                                                      \
        static constexpr Shape shape = Shape::Logic2;                                                        \
        template <class B> static B f(B a, B b) { return EXPR; }                                             \
    };
LOBE_LOGIC2(And, a& b)
LOBE_LOGIC2(Or, a | b)
LOBE_LOGIC2(Xor, a ^ b)
#undef LOBE_LOGIC2
template <> struct OpSem<Op::Not> { // on bool: !a; on lane masks (all ones / zero): ~a
    static constexpr Shape shape = Shape::Logic1;
    template <class B> static B f(B a) {
        if constexpr (std::is_same_v<B, bool>)
            return !a;
        else
            return ~a;
    }
};

template <> struct OpSem<Op::Any> {
    static constexpr Shape shape = Shape::Reduce;
    static bool f(const bool* a, int n) { return sem::any_of(a, n); }
};
template <> struct OpSem<Op::All> {
    static constexpr Shape shape = Shape::Reduce;
    static bool f(const bool* a, int n) { return sem::all_of(a, n); }
};

// ---- geometric ----
#define LOBE_VEC(OPN, BODY)                                                                                  \
    template <> struct OpSem<Op::OPN> {                                                                      \
        static constexpr Shape shape = Shape::Vec;                                                           \
        template <class P, class T> static void f(const T* x, const T* y, const T* z, T* r, int n) { BODY; } \
    };
LOBE_VEC(Dot, r[0] = sem::dot(x, y, n))
LOBE_VEC(Length, r[0] = sem::length(x, n))
LOBE_VEC(Distance, r[0] = sem::distance(x, y, n))
LOBE_VEC(Normalize, sem::normalize(x, r, n))
LOBE_VEC(Cross, sem::cross(x, y, r))
LOBE_VEC(Reflect, sem::reflect(x, y, r, n))
LOBE_VEC(Refract, sem::refract(x, y, z[0], r, n))
LOBE_VEC(Faceforward, sem::faceforward(x, y, z, r, n))
#undef LOBE_VEC

// Calls v(OpSem<op>{}). Every op of ops.def is a case, so the switch is complete.
template <class V> decltype(auto) visit_op(Op op, V&& v) {
    switch (op) {
// clang-format off
#define OP(name, text, arity, rule, flags) case Op::name: return v(OpSem<Op::name>{});
#include "lang/ir/ops.def"
        // clang-format on
    }
    __builtin_unreachable();
}

} // namespace lobe
