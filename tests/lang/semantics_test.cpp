// Every hard case of lobe's op semantics (docs/language.md), in float and in double.
#include "lang/ir/semantics.h"

#include <gtest/gtest.h>

#include <limits>

#include "lang/ir/eval_op.h"

namespace lobe {
namespace {

template <class T> class Semantics : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(Semantics, Scalars);

TYPED_TEST(Semantics, Division) {
    using T = TypeParam;
    EXPECT_EQ(sem::div<T>(1, 0), 0);
    EXPECT_EQ(sem::div<T>(0, 0), 0);
    EXPECT_EQ(sem::div<T>(-1, 0), 0);
    EXPECT_EQ(sem::div<T>(std::numeric_limits<T>::max(), T(0.5)), 0); // overflow -> 0
    EXPECT_EQ(sem::div<T>(6, 3), 2);
    EXPECT_EQ(sem::idiv(7, 0), 0);
    EXPECT_EQ(sem::idiv(std::numeric_limits<int32_t>::min(), -1), std::numeric_limits<int32_t>::min());
    EXPECT_EQ(sem::idiv(-7, 2), -3); // truncation
    EXPECT_EQ(sem::irem(7, 0), 0);
    EXPECT_EQ(sem::irem(-7, 2), -1);
}

TYPED_TEST(Semantics, Pow) {
    using T = TypeParam;
    EXPECT_EQ(sem::pow<T>(0, 0), 1);
    EXPECT_EQ(sem::pow<T>(5, 0), 1);
    EXPECT_EQ(sem::pow<T>(-3, 0), 1);
    EXPECT_EQ(sem::pow<T>(0, 2), 0);
    EXPECT_EQ(sem::pow<T>(0, -1), 0); // GLSL: undefined; lobe: 0
    EXPECT_EQ(sem::pow<T>(-2, 2), 4); // integer exponent keeps its sign rule
    EXPECT_EQ(sem::pow<T>(-2, 3), -8);
    EXPECT_EQ(sem::pow<T>(-2, T(0.5)), 0);
    EXPECT_NEAR(sem::pow<T>(2, T(0.5)), std::sqrt(T(2)), 1e-6);
    EXPECT_EQ(sem::pow<T>(std::numeric_limits<T>::quiet_NaN(), 0), 1);
}

TYPED_TEST(Semantics, RootsAndLogs) {
    using T = TypeParam;
    EXPECT_EQ(sem::sqrt<T>(-1), 0);
    EXPECT_EQ(sem::sqrt<T>(4), 2);
    EXPECT_EQ(sem::inversesqrt<T>(0), 0);
    EXPECT_EQ(sem::inversesqrt<T>(-4), 0);
    EXPECT_EQ(sem::inversesqrt<T>(4), T(0.5));
    // the smallest normal float in every policy, so the double reference agrees with float
    EXPECT_EQ(sem::log<T>(0), std::log(T(std::numeric_limits<float>::min())));
    EXPECT_EQ(sem::log<T>(-1), std::log(T(std::numeric_limits<float>::min())));
    EXPECT_EQ(sem::log2<T>(0), -126);
    EXPECT_TRUE(std::isfinite(sem::log2<T>(0)));
    EXPECT_EQ(sem::log2<T>(8), 3);
}

TYPED_TEST(Semantics, InverseTrigClampsItsArgument) {
    using T = TypeParam;
    EXPECT_EQ(sem::acos<T>(T(1.0000001)), 0);
    EXPECT_EQ(sem::acos<T>(-2), std::acos(T(-1)));
    EXPECT_EQ(sem::asin<T>(2), std::asin(T(1)));
    EXPECT_EQ(sem::atan2<T>(0, 0), 0);
    EXPECT_EQ(sem::atan2<T>(T(0), T(-0.0)), 0); // std::atan2 gives pi here
    EXPECT_EQ(sem::atan2<T>(T(-0.0), T(-1)), std::atan2(T(-0.0), T(-1)));
}

TYPED_TEST(Semantics, MinMaxClampIgnoreNaN) {
    using T = TypeParam;
    const T nan = std::numeric_limits<T>::quiet_NaN();
    EXPECT_EQ(sem::min<T>(nan, 2), 2);
    EXPECT_EQ(sem::min<T>(2, nan), 2);
    EXPECT_EQ(sem::max<T>(nan, 2), 2);
    EXPECT_EQ(sem::clamp<T>(nan, 0, 1), 0);
    EXPECT_EQ(sem::clamp<T>(5, 0, 1), 1);
    EXPECT_EQ(sem::clamp<T>(-5, 0, 1), 0);
}

TYPED_TEST(Semantics, StepsAndFract) {
    using T = TypeParam;
    EXPECT_EQ(sem::smoothstep<T>(1, 1, T(0.5)), 0);
    EXPECT_EQ(sem::smoothstep<T>(1, 1, 1), 1);
    EXPECT_EQ(sem::smoothstep<T>(0, 1, T(0.5)), T(0.5));
    EXPECT_EQ(sem::step<T>(1, 1), 1);
    EXPECT_EQ(sem::step<T>(1, T(0.999)), 0);
    EXPECT_LT(sem::fract<T>(-std::numeric_limits<T>::denorm_min()), 1); // x - floor(x) would round to 1
    EXPECT_EQ(sem::fract<T>(T(-0.25)), T(0.75));
    EXPECT_EQ(sem::mod<T>(5, 0), 0);
    EXPECT_EQ(sem::mod<T>(-1, 3), 2);
    EXPECT_EQ(sem::sign<T>(std::numeric_limits<T>::quiet_NaN()), 0);
    EXPECT_EQ(sem::sign<T>(-3), -1);
}

TYPED_TEST(Semantics, NormalizeZeroAndTinyVectors) {
    using T = TypeParam;
    T zero[3] = {0, 0, 0}, out[3] = {9, 9, 9};
    sem::normalize(zero, out, 3);
    EXPECT_EQ(out[0], 0);
    EXPECT_EQ(out[1], 0);
    EXPECT_EQ(out[2], 0);
    T v[3] = {3, 0, 4};
    sem::normalize(v, out, 3);
    EXPECT_NEAR(out[0], 0.6, 1e-6);
    EXPECT_NEAR(out[2], 0.8, 1e-6);
    // dot(v, v) overflows or underflows: v is rescaled by a power of two, so the result is unit
    const T big = std::numeric_limits<T>::max();
    T huge[3] = {big, 0, big};
    sem::normalize(huge, out, 3);
    EXPECT_EQ(out[0], out[2]);
    EXPECT_NEAR(out[0], 0.70710678118654752, 1e-7);
    T tiny[3] = {T(0.6e-23), T(-0.8e-23), 0}; // squares subnormal in float
    sem::normalize(tiny, out, 3);
    EXPECT_NEAR(out[0], 0.6, 1e-6);
    EXPECT_NEAR(out[1], -0.8, 1e-6);
    T denormal[3] = {std::numeric_limits<T>::denorm_min(), 0, 0};
    sem::normalize(denormal, out, 3);
    EXPECT_EQ(out[0], 1);
    // 0 for a NaN or infinite component
    T nan[3] = {1, std::numeric_limits<T>::quiet_NaN(), 0},
      inf[3] = {1, std::numeric_limits<T>::infinity(), 0};
    sem::normalize(nan, out, 3);
    EXPECT_EQ(out[0], 0);
    EXPECT_EQ(out[1], 0);
    sem::normalize(inf, out, 3);
    EXPECT_EQ(out[0], 0);
    EXPECT_EQ(out[1], 0);
    // ordinary vectors: the same bits as v / sqrt(dot(v, v)), with or without the rescaling path
    uint32_t bits = 7;
    for (int k = 0; k < 10000; ++k) {
        T w[3], o[3];
        for (T& c : w) c = T(int32_t(bits = bits * 1664525u + 1013904223u)) * T(1e-6);
        sem::normalize(w, o, 3);
        const T len = std::sqrt(sem::dot(w, w, 3));
        for (int c = 0; c < 3; ++c) ASSERT_EQ(o[c], w[c] / len);
    }
}

TYPED_TEST(Semantics, GeometricOps) {
    using T = TypeParam;
    T i[3] = {1, -1, 0}, n[3] = {0, 1, 0}, out[3];
    sem::reflect(i, n, out, 3);
    EXPECT_EQ(out[0], 1);
    EXPECT_EQ(out[1], 1);
    T x[3] = {1, 0, 0}, y[3] = {0, 1, 0};
    sem::cross(x, y, out);
    EXPECT_EQ(out[2], 1);
    T inc[3] = {T(0.8), T(-0.6), 0};
    sem::refract(inc, n, T(1.5), out, 3); // total internal reflection
    EXPECT_EQ(out[0], 0);
    EXPECT_EQ(out[1], 0);
    T nref[3] = {0, 1, 0};
    sem::faceforward(n, y, nref, out, 3); // dot(Nref, I) > 0 -> -N
    EXPECT_EQ(out[1], -1);
}

TYPED_TEST(Semantics, FloatToIntSaturates) {
    using T = TypeParam;
    EXPECT_EQ(sem::to_int<T>(std::numeric_limits<T>::quiet_NaN()), 0);
    EXPECT_EQ(sem::to_int<T>(T(1e30)), std::numeric_limits<int32_t>::max());
    EXPECT_EQ(sem::to_int<T>(T(-1e30)), std::numeric_limits<int32_t>::min());
    EXPECT_EQ(sem::to_int<T>(T(-2.7)), -2);
}

TYPED_TEST(Semantics, HyperbolicHardCases) {
    using T = TypeParam;
    const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
    EXPECT_EQ(sem::sinh<T>(0), 0);
    EXPECT_TRUE(std::signbit(sem::sinh<T>(-T(0))));
    EXPECT_EQ(sem::cosh<T>(0), 1);
    EXPECT_EQ(sem::tanh<T>(inf), 1);
    EXPECT_EQ(sem::tanh<T>(-inf), -1);
    EXPECT_EQ(sem::tanh<T>(20), 1); // rounds to 1
    EXPECT_EQ(sem::asinh<T>(0), 0);
    // acosh(x < 1) = 0, GLSL: undefined
    EXPECT_EQ(sem::acosh<T>(T(0.5)), 0);
    EXPECT_EQ(sem::acosh<T>(-inf), 0);
    EXPECT_EQ(sem::acosh<T>(1), 0);
    EXPECT_TRUE(std::isnan(sem::acosh<T>(nan)));
    // atanh(|x| >= 1): the argument clamped to the largest float below 1, in every policy
    const T top = std::atanh(T(1) - T(0x1p-24));
    EXPECT_EQ(sem::atanh<T>(1), top);
    EXPECT_EQ(sem::atanh<T>(5), top);
    EXPECT_EQ(sem::atanh<T>(-1), -top);
    EXPECT_EQ(sem::atanh<T>(-inf), -top);
    EXPECT_NEAR(double(top), 8.6643397569993, 1e-6);
    EXPECT_TRUE(std::isnan(sem::atanh<T>(nan)));
    EXPECT_EQ(sem::atanh<T>(T(0.5)), std::atanh(T(0.5)));
    // overflow is IEEE's, as for exp: +-inf in float beyond +-89.42
    if constexpr (sizeof(T) == 4) {
        EXPECT_EQ(sem::sinh<T>(90), inf);
        EXPECT_EQ(sem::sinh<T>(-90), -inf);
        EXPECT_EQ(sem::cosh<T>(-90), inf);
        EXPECT_TRUE(std::isfinite(sem::sinh<T>(89)));
    }
}

TYPED_TEST(Semantics, RoundingFmaLdexpAndClassification) {
    using T = TypeParam;
    const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
    EXPECT_EQ(sem::trunc<T>(T(-2.7)), -2);
    EXPECT_EQ(sem::round<T>(T(2.5)), 3); // halfway: away from zero (GLSL: implementation-defined)
    EXPECT_EQ(sem::round<T>(T(-2.5)), -3);
    EXPECT_EQ(sem::round<T>(T(0.5)), 1);
    EXPECT_EQ(sem::round<T>(std::nextafter(T(0.5), T(0))), 0); // not (x + 0.5) rounded to 1
    EXPECT_TRUE(std::signbit(sem::round<T>(T(-0.25))));
    EXPECT_EQ(sem::round_even<T>(T(2.5)), 2);
    EXPECT_EQ(sem::round_even<T>(T(3.5)), 4);
    EXPECT_EQ(sem::round_even<T>(T(-2.5)), -2);
    EXPECT_EQ(sem::round_even<T>(T(2.6)), 3);
    // fma rounds the product, then the sum: (1 + 2^-12)^2 = 1 + 2^-11 + 2^-24 is a tie in float
    const T a = 1 + T(0x1p-12), c = -(1 + T(0x1p-11));
    EXPECT_EQ(sem::fma<T>(a, a, c), sizeof(T) == 4 ? T(0) : T(0x1p-24)); // fused: 2^-24 in both
    EXPECT_EQ(sem::fma<T>(2, 3, 4), 10);
    EXPECT_EQ(sem::ldexp<T>(3, 2), 12);
    EXPECT_EQ(sem::ldexp<T>(1, std::numeric_limits<int32_t>::min()), 0);
    EXPECT_EQ(sem::ldexp<T>(-1, std::numeric_limits<int32_t>::max()), -inf);
    EXPECT_EQ(sem::ldexp<T>(1, -149), T(std::numeric_limits<float>::denorm_min()));
    EXPECT_EQ(sem::ldexp<T>(1, 128), sizeof(T) == 4 ? inf : T(0x1p128)); // float overflows to inf
    EXPECT_TRUE(std::isnan(sem::ldexp<T>(nan, 3)));
    EXPECT_TRUE(sem::isnan<T>(nan));
    EXPECT_FALSE(sem::isnan<T>(inf));
    EXPECT_FALSE(sem::isnan<T>(1));
    EXPECT_TRUE(sem::isinf<T>(inf));
    EXPECT_TRUE(sem::isinf<T>(-inf));
    EXPECT_FALSE(sem::isinf<T>(nan));
    EXPECT_FALSE(sem::isinf<T>(std::numeric_limits<T>::max()));
}

// modf and frexp (lang/ir/semantics.h): the hard cases lobe defines where GLSL leaves them undefined.
TYPED_TEST(Semantics, ModfFrexpHardCases) {
    using T = TypeParam;
    const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
    EXPECT_EQ(sem::modf_fract<T>(T(2.75)), T(0.75));
    EXPECT_EQ(sem::modf_fract<T>(T(-2.75)), T(-0.75));
    EXPECT_EQ(sem::trunc<T>(T(-2.75)), T(-2));
    EXPECT_TRUE(std::signbit(sem::modf_fract<T>(T(-3)))); // the fraction has x's sign: -0
    EXPECT_FALSE(std::signbit(sem::modf_fract<T>(T(3))));
    EXPECT_EQ(sem::modf_fract<T>(inf), T(0)); // x - trunc(x) would be NaN
    EXPECT_TRUE(std::signbit(sem::modf_fract<T>(-inf)));
    EXPECT_TRUE(std::isnan(sem::modf_fract<T>(nan)));
    const T tiny = T(std::numeric_limits<float>::denorm_min());
    EXPECT_EQ(sem::modf_fract<T>(tiny), tiny);
    EXPECT_EQ(sem::frexp_mant<T>(T(24)), T(0.75));
    EXPECT_EQ(sem::frexp_exp<T>(T(24)), T(5));
    EXPECT_EQ(sem::frexp_mant<T>(T(-0.5)), T(-0.5));
    EXPECT_EQ(sem::frexp_exp<T>(T(-0.5)), T(0));
    EXPECT_EQ(sem::frexp_mant<T>(tiny), T(0.5)); // 2^-149 = 0.5 * 2^-148: denormals included
    EXPECT_EQ(sem::frexp_exp<T>(tiny), T(-148));
    EXPECT_EQ(sem::frexp_exp<T>(T(std::numeric_limits<float>::max())), T(128));
    for (T x : {T(0), T(-0.0), inf, -inf}) {
        EXPECT_EQ(sem::frexp_mant<T>(x), x);
        EXPECT_EQ(std::signbit(sem::frexp_mant<T>(x)), std::signbit(x));
        EXPECT_EQ(sem::frexp_exp<T>(x), T(0));
    }
    EXPECT_TRUE(std::isnan(sem::frexp_mant<T>(nan)));
    EXPECT_EQ(sem::frexp_exp<T>(nan), T(0));
}

// ldexp's int operand and isnan's bool result through the folder's entry point, in every policy.
TEST(EvalOp, LdexpAndClassification) {
    for (MathPolicy p : {MathPolicy::Exact, MathPolicy::Fast, MathPolicy::Double}) {
        const Constant args[2] = {Constant::f(1.5), Constant::i(130)};
        const Constant r = eval_pure_op(Op::Ldexp, 0, Type::Float, args, p);
        EXPECT_EQ(r.v[0], p == MathPolicy::Double ? 0x1.8p130 : INFINITY) << policy_name(p);
        const Constant n = Constant::f(NAN);
        EXPECT_EQ(eval_pure_op(Op::IsNan, 0, Type::Bool, std::span(&n, 1), p).v[0], 1);
        EXPECT_EQ(eval_pure_op(Op::IsInf, 0, Type::Bool, std::span(&n, 1), p).v[0], 0);
    }
}

// The folder's entry point rounds to the working precision and applies the same functions.
TEST(EvalOp, FloatPrecisionRoundsEveryResult) {
    Constant a = Constant::f(1.0), b = Constant::f(3.0);
    Constant args[2] = {a, b};
    Constant q = eval_pure_op(Op::Div, 0, Type::Float, args, MathPolicy::Exact);
    EXPECT_EQ(q.v[0], static_cast<double>(1.0f / 3.0f));
    Constant qd = eval_pure_op(Op::Div, 0, Type::Float, args, MathPolicy::Double);
    EXPECT_EQ(qd.v[0], 1.0 / 3.0);
}

TEST(EvalOp, VectorOpsSplatAndSwizzle) {
    Constant v{Type::Vec3, {1, 2, 3, 0}};
    int comps[3] = {2, 0, 0};
    Constant s =
        eval_pure_op(Op::Swizzle, make_swizzle(comps, 3), Type::Vec3, std::span<const Constant>(&v, 1));
    EXPECT_EQ(s.v[0], 3);
    EXPECT_EQ(s.v[1], 1);
    Constant pair[2] = {v, Constant{Type::Vec3, {0, 0, 0, 0}}};
    Constant eq = eval_pure_op(Op::Eq, 0, Type::Bool, pair);
    EXPECT_EQ(eq.v[0], 0);
    Constant len = eval_pure_op(Op::Length, 0, Type::Float, std::span<const Constant>(&v, 1));
    EXPECT_FLOAT_EQ(static_cast<float>(len.v[0]), std::sqrt(14.0f));
}

// The int forms of abs, sign, min, max and clamp (ivecN and int): abs wraps, clamp is min(max()).
TEST(Semantics, IntAbsSignMinMaxClamp) {
    constexpr int32_t kMin = std::numeric_limits<int32_t>::min();
    EXPECT_EQ(sem::iabs(kMin), kMin);
    EXPECT_EQ(sem::iabs(-5), 5);
    EXPECT_EQ(sem::isign(-7), -1);
    EXPECT_EQ(sem::isign(0), 0);
    EXPECT_EQ(sem::imin(3, -2), -2);
    EXPECT_EQ(sem::imax(3, -2), 3);
    EXPECT_EQ(sem::iclamp(0, 1, -2), -2); // lo > hi gives hi
    EXPECT_EQ(sem::iclamp(9, -1, 3), 3);
    bool t[3] = {false, true, false};
    EXPECT_TRUE(sem::any_of(t, 3));
    EXPECT_FALSE(sem::all_of(t, 3));
}

// bvecN and ivecN through the folder's entry point, per component, in every policy: int division's hard
// cases, comparisons giving bvecN, a select with a bvecN selector that never reads the operand it does
// not choose, conversions, any/all, and vector isnan and ldexp.
TEST(EvalOp, BoolAndIntVectorsPerComponent) {
    constexpr double kMin = -2147483648.0;
    for (MathPolicy p : {MathPolicy::Exact, MathPolicy::Fast, MathPolicy::Double}) {
        SCOPED_TRACE(policy_name(p));
        const Constant div[2] = {{Type::IVec3, {kMin, 7, -7, 0}}, {Type::IVec3, {-1, 0, 2, 0}}};
        const Constant q = eval_pure_op(Op::Div, 0, Type::IVec3, div, p);
        EXPECT_EQ(q, (Constant{Type::IVec3, {kMin, 0, -3, 0}}));
        const Constant r = eval_pure_op(Op::Rem, 0, Type::IVec3, div, p);
        EXPECT_EQ(r, (Constant{Type::IVec3, {0, 0, -1, 0}}));
        const Constant a = eval_pure_op(Op::Abs, 0, Type::IVec3, std::span(div, 1), p);
        EXPECT_EQ(a, (Constant{Type::IVec3, {kMin, 7, 7, 0}}));
        const Constant cmp[2] = {{Type::Vec3, {1, NAN, 3, 0}}, {Type::Vec3, {2, 2, 3, 0}}};
        EXPECT_EQ(eval_pure_op(Op::Lt, 0, Type::BVec3, cmp, p), (Constant{Type::BVec3, {1, 0, 0, 0}}));
        EXPECT_EQ(eval_pure_op(Op::Ge, 0, Type::BVec3, cmp, p), (Constant{Type::BVec3, {0, 0, 1, 0}}));
        EXPECT_EQ(eval_pure_op(Op::NotEqualCw, 0, Type::BVec3, cmp, p),
                  (Constant{Type::BVec3, {1, 1, 0, 0}}));
        const Constant sel[3] = {
            {Type::BVec3, {1, 0, 1, 0}}, {Type::Vec3, {NAN, 2, 3, 0}}, {Type::Vec3, {10, NAN, 30, 0}}};
        EXPECT_EQ(eval_pure_op(Op::Select, 0, Type::Vec3, sel, p), (Constant{Type::Vec3, {NAN, NAN, 3, 0}}));
        const Constant keep[3] = {{Type::BVec3, {0, 1, 0, 0}}, sel[1], sel[2]};
        EXPECT_EQ(eval_pure_op(Op::Select, 0, Type::Vec3, keep, p), (Constant{Type::Vec3, {10, 2, 30, 0}}));
        const Constant f{Type::Vec3, {-2.7, 3e10, NAN, 0}};
        EXPECT_EQ(eval_pure_op(Op::Convert, 0, Type::IVec3, std::span(&f, 1), p),
                  (Constant{Type::IVec3, {-2, 2147483647, 0, 0}}));
        EXPECT_EQ(eval_pure_op(Op::Convert, 0, Type::BVec3, std::span(&f, 1), p),
                  (Constant{Type::BVec3, {1, 1, 1, 0}}));
        const Constant b{Type::BVec3, {0, 1, 0, 0}};
        EXPECT_EQ(eval_pure_op(Op::Any, 0, Type::Bool, std::span(&b, 1), p).v[0], 1);
        EXPECT_EQ(eval_pure_op(Op::All, 0, Type::Bool, std::span(&b, 1), p).v[0], 0);
        EXPECT_EQ(eval_pure_op(Op::Not, 0, Type::BVec3, std::span(&b, 1), p),
                  (Constant{Type::BVec3, {1, 0, 1, 0}}));
        EXPECT_EQ(eval_pure_op(Op::IsNan, 0, Type::BVec3, std::span(&f, 1), p),
                  (Constant{Type::BVec3, {0, 0, 1, 0}}));
        const Constant ld[2] = {{Type::Vec2, {1.5, 3, 0, 0}}, {Type::IVec2, {130, -2, 0, 0}}};
        EXPECT_EQ(eval_pure_op(Op::Ldexp, 0, Type::Vec2, ld, p),
                  (Constant{Type::Vec2, {p == MathPolicy::Double ? 0x1.8p130 : INFINITY, 0.75, 0, 0}}));
    }
}

} // namespace
} // namespace lobe
