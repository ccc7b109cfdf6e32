#include "lang/analysis/range.h"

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

namespace {

constexpr double kIntMin = INT32_MIN, kIntMax = INT32_MAX;

Itv int_checked(double lo, double hi) { // wrapping arithmetic: beyond the range, anything
    if (lo < kIntMin || hi > kIntMax) return Itv::of(kIntMin, kIntMax);
    return Itv::of(lo, hi);
}

// Sign pieces of an interval: the negative and positive values as magnitudes [mlo, mhi] (mlo = 0:
// values down to zero, zero excluded); zero itself is a piece of its own.
struct Piece {
    int sign;
    double mlo, mhi;
};
struct Pieces {
    Piece p[2];
    int n = 0;
    bool zero = false;
};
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

bool is_integer(double x) {
    return std::trunc(x) == x;
}

Itv pow_itv(const Math& m, const Itv& x, const Itv& y) {
    Itv r = Itv::none();
    if (y.may_zero()) r = Itv::point(1); // pow(x, 0) = 1, even for a NaN x
    // y without zero, as pieces [ylo, yhi] of one sign
    double ys[2][2];
    int ny = 0;
    if (!y.empty() && y.lo < 0) ys[ny][0] = y.lo, ys[ny][1] = std::min(y.hi, -m.min_pos), ++ny;
    if (!y.empty() && y.hi > 0) ys[ny][0] = std::max(y.lo, m.min_pos), ys[ny][1] = y.hi, ++ny;
    const bool y_nonzero = ny > 0 || y.nan;
    if (!y_nonzero) return r;
    if (x.may_zero()) r = join(r, Itv::point(0)); // pow(0, y) = 0
    auto corners = [&](double xlo, double xhi) {  // x > 0: monotone in x and in y on each y piece
        Itv c = Itv::none();
        for (int k = 0; k < ny; ++k)
            for (double xv : {xlo, xhi})
                for (double yv : {ys[k][0], ys[k][1]}) c = join(c, Itv::point(m.eval(Op::Pow, xv, yv)));
        if (c.empty()) return c;
        c = Itv::of(m.next_down(c.lo, m.lib_ulps), m.next_up(c.hi, m.lib_ulps), c.nan);
        return clip(c, 0, kInf);
    };
    if (x.may_pos()) r = join(r, corners(std::max(x.lo, m.min_pos), x.hi));
    if (x.may_neg()) { // x < 0: 0 for a non-integer y; the signed power |x|^y for an integer y
        const double alo = std::max(-x.hi, m.min_pos), ahi = -x.lo;
        const bool one_int = ny == 1 && ys[0][0] == ys[0][1] && is_integer(ys[0][0]);
        bool any_int = false;
        for (int k = 0; k < ny; ++k)
            any_int =
                any_int || std::floor(ys[k][1]) >= std::ceil(ys[k][0]) || std::isinf(ys[k][1] - ys[k][0]);
        if (!one_int) r = join(r, Itv::point(0));
        Itv mag = any_int ? corners(alo, ahi) : Itv::none();
        if (!mag.empty()) {
            const bool odd = one_int && std::fmod(std::fabs(ys[0][0]), 2.0) == 1.0;
            const bool even = one_int && !odd;
            if (!odd) r = join(r, mag);
            if (!even) r = join(r, neg(mag));
        }
        r.nan = r.nan || mag.nan;
    }
    // NaN: pow(NaN, y != 0); pow(x > 0, NaN) (pow(1, NaN) = 1 is inside the corners' hull anyway)
    if ((x.nan && y_nonzero) || (y.nan && x.may_pos())) r.nan = true;
    if (y.nan && (x.may_zero() || x.may_neg())) r = join(r, Itv::point(0));
    return r;
}

// mod(x, y) = x - y * floor(x / y), 0 for y = 0: within ±|y| up to the rounding of x / y.
Itv mod_itv(const Math& m, const Itv& x, const Itv& y) {
    Itv r = Itv::none();
    if (y.may_zero()) r = Itv::point(0);
    if (x.empty() && !x.nan) return r;
    if (!x.finite() || !y.finite() || x.empty() || y.empty()) return Itv::of(-kInf, kInf, true);
    const double ymax = std::max(std::fabs(y.lo), std::fabs(y.hi));
    const double xmax = std::max(std::fabs(x.lo), std::fabs(x.hi));
    const double ymin = y.may_zero() ? m.min_pos : std::min(std::fabs(y.lo), std::fabs(y.hi));
    if (xmax / ymin > m.max / 4 || xmax > m.max / 4) // x / y or y * floor(x / y) may overflow: inf - inf
        return Itv::of(-kInf, kInf, true);
    const double slack = 4 * xmax * m.u + ymax * 4 * m.u;
    double lo = -ymax - slack, hi = ymax + slack;
    if (y.lo > 0) lo = -slack; // y > 0: [0, y) up to rounding
    if (y.hi < 0) hi = slack;  // y < 0: (y, 0]
    return join(r, Itv::of(m.round_down(lo), m.round_up(hi)));
}

Itv step_itv(const Itv& e, const Itv& x) {
    Itv r = Itv::none();
    if (!x.empty() && !e.empty() && x.lo < e.hi) r = join(r, Itv::point(0));
    if (x.nan || e.nan || (!x.empty() && !e.empty() && x.hi >= e.lo)) r = join(r, Itv::point(1));
    return r;
}

Itv smoothstep_itv(const Math& m, const Itv& e0, const Itv& e1, const Itv& x) {
    Itv r = Itv::none();
    const Itv d = sub(m, e1, e0);
    if (d.may_zero()) r = join(r, step_itv(e0, x));
    if (d.may_neg() || d.may_pos() || d.nan) {
        Itv t = ieee_div(m, sub(m, x, e0), d); // clamp makes NaN 0 and ±inf 0 or 1
        t = min_max(min_max(t, Itv::point(0), false), Itv::point(1), true);
        if (!t.empty()) {
            // t*t*(3 - 2t) increases on [0, 1]; the three roundings stay within 8u of it
            auto h = [&](double v) {
                return m.eval(Op::Mul, m.eval(Op::Mul, v, v), m.eval(Op::Sub, 3.0, m.eval(Op::Mul, 2.0, v)));
            };
            r = join(r, Itv::of(std::max(0.0, m.round_down(h(t.lo) * (1 - 8 * m.u))),
                                m.round_up(h(t.hi) * (1 + 8 * m.u))));
        }
    }
    return r;
}

Itv mix_itv(const Math& m, const Itv& a, const Itv& b, const Itv& t) {
    Itv r = add(m, mul(m, a, sub(m, Itv::point(1), t)), mul(m, b, t)); // a * (1 - t) + b * t
    // t near [0, 1]: a convex combination, up to t's excess and the rounding of four ops
    if (a.finite() && b.finite() && !a.empty() && !b.empty() && !t.nan && !t.empty() && t.lo >= -0.25 &&
        t.hi <= 1.25) {
        const double lo = std::min(a.lo, b.lo), hi = std::max(a.hi, b.hi);
        const double d = std::max({0.0, -t.lo, t.hi - 1}), w = hi - lo;
        const double e = 6 * m.u * std::max(std::fabs(lo), std::fabs(hi)) * (1 + 2 * d);
        r = meet(r, Itv::of(m.round_down(lo - d * w - e), m.round_up(hi + d * w + e), r.nan));
    }
    return r;
}

// sin and cos: the endpoints and the extremes inside; any infinity gives NaN.
Itv sincos(const Math& m, Op op, const Itv& a) {
    Itv r = Itv::none();
    r.nan = a.nan || a.may_inf();
    if (a.empty()) return r;
    const double bound = m.next_up(1.0, m.lib_ulps);
    double lo = std::max(a.lo, -m.max), hi = std::min(a.hi, m.max);
    if (lo > hi) return r; // only infinities
    if (hi - lo >= 4 * M_PI) return join(r, Itv::of(-bound, bound));
    Itv v = join(Itv::point(m.eval(op, lo)), Itv::point(m.eval(op, hi)));
    v = Itv::of(m.next_down(v.lo, m.lib_ulps), m.next_up(v.hi, m.lib_ulps));
    const double phase = op == Op::Sin ? M_PI / 2 : 0.0; // where the function is +1
    auto hits = [&](double at) {                         // some at + 2kπ in [lo, hi]?
        return std::floor((hi - at) / (2 * M_PI)) >= std::ceil((lo - at) / (2 * M_PI));
    };
    if (hits(phase)) v.hi = bound;
    if (hits(phase + M_PI)) v.lo = -bound;
    return join(r, clip(v, -bound, bound));
}

Itv tan_itv(const Math& m, const Itv& a) {
    Itv r = Itv::none();
    r.nan = a.nan || a.may_inf();
    if (a.empty()) return r;
    double lo = std::max(a.lo, -m.max), hi = std::min(a.hi, m.max);
    if (lo > hi) return r;
    // one branch (kπ - π/2, kπ + π/2): increasing; else any finite value (no float is a pole)
    if (std::floor(lo / M_PI + 0.5) == std::floor(hi / M_PI + 0.5) && hi - lo < M_PI)
        return join(r, mono(m, Op::Tan, lo, hi, true, true));
    return join(r, Itv::of(-m.max, m.max));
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
    case Op::Atan2: return atan2_itv(m, a[0], a[1]);
    default: return a.size() == 1 ? unary(m, op, a[0]) : type_range(m, Type::Float);
    }
}

} // namespace lobe::range
