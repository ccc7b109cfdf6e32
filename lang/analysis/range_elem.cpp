// The interval forms of the ops that are monotone only piecewise or are composed: pow (by the signs
// of x and y), mod, step, smoothstep, mix, sin and cos (at their extremes), tan (by branch).
#include <algorithm>
#include <cmath>

#include "lang/analysis/range_impl.h"

namespace lobe::range::detail {

namespace {
bool is_integer(double x) {
    return std::trunc(x) == x;
}
} // namespace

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

} // namespace lobe::range::detail
