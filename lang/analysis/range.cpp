#include "lang/analysis/range.h"
#include "lang/analysis/range_impl.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "lang/constant.h"
#include "lang/ir/eval_op.h"

namespace lobe::range {

Itv join(const Itv& a, const Itv& b) {
    Itv r;
    r.lo = std::min(a.lo, b.lo);
    r.hi = std::max(a.hi, b.hi);
    if (a.empty()) r.lo = b.lo, r.hi = b.hi;
    if (b.empty()) r.lo = a.lo, r.hi = a.hi;
    r.nan = a.nan || b.nan;
    return r;
}

Itv meet(const Itv& a, const Itv& b) {
    return {std::max(a.lo, b.lo), std::min(a.hi, b.hi), a.nan && b.nan};
}

std::string to_string(const Itv& a) {
    auto num = [](double x) {
        if (x == kInf) return std::string("+inf");
        if (x == -kInf) return std::string("-inf");
        return format_number(x == 0 ? 0.0 : x, true);
    };
    std::string s;
    if (!a.empty()) s = a.lo == a.hi ? "{" + num(a.lo) + "}" : "[" + num(a.lo) + ", " + num(a.hi) + "]";
    if (a.nan) s += s.empty() ? "NaN" : " or NaN";
    return s.empty() ? "nothing" : s;
}

// ---- the policy's arithmetic ----

Math::Math(MathPolicy p) : policy(p), is_double(p == MathPolicy::Double) {
    if (is_double) {
        u = std::ldexp(1.0, -53);
        max = std::numeric_limits<double>::max();
        min_pos = std::numeric_limits<double>::denorm_min();
        min_normal = std::numeric_limits<double>::min();
    } else {
        u = std::ldexp(1.0, -24);
        max = std::numeric_limits<float>::max();
        min_pos = std::numeric_limits<float>::denorm_min();
        min_normal = std::numeric_limits<float>::min();
    }
    // the exact policy's C library is within 1 ulp, SLEEF's within 3.5 (lang/ir/fast_math.h): a value
    // inside an interval is within that of the true function, which is within that of the endpoint's
    lib_ulps = p == MathPolicy::Fast ? 8 : 2;
}

double Math::eval(Op op, double a) const {
    const Constant args[] = {Constant::f(a)};
    return eval_pure_op(op, 0, Type::Float, args, policy).v[0];
}
double Math::eval(Op op, double a, double b) const {
    const Constant args[] = {Constant::f(a), Constant::f(b)};
    return eval_pure_op(op, 0, Type::Float, args, policy).v[0];
}
double Math::eval(Op op, double a, double b, double c) const {
    const Constant args[] = {Constant::f(a), Constant::f(b), Constant::f(c)};
    return eval_pure_op(op, 0, Type::Float, args, policy).v[0];
}
double Math::eval_int(Op op, double a, double b) const {
    const Constant args[] = {Constant::i(static_cast<long long>(a)), Constant::i(static_cast<long long>(b))};
    return eval_pure_op(op, 0, Type::Int, std::span(args, op == Op::Neg ? 1 : 2), policy).v[0];
}

double Math::next_up(double x, int k) const {
    for (int i = 0; i < k && x < kInf && x == x; ++i)
        x = is_double ? std::nextafter(x, kInf) : std::nextafterf(static_cast<float>(x), INFINITY);
    return x;
}
double Math::next_down(double x, int k) const {
    return -next_up(-x, k);
}
double Math::round_up(double x) const {
    if (is_double || x != x || std::fabs(x) == kInf) return x;
    if (x > max) return kInf;
    double f = static_cast<float>(x);
    return f < x ? next_up(f) : f;
}
double Math::round_down(double x) const {
    return -round_up(-x);
}

Itv type_range(const Math& m, Type scalar) {
    (void)m;
    if (scalar == Type::Bool) return Itv::of(0, 1);
    if (scalar == Type::Int) return Itv::of(INT32_MIN, INT32_MAX);
    return Itv::of(-kInf, kInf, true);
}

namespace detail {
namespace {
Itv int_checked(double lo, double hi) { // wrapping arithmetic: beyond the range, anything
    if (lo < kIntMin || hi > kIntMax) return Itv::of(kIntMin, kIntMax);
    return Itv::of(lo, hi);
}
} // namespace

Pieces pieces(const Itv& a) {
    Pieces s;
    if (a.empty()) return s;
    s.zero = a.may_zero();
    if (a.lo < 0) s.p[s.n++] = {-1, a.hi < 0 ? -a.hi : 0.0, -a.lo};
    if (a.hi > 0) s.p[s.n++] = {1, a.lo > 0 ? a.lo : 0.0, a.hi};
    return s;
}
Itv signed_itv(int sign, double mlo, double mhi) {
    return sign > 0 ? Itv::of(mlo, mhi) : Itv::of(-mhi, -mlo);
}

Itv add(const Math& m, const Itv& a, const Itv& b) {
    Itv r = Itv::none();
    r.nan = a.nan || b.nan || (a.hi == kInf && b.lo == -kInf) || (a.lo == -kInf && b.hi == kInf);
    if (a.empty() || b.empty()) return r;
    double lo = m.eval(Op::Add, a.lo, b.lo), hi = m.eval(Op::Add, a.hi, b.hi);
    r.lo = lo == lo ? lo : -kInf; // inf + -inf at a corner: the neighbours reach either infinity
    r.hi = hi == hi ? hi : kInf;
    return r;
}
Itv neg(const Itv& a) {
    return a.empty() ? a : Itv::of(-a.hi, -a.lo, a.nan);
}
Itv sub(const Math& m, const Itv& a, const Itv& b) {
    return add(m, a, neg(b)); // IEEE a - b == a + (-b), rounding included
}

Itv mul(const Math& m, const Itv& a, const Itv& b) {
    Itv r = Itv::none();
    r.nan = a.nan || b.nan;
    const Pieces pa = pieces(a), pb = pieces(b);
    auto low = [&](double x, double y) { // inf of products of magnitudes > x and > y (0: down to 0)
        if (x == 0 || y == 0) return (x == kInf || y == kInf) ? kInf : 0.0;
        return m.eval(Op::Mul, x, y);
    };
    for (int i = 0; i < pa.n; ++i)
        for (int j = 0; j < pb.n; ++j) {
            const Piece &x = pa.p[i], &y = pb.p[j];
            r = join(r, signed_itv(x.sign * y.sign, low(x.mlo, y.mlo), m.eval(Op::Mul, x.mhi, y.mhi)));
        }
    if ((pa.zero && !b.empty()) || (pb.zero && !a.empty())) r = join(r, Itv::point(0));
    if ((pa.zero && b.may_inf()) || (pb.zero && a.may_inf())) r.nan = true; // 0 * inf
    return r;
}

// lobe's division: the IEEE quotient, 0 where it is not finite (sem::div). The IEEE quotient of two
// floats computed in double and rounded to float is the correctly rounded float quotient.
Itv div(const Math& m, const Itv& a, const Itv& b) {
    auto raw = [&](double x, double y) {
        double q = x / y;
        return m.is_double ? q : static_cast<double>(static_cast<float>(q));
    };
    Itv r = Itv::none();
    const Pieces pa = pieces(a), pb = pieces(b);
    for (int i = 0; i < pa.n; ++i)
        for (int j = 0; j < pb.n; ++j) {
            const Piece &x = pa.p[i], &y = pb.p[j];
            double qlo = x.mlo == 0 ? 0.0 : raw(x.mlo, y.mhi);
            double qhi = y.mlo == 0 ? kInf : raw(x.mhi, y.mlo);
            if (qlo != qlo) qlo = kInf; // inf / inf
            if (qhi != qhi) qhi = kInf;
            if (qlo < kInf) r = join(r, signed_itv(x.sign * y.sign, qlo, std::min(qhi, m.max)));
            if (qhi == kInf) r = join(r, Itv::point(0)); // a non-finite quotient is 0
        }
    const bool a_any = !a.empty() || a.nan, b_any = !b.empty() || b.nan;
    if ((pa.zero && b_any) || (pb.zero && a_any) || ((a.nan || b.nan) && a_any && b_any))
        r = join(r, Itv::point(0));
    return r;
}

// The IEEE quotient (smoothstep divides with C++'s `/`, not lobe's div): ±inf and NaN stay.
Itv ieee_div(const Math& m, const Itv& a, const Itv& b) {
    auto raw = [&](double x, double y) {
        double q = x / y;
        return m.is_double ? q : static_cast<double>(static_cast<float>(q));
    };
    Itv r = Itv::none();
    r.nan = a.nan || b.nan || (a.may_inf() && b.may_inf()) || (a.may_zero() && b.may_zero());
    const Pieces pa = pieces(a), pb = pieces(b);
    for (int i = 0; i < pa.n; ++i)
        for (int j = 0; j < pb.n; ++j) {
            const Piece &x = pa.p[i], &y = pb.p[j];
            double qlo = x.mlo == 0 ? 0.0 : raw(x.mlo, y.mhi), qhi = y.mlo == 0 ? kInf : raw(x.mhi, y.mlo);
            if (qlo != qlo) qlo = 0;
            if (qhi != qhi) qhi = kInf;
            r = join(r, signed_itv(x.sign * y.sign, qlo, qhi));
        }
    if (pa.zero && (pb.n > 0)) r = join(r, Itv::point(0));
    if (pb.zero && pa.n > 0) r = join(r, Itv::of(-kInf, kInf)); // x / 0 = ±inf
    return r;
}

Itv min_max(const Itv& a, const Itv& b, bool is_min) {
    Itv r = Itv::none();
    if (!a.empty() && !b.empty())
        r = is_min ? Itv::of(std::min(a.lo, b.lo), std::min(a.hi, b.hi))
                   : Itv::of(std::max(a.lo, b.lo), std::max(a.hi, b.hi));
    if (a.nan) r = join(r, Itv::of(b.lo, b.hi)); // a NaN operand yields the other operand
    if (b.nan) r = join(r, Itv::of(a.lo, a.hi));
    r.nan = a.nan && b.nan;
    return r;
}

// f monotone on [lo, hi] (both in its domain): the semantics at the endpoints; a library function
// widened outward by its error bound.
Itv mono(const Math& m, Op op, double lo, double hi, bool increasing, bool lib) {
    double a = m.eval(op, lo), b = m.eval(op, hi);
    if (!increasing) std::swap(a, b);
    if (lib) a = m.next_down(a, m.lib_ulps), b = m.next_up(b, m.lib_ulps);
    return Itv::of(a, b);
}

// Keeps the result of a widened library call within what the function can return.
Itv clip(Itv r, double lo, double hi) {
    if (r.empty()) return r;
    r.lo = std::clamp(r.lo, lo, hi);
    r.hi = std::clamp(r.hi, lo, hi);
    return r;
}

} // namespace detail

namespace {
using namespace detail;

// mono() of a library function, widened by 3 ulps more: the hyperbolic functions.
Itv hyperbolic(const Math& m, Op op, double lo, double hi, bool increasing) {
    Itv r = mono(m, op, lo, hi, increasing, true);
    if (!r.empty()) r.lo = m.next_down(r.lo, 3), r.hi = m.next_up(r.hi, 3);
    return r;
}

Itv unary(const Math& m, Op op, const Itv& a) {
    const bool nan = a.nan;
    auto with_nan = [](Itv r, bool n) {
        r.nan = r.nan || n;
        return r;
    };
    if (a.empty()) return nan ? Itv::point(m.eval(op, std::nan(""))) : Itv::none(); // only NaN
    switch (op) {
    case Op::Neg: return neg(a);
    case Op::Abs:
        if (a.lo >= 0) return a;
        if (a.hi <= 0) return neg(a);
        return Itv::of(0, std::max(-a.lo, a.hi), nan);
    case Op::Sign: {
        Itv r = Itv::none();
        if (a.lo < 0) r = join(r, Itv::point(-1));
        if (a.hi > 0) r = join(r, Itv::point(1));
        if (a.may_zero() || nan) r = join(r, Itv::point(0)); // sign(NaN) = 0
        return r;
    }
    case Op::Floor:
    case Op::Ceil:
    case Op::Radians:
    case Op::Degrees: return with_nan(mono(m, op, a.lo, a.hi, true, false), nan);
    case Op::Fract: {
        const bool inf = a.may_inf(); // fract(±inf) = inf - inf = NaN
        if (!inf && std::floor(a.lo) == std::floor(a.hi))
            return with_nan(mono(m, op, a.lo, a.hi, true, false), nan);
        return Itv::of(0, m.eval(Op::Fract, -m.min_pos), nan || inf); // [0, the largest value below 1]
    }
    case Op::Sqrt: { // 0 for x <= 0 and for NaN: non-decreasing
        Itv r = mono(m, op, a.lo, a.hi, true, false);
        return nan ? join(r, Itv::point(0)) : r;
    }
    case Op::InverseSqrt: { // 0 for x <= 0 and NaN, 1/sqrt(x) (decreasing) for x > 0
        Itv r = Itv::none();
        if (a.lo <= 0 || nan) r = Itv::point(0);
        if (a.hi > 0) r = join(r, mono(m, op, std::max(a.lo, m.min_pos), a.hi, false, false));
        return r;
    }
    case Op::Exp:
    case Op::Exp2: return with_nan(clip(mono(m, op, a.lo, a.hi, true, true), 0, kInf), nan);
    case Op::Log:
    case Op::Log2: { // x <= 0 and NaN: the log of the smallest normal; increasing for x > 0
        Itv r = Itv::none();
        if (a.lo <= 0 || nan) r = Itv::point(m.eval(op, 0.0));
        if (a.hi > 0) {
            Itv p = mono(m, op, std::max(a.lo, m.min_pos), a.hi, true, true);
            if (a.lo >= 1) p = clip(p, 0, kInf);
            if (a.hi <= 1) p = clip(p, -kInf, 0);
            r = join(r, p);
        }
        return r;
    }
    case Op::Sin:
    case Op::Cos: return sincos(m, op, a);
    case Op::Tan: return tan_itv(m, a);
    case Op::Asin:
    case Op::Acos:
    case Op::Atan: { // asin, acos clamp their argument to [-1, 1]
        const bool inc = op != Op::Acos;
        const double lo = op == Op::Atan ? a.lo : std::clamp(a.lo, -1.0, 1.0);
        const double hi = op == Op::Atan ? a.hi : std::clamp(a.hi, -1.0, 1.0);
        Itv r = mono(m, op, lo, hi, inc, true);
        const double half_pi = m.round_up(M_PI / 2), pi = m.round_up(M_PI);
        r = op == Op::Acos ? clip(r, 0, pi) : clip(r, -half_pi, half_pi);
        if (op != Op::Acos && a.lo >= 0) r = clip(r, 0, half_pi);
        if (op != Op::Acos && a.hi <= 0) r = clip(r, -half_pi, 0);
        return with_nan(r, nan);
    }
    case Op::Trunc:
    case Op::Round:
    case Op::RoundEven: return with_nan(mono(m, op, a.lo, a.hi, true, false), nan);
    case Op::Modf: // the fraction, with x's sign: in (-1, 1), +-0 at +-inf
        if (a.empty()) return with_nan(Itv::none(), nan);
        return with_nan(Itv::of(a.lo < 0 ? -1 : 0, a.hi > 0 ? 1 : 0), nan);
    case Op::FrexpMant: { // |m| in [0.5, 1); 0, +-inf and NaN are their own mantissa
        Itv r = Itv::none();
        if (a.may_pos()) r = join(r, Itv::of(0.5, 1));
        if (a.may_neg()) r = join(r, Itv::of(-1, -0.5));
        if (a.lo == -kInf) r = join(r, Itv::point(-kInf));
        if (a.hi == kInf) r = join(r, Itv::point(kInf));
        return with_nan(a.may_zero() ? join(r, Itv::point(0)) : r, nan);
    }
    case Op::FrexpExp: // the exponent of the working type (denormals included), 0 for 0, inf and NaN
        return m.is_double ? Itv::of(-1073, 1024) : Itv::of(-148, 128);
    // glibc's float sinh..atanh are within 2.2 ulp (docs/accuracy.md), not 1: widened by 3 ulps more
    case Op::Sinh:
    case Op::Asinh: return with_nan(hyperbolic(m, op, a.lo, a.hi, true), nan);
    case Op::Tanh: return with_nan(clip(hyperbolic(m, op, a.lo, a.hi, true), -1, 1), nan);
    case Op::Cosh: { // decreasing below 0, increasing above; at least 1
        Itv r = Itv::none();
        if (a.lo < 0) r = join(r, hyperbolic(m, op, a.lo, std::min(a.hi, 0.0), false));
        if (a.hi >= 0) r = join(r, hyperbolic(m, op, std::max(a.lo, 0.0), a.hi, true));
        return with_nan(clip(r, 1, kInf), nan);
    }
    case Op::Acosh: // the argument raised to 1: increasing, at least 0
        return with_nan(clip(hyperbolic(m, op, std::max(a.lo, 1.0), std::max(a.hi, 1.0), true), 0, kInf),
                        nan);
    case Op::Atanh: { // the argument clamped to +-(1 - 2^-24): increasing
        const double below_one = 1 - 0x1p-24;
        return with_nan(hyperbolic(m, op, std::clamp(a.lo, -below_one, below_one),
                                   std::clamp(a.hi, -below_one, below_one), true),
                        nan);
    }
    default: return type_range(m, Type::Float);
    }
}

Itv atan2_itv(const Math& m, const Itv& y, const Itv& x) {
    if (y.empty() || x.empty()) return Itv::nan_only();
    const double pi = m.next_up(m.round_up(M_PI), m.lib_ulps);
    Itv r = Itv::of(-pi, pi, x.nan || y.nan);
    if (y.lo > 0) r.lo = 0; // the upper half plane (y = -0 is not > 0)
    if (y.hi < 0) r.hi = 0;
    return r;
}

Itv int_op(const Math& m, Op op, std::span<const Itv> args) {
    const Itv& a = args[0];
    if (a.empty()) return Itv::none();
    if (op == Op::Neg) return a.lo == kIntMin ? Itv::of(kIntMin, kIntMax) : Itv::of(-a.hi, -a.lo);
    if (op == Op::Abs) { // abs(INT_MIN) = INT_MIN (it wraps)
        if (a.lo == kIntMin) return Itv::of(kIntMin, kIntMax);
        return a.lo >= 0 ? a : a.hi <= 0 ? Itv::of(-a.hi, -a.lo) : Itv::of(0, std::max(-a.lo, a.hi));
    }
    if (op == Op::Sign) return Itv::of(a.lo < 0 ? -1 : a.lo > 0 ? 1 : 0, a.hi > 0 ? 1 : a.hi < 0 ? -1 : 0);
    if (args.size() < 2) return Itv::of(kIntMin, kIntMax);
    const Itv& b = args[1];
    if (b.empty()) return Itv::none();
    switch (op) {
    case Op::Add: return int_checked(a.lo + b.lo, a.hi + b.hi);
    case Op::Sub: return int_checked(a.lo - b.hi, a.hi - b.lo);
    case Op::Mul: {
        double c[] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
        return int_checked(*std::min_element(c, c + 4), *std::max_element(c, c + 4));
    }
    case Op::Div: { // truncated, monotone on each sign of b; x / 0 = 0; INT_MIN / -1 = INT_MIN
        Itv r = b.may_zero() ? Itv::point(0) : Itv::none();
        for (auto [blo, bhi] : {std::pair{b.lo, std::min(b.hi, -1.0)}, std::pair{std::max(b.lo, 1.0), b.hi}})
            if (blo <= bhi)
                for (double x : {a.lo, a.hi})
                    for (double y : {blo, bhi}) r = join(r, Itv::point(std::min(std::trunc(x / y), kIntMax)));
        if (a.lo == kIntMin && b.contains(-1)) r = join(r, Itv::point(m.eval_int(Op::Div, kIntMin, -1)));
        return r;
    }
    case Op::Min: return min_max(a, b, true);
    case Op::Max: return min_max(a, b, false);
    case Op::Clamp: return args[2].empty() ? Itv::none() : min_max(min_max(a, b, false), args[2], true);
    case Op::Rem: { // |a % b| < |b|, with the sign of a; x % 0 = 0
        const double bm = std::max(0.0, std::max(std::fabs(b.lo), std::fabs(b.hi)) - 1);
        return Itv::of(a.lo >= 0 ? 0.0 : std::max(a.lo, -bm), a.hi <= 0 ? 0.0 : std::min(a.hi, bm));
    }
    default: return Itv::of(kIntMin, kIntMax);
    }
}

} // namespace

Itv square(const Math& m, const Itv& a) {
    Itv r = mul(m, a, a);
    if (!r.empty()) r.lo = std::max(r.lo, 0.0); // x * x >= 0 (or NaN)
    if (a.empty()) return r;
    const double mlo = a.may_zero() ? 0.0 : std::min(std::fabs(a.lo), std::fabs(a.hi));
    return meet(r, Itv::of(m.eval(Op::Mul, mlo, mlo), kInf, r.nan));
}

Itv apply_scalar(const Math& m, Op op, bool is_int, std::span<const Itv> a) {
    for (const Itv& x : a)
        if (x.bottom()) return Itv::none(); // unreachable
    if (is_int) return int_op(m, op, a);
    switch (op) {
    case Op::Add: return add(m, a[0], a[1]);
    case Op::Sub: return sub(m, a[0], a[1]);
    case Op::Mul: return mul(m, a[0], a[1]);
    case Op::Div: return div(m, a[0], a[1]);
    case Op::Pow: return pow_itv(m, a[0], a[1]);
    case Op::Mod: return mod_itv(m, a[0], a[1]);
    case Op::Min: return min_max(a[0], a[1], true);
    case Op::Max: return min_max(a[0], a[1], false);
    case Op::Clamp: return min_max(min_max(a[0], a[1], false), a[2], true); // min(max(x, lo), hi)
    case Op::Mix: return mix_itv(m, a[0], a[1], a[2]);
    case Op::Step: return step_itv(a[0], a[1]);
    case Op::Smoothstep: return smoothstep_itv(m, a[0], a[1], a[2]);
    case Op::Fma: return add(m, mul(m, a[0], a[1]), a[2]); // a * b + c, rounded twice
    case Op::Atan2: return atan2_itv(m, a[0], a[1]);
    default: return a.size() == 1 ? unary(m, op, a[0]) : type_range(m, Type::Float);
    }
}

} // namespace lobe::range