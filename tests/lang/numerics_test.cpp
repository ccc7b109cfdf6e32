// The interval domain of `lobe check --numerics` (lang/analysis/range.h) agrees with the op semantics:
// for every componentwise and geometric op, in every policy, the semantics (eval_pure_op) at points
// inside random intervals — special values and hard cases included — lie inside the interval the
// transfer function computes. Plus the hard cases one by one.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "lang/analysis/range.h"
#include "lang/ir/eval_op.h"

namespace lobe {
namespace {

using range::AbsVal;
using range::Itv;
using range::Math;

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::nan("");

bool inside(const Itv& r, double x) {
    return x != x ? r.nan : (r.lo <= x && x <= r.hi);
}

// Special values: zeros, ones, limits, denormals, infinities, where elementary functions turn.
const std::vector<double>& specials() {
    static const std::vector<double> v = {
        0.0,          -0.0,           1.0,   -1.0,  0.5,       2.0,       3.0,    -2.5,     1e-45,
        -1e-45,       1.17549435e-38, 1e-20, 1e20,  88.7,      89.0,      -104.0, 1e30,     -1e30,
        3.4028235e38, -3.4028235e38,  kInf,  -kInf, 1.5707964, 3.1415927, 1e7,    0.999999, 1.000001};
    return v;
}

// Bounds and points are values of the working type (the domain's contract), float unless `wide`.
struct Sampler {
    std::mt19937 rng{12345};
    bool wide = false;
    double fit(double x) const { return wide ? x : static_cast<double>(static_cast<float>(x)); }
    double any() { // a float: special, uniform, or log-uniform of either sign
        std::uniform_int_distribution<int> pick(0, 3);
        std::uniform_real_distribution<double> u(0, 1);
        switch (pick(rng)) {
        case 0: return fit(specials()[std::uniform_int_distribution<size_t>(0, specials().size() - 1)(rng)]);
        case 1: return fit(u(rng) * 8 - 4);
        default:
            return fit((u(rng) < 0.5 ? -1 : 1) *
                       std::pow(10.0, u(rng) * (wide ? 600 : 80) - (wide ? 300 : 40)));
        }
    }
    Itv interval() {
        double a = any(), b = any();
        if (a > b) std::swap(a, b);
        return Itv::of(a, b, std::uniform_int_distribution<int>(0, 5)(rng) == 0);
    }
    double inside(const Itv& r) { // a point of r: an endpoint, a special value in it, or between
        std::uniform_int_distribution<int> pick(0, 5);
        std::uniform_real_distribution<double> u(0, 1);
        if (r.nan && (r.empty() || pick(rng) == 0)) return kNaN;
        switch (pick(rng)) {
        case 0: return r.lo;
        case 1: return r.hi;
        case 2:
            for (double s : specials())
                if (fit(s) >= r.lo && fit(s) <= r.hi && pick(rng) < 2) return fit(s);
            return r.lo;
        default: {
            const double big = wide ? 1e300 : 3.4e38, lo = std::max(r.lo, -big), hi = std::min(r.hi, big);
            if (!(lo < hi)) return r.lo;
            return std::clamp(fit(lo + (hi - lo) * u(rng)), r.lo, r.hi);
        }
        }
    }
};

double eval1(MathPolicy p, Op op, std::span<const double> x, bool is_int) {
    std::vector<Constant> args;
    for (double v : x) args.push_back(is_int ? Constant::i(static_cast<long long>(v)) : Constant::f(v));
    return eval_pure_op(op, 0, is_int ? Type::Int : Type::Float, args, p).v[0];
}

struct OpCase {
    Op op;
    int arity;
};
const OpCase kFloatOps[] = {
    {Op::Neg, 1},     {Op::Add, 2},         {Op::Sub, 2},        {Op::Mul, 2},     {Op::Div, 2},
    {Op::Abs, 1},     {Op::Sign, 1},        {Op::Floor, 1},      {Op::Ceil, 1},    {Op::Fract, 1},
    {Op::Sqrt, 1},    {Op::InverseSqrt, 1}, {Op::Exp, 1},        {Op::Exp2, 1},    {Op::Log, 1},
    {Op::Log2, 1},    {Op::Sin, 1},         {Op::Cos, 1},        {Op::Tan, 1},     {Op::Asin, 1},
    {Op::Acos, 1},    {Op::Atan, 1},        {Op::Atan2, 2},      {Op::Radians, 1}, {Op::Degrees, 1},
    {Op::Pow, 2},     {Op::Mod, 2},         {Op::Min, 2},        {Op::Max, 2},     {Op::Clamp, 3},
    {Op::Mix, 3},     {Op::Step, 2},        {Op::Smoothstep, 3}, {Op::Sinh, 1},    {Op::Cosh, 1},
    {Op::Tanh, 1},    {Op::Asinh, 1},       {Op::Acosh, 1},      {Op::Atanh, 1},   {Op::Trunc, 1},
    {Op::Round, 1},   {Op::RoundEven, 1},   {Op::Fma, 3},        {Op::Modf, 1},    {Op::FrexpMant, 1},
    {Op::FrexpExp, 1}};

class TransferFunctions : public ::testing::TestWithParam<MathPolicy> {};

TEST_P(TransferFunctions, FloatOpsContainTheirSemantics) {
    const MathPolicy policy = GetParam();
    const Math m(policy);
    Sampler s;
    s.wide = policy == MathPolicy::Double;
    for (const OpCase& c : kFloatOps) {
        int failures = 0;
        for (int trial = 0; trial < 3000 && failures < 3; ++trial) {
            Itv in[3];
            for (int k = 0; k < c.arity; ++k) in[k] = s.interval();
            const Itv r = range::apply_scalar(m, c.op, false, std::span(in, c.arity));
            for (int p = 0; p < 8; ++p) {
                double x[3];
                for (int k = 0; k < c.arity; ++k) x[k] = s.inside(in[k]);
                const double v = eval1(policy, c.op, std::span(x, c.arity), false);
                if (!inside(r, v)) {
                    ++failures;
                    std::string args;
                    for (int k = 0; k < c.arity; ++k)
                        args += range::to_string(in[k]) + " at " + std::to_string(x[k]) + "; ";
                    ADD_FAILURE() << op_name(c.op) << ": " << args << "gives " << v << " outside "
                                  << range::to_string(r);
                }
            }
        }
    }
}

TEST_P(TransferFunctions, IntOpsContainTheirSemantics) {
    const MathPolicy policy = GetParam();
    const Math m(policy);
    std::mt19937 rng(7);
    const double vals[] = {INT32_MIN, INT32_MIN + 1.0, -65536, -7, -1, 0, 1, 2, 3, 46341, 65536, INT32_MAX};
    auto pick = [&] { return vals[std::uniform_int_distribution<size_t>(0, std::size(vals) - 1)(rng)]; };
    // and the int forms of abs, sign, min, max and clamp (int and ivecN)
    for (Op op : {Op::Neg, Op::Add, Op::Sub, Op::Mul, Op::Div, Op::Rem, Op::Abs, Op::Sign, Op::Min, Op::Max,
                  Op::Clamp}) {
        const int arity = op == Op::Neg || op == Op::Abs || op == Op::Sign ? 1 : op == Op::Clamp ? 3 : 2;
        for (int trial = 0; trial < 2000; ++trial) {
            Itv in[3];
            for (int k = 0; k < arity; ++k) {
                double a = pick(), b = pick();
                in[k] = Itv::of(std::min(a, b), std::max(a, b));
            }
            const Itv r = range::apply_scalar(m, op, true, std::span(in, arity));
            for (int p = 0; p < 6; ++p) {
                double x[3];
                for (int k = 0; k < arity; ++k)
                    x[k] = p == 0 ? in[k].lo
                           : p == 1
                               ? in[k].hi
                               : std::floor(in[k].lo + (in[k].hi - in[k].lo) *
                                                           std::uniform_real_distribution<double>(0, 1)(rng));
                const double v = eval1(policy, op, std::span(x, arity), true);
                ASSERT_TRUE(inside(r, v))
                    << op_name(op) << " " << range::to_string(in[0]) << " " << range::to_string(in[1])
                    << " at " << x[0] << ", " << x[1] << " gives " << v << " outside " << range::to_string(r);
            }
        }
    }
}

// ---- geometric ops on vec3: random boxes (and unit vectors with their length bound) ----

Constant vec3c(const double* x) {
    return {Type::Vec3, {x[0], x[1], x[2], 0}};
}

TEST_P(TransferFunctions, GeometricOpsContainTheirSemantics) {
    const MathPolicy policy = GetParam();
    const Math m(policy);
    Sampler s;
    s.wide = policy == MathPolicy::Double;
    std::normal_distribution<double> gauss(0, 1);
    struct G {
        Op op;
        int vecs; // vec3 operands (Refract has a float third)
        Type result;
    };
    const G ops[] = {{Op::Dot, 2, Type::Float},      {Op::Length, 1, Type::Float},
                     {Op::Distance, 2, Type::Float}, {Op::Normalize, 1, Type::Vec3},
                     {Op::Cross, 2, Type::Vec3},     {Op::Reflect, 2, Type::Vec3},
                     {Op::Refract, 2, Type::Vec3},   {Op::Faceforward, 3, Type::Vec3}};
    for (const G& g : ops)
        for (int trial = 0; trial < 1500; ++trial) {
            const bool unit = trial % 2 == 0; // unit vectors: the "unit or zero" length fact
            AbsVal in[3];
            for (int k = 0; k < 3; ++k) {
                in[k] = range::bottom(Type::Vec3);
                for (int c = 0; c < 3; ++c) in[k].c[c] = unit ? Itv::of(-1.0000005, 1.0000005) : s.interval();
                if (unit) in[k].len = 1 + 8 * m.u;
            }
            AbsVal eta = range::bottom(Type::Float);
            eta.c[0] = Itv::of(0.5, 2.0);
            std::vector<AbsVal> args(in, in + g.vecs);
            if (g.op == Op::Refract) args.push_back(eta);
            const AbsVal r = range::apply_op(m, g.op, 0, g.result, args);
            for (int p = 0; p < 6; ++p) {
                std::vector<Constant> pts;
                for (int k = 0; k < g.vecs; ++k) {
                    double x[3];
                    if (unit) {
                        double l = 0;
                        for (double& c : x) c = gauss(s.rng), l += c * c;
                        for (double& c : x) c = s.fit(c / std::sqrt(l));
                        if (p == 0) x[0] = x[1] = x[2] = 0; // the zero vector is "unit or zero"
                    } else {
                        for (int c = 0; c < 3; ++c) x[c] = s.inside(in[k].c[c]);
                    }
                    pts.push_back(vec3c(x));
                }
                if (g.op == Op::Refract) pts.push_back(Constant::f(p % 2 ? 0.5 : 1.5));
                const Constant v = eval_pure_op(g.op, 0, g.result, pts, policy);
                for (int c = 0; c < width(g.result); ++c)
                    ASSERT_TRUE(inside(r.c[c], v.v[c]))
                        << op_name(g.op) << " component " << c << " = " << v.v[c] << " outside "
                        << range::to_string(r) << " (" << (unit ? "unit" : "box") << ")";
                if (is_vector(g.result) && r.len < kInf && !std::isnan(v.v[0] + v.v[1] + v.v[2])) {
                    double l = 0;
                    for (int c = 0; c < 3; ++c) l += v.v[c] * v.v[c];
                    ASSERT_LE(std::sqrt(l), r.len) << op_name(g.op) << " length";
                }
            }
        }
}

// ldexp (a float and an int operand) and isnan / isinf (bool results) go through apply_op.
TEST_P(TransferFunctions, LdexpAndClassificationContainTheirSemantics) {
    const MathPolicy policy = GetParam();
    const Math m(policy);
    std::mt19937 rng(3);
    const double xs[] = {-INFINITY, -3e38, -2.5, -1e-30, -0.0, 0.0, 1e-40, 0.75, 3.0, 1e30, INFINITY};
    const double es[] = {INT32_MIN, -300, -149, -2, 0, 3, 127, 200, INT32_MAX};
    auto pick = [&](auto& v) { return v[std::uniform_int_distribution<size_t>(0, std::size(v) - 1)(rng)]; };
    for (int trial = 0; trial < 800; ++trial) {
        const double x0 = pick(xs), x1 = pick(xs), e0 = pick(es), e1 = pick(es);
        AbsVal x = range::bottom(Type::Float), e = range::bottom(Type::Int);
        x.c[0] = Itv::of(std::min(x0, x1), std::max(x0, x1), trial % 3 == 0);
        e.c[0] = Itv::of(std::min(e0, e1), std::max(e0, e1));
        const Itv r = range::apply_op(m, Op::Ldexp, 0, Type::Float, std::array{x, e}).c[0];
        const Itv n = range::apply_op(m, Op::IsNan, 0, Type::Bool, std::array{x}).c[0];
        const Itv i = range::apply_op(m, Op::IsInf, 0, Type::Bool, std::array{x}).c[0];
        for (double xv : {x.c[0].lo, x.c[0].hi, 0.5 * (x.c[0].lo + x.c[0].hi), x.c[0].nan ? kNaN : x.c[0].lo})
            for (double ev : {e.c[0].lo, e.c[0].hi, std::floor(0.5 * (e.c[0].lo + e.c[0].hi))}) {
                if (std::isnan(xv) ? !x.c[0].nan : !(xv >= x.c[0].lo && xv <= x.c[0].hi)) continue;
                const Constant args[] = {Constant::f(xv), Constant::i(static_cast<long long>(ev))};
                const double v = eval_pure_op(Op::Ldexp, 0, Type::Float, args, policy).v[0];
                EXPECT_TRUE(inside(r, v))
                    << "ldexp(" << xv << ", " << ev << ") = " << v << " outside " << range::to_string(r);
                const double isn = eval_pure_op(Op::IsNan, 0, Type::Bool, std::span(args, 1), policy).v[0];
                const double isi = eval_pure_op(Op::IsInf, 0, Type::Bool, std::span(args, 1), policy).v[0];
                EXPECT_TRUE(inside(n, isn)) << "isnan(" << xv << ") outside " << range::to_string(n);
                EXPECT_TRUE(inside(i, isi)) << "isinf(" << xv << ") outside " << range::to_string(i);
            }
    }
}

INSTANTIATE_TEST_SUITE_P(Policies, TransferFunctions,
                         ::testing::Values(MathPolicy::Exact, MathPolicy::Fast, MathPolicy::Double),
                         [](const auto& info) { return std::string(policy_name(info.param)); });

// ---- the hard cases, one by one (docs/language.md) ----

Itv op1(Op op, Itv a) {
    const Math m(MathPolicy::Exact);
    return range::apply_scalar(m, op, false, std::array{a});
}
Itv op2(Op op, Itv a, Itv b) {
    const Math m(MathPolicy::Exact);
    return range::apply_scalar(m, op, false, std::array{a, b});
}

TEST(Numerics, DivisionByZeroIsZeroNeverInfOrNaN) {
    const Itv q = op2(Op::Div, Itv::of(1, 2), Itv::of(0, 1));
    EXPECT_TRUE(q.contains(0));
    EXPECT_TRUE(q.contains(
        std::numeric_limits<float>::max())); // 1 / tiny: every finite quotient up to the largest float
    EXPECT_FALSE(q.may_inf());
    EXPECT_FALSE(q.nan);
    EXPECT_EQ(op2(Op::Div, Itv::of(1, 2), Itv::point(0)), Itv::point(0));
    EXPECT_EQ(op2(Op::Div, Itv::nan_only(), Itv::of(1, 2)), Itv::point(0)); // NaN / x: NaN -> 0
}

TEST(Numerics, PowHardCases) {
    EXPECT_EQ(op2(Op::Pow, Itv::nan_only(), Itv::point(0)), Itv::point(1));  // pow(NaN, 0) = 1
    EXPECT_EQ(op2(Op::Pow, Itv::point(0), Itv::point(-1)), Itv::point(0));   // pow(0, -1) = 0
    EXPECT_EQ(op2(Op::Pow, Itv::point(-2), Itv::point(0.5)), Itv::point(0)); // negative base, fraction
    const Itv cube = op2(Op::Pow, Itv::point(-2), Itv::point(3));
    EXPECT_TRUE(cube.contains(-8) && cube.hi < 0);                      // the signed power
    EXPECT_TRUE(op2(Op::Pow, Itv::of(0, 1), Itv::point(-1)).may_inf()); // 1 / denormal overflows
    const Itv lobe = op2(Op::Pow, Itv::of(0, 1), Itv::of(1, 10000));
    EXPECT_TRUE(lobe.finite() && lobe.lo >= 0 && lobe.hi <= 1.000001);
}

TEST(Numerics, SqrtLogNormalizeNeverNaN) {
    EXPECT_EQ(op1(Op::Sqrt, Itv::of(-1, 4, true)), Itv::of(0, 2)); // sqrt(< 0) = sqrt(NaN) = 0
    const Itv l = op1(Op::Log, Itv::of(-1, 1, true));
    EXPECT_FALSE(l.nan);
    EXPECT_TRUE(l.contains(std::log(1.17549435e-38f))); // log(x <= 0): log of the smallest normal
    EXPECT_TRUE(op1(Op::Log, Itv::of(-1, 1)).contains(std::log(1e-45f)));
    EXPECT_FALSE(op1(Op::InverseSqrt, Itv::of(-1, 4, true)).may_inf());
    const Math m(MathPolicy::Exact);
    AbsVal zero = range::of_constant(Constant::zero(Type::Vec3));
    AbsVal n = range::apply_op(m, Op::Normalize, 0, Type::Vec3, std::array{zero});
    for (int k = 0; k < 3; ++k) EXPECT_EQ(n.c[k], Itv::point(0)); // normalize(0) = 0
    AbsVal any = range::top(m, Type::Vec3);
    n = range::apply_op(m, Op::Normalize, 0, Type::Vec3, std::array{any});
    EXPECT_TRUE(n.finite());    // a NaN or infinite length gives 0
    EXPECT_LE(n.len, 1.000001); // unit up to rounding, tiny and huge arguments included (rescaled)
    const Constant tiny{Type::Vec3, {0, 0, 4.47e-23, 0}};
    EXPECT_EQ(eval_pure_op(Op::Normalize, 0, Type::Vec3, std::array{tiny}).v[2], 1.0);
}

TEST(Numerics, MinMaxClampNaNRules) {
    EXPECT_EQ(op2(Op::Min, Itv::nan_only(), Itv::of(1, 2)), Itv::of(1, 2)); // NaN yields the other
    EXPECT_EQ(op2(Op::Max, Itv::of(-1, 0, true), Itv::point(0)), Itv::point(0));
    const Math m(MathPolicy::Exact);
    const Itv c =
        range::apply_scalar(m, Op::Clamp, false, std::array{Itv::nan_only(), Itv::point(0), Itv::point(1)});
    EXPECT_EQ(c, Itv::point(0)); // clamp(NaN, lo, hi) = lo
}

TEST(Numerics, ZeroTimesInfinityIsNaN) {
    const Itv p = op2(Op::Mul, Itv::of(0, 1), Itv::of(1, kInf));
    EXPECT_TRUE(p.nan);
    EXPECT_TRUE(p.contains(0) && p.contains(kInf));
    EXPECT_FALSE(op2(Op::Mul, Itv::of(1, 2), Itv::of(1, kInf)).nan);
    EXPECT_TRUE(op2(Op::Mul, Itv::of(0, 1e30), Itv::of(0, 1e30)).may_inf()); // overflow
    EXPECT_TRUE(op2(Op::Sub, Itv::of(0, kInf), Itv::of(0, kInf)).nan);       // inf - inf
}

TEST(Numerics, UnitVectorsBoundTheirDots) {
    const Math m(MathPolicy::Exact);
    AbsVal u = range::splat_of(Type::Vec3, Itv::of(-1.0000005, 1.0000005));
    u.len = 1 + 8 * m.u;
    const AbsVal d = range::apply_op(m, Op::Dot, 0, Type::Float, std::array{u, u});
    EXPECT_LE(d.c[0].hi, 1.000002);
    EXPECT_GE(d.c[0].lo, -1.000002);
    const AbsVal r = range::apply_op(m, Op::Reflect, 0, Type::Vec3, std::array{u, u});
    EXPECT_LE(r.len, 1.00001); // a mirror image keeps the length
}

} // namespace
} // namespace lobe
