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

} // namespace
} // namespace lobe
