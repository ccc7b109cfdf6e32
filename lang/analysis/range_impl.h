// Internals of the interval domain shared by range.cpp (the basic arithmetic, the dispatcher) and
// range_elem.cpp (pow, mod, step, smoothstep, mix, sin, cos, tan): not part of the interface.
#pragma once
#include "lang/analysis/range.h"

namespace lobe::range::detail {

constexpr double kIntMin = INT32_MIN, kIntMax = INT32_MAX;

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
Pieces pieces(const Itv& a);
Itv signed_itv(int sign, double mlo, double mhi);
Itv add(const Math& m, const Itv& a, const Itv& b);
Itv neg(const Itv& a);
Itv sub(const Math& m, const Itv& a, const Itv& b);
Itv mul(const Math& m, const Itv& a, const Itv& b);
Itv div(const Math& m, const Itv& a, const Itv& b);      // lobe's: a non-finite quotient is 0
Itv ieee_div(const Math& m, const Itv& a, const Itv& b); // C++'s /: ±inf and NaN stay
Itv min_max(const Itv& a, const Itv& b, bool is_min);
// f monotone on [lo, hi]: the semantics at the endpoints; a library function widened outward.
Itv mono(const Math& m, Op op, double lo, double hi, bool increasing, bool lib);
Itv clip(Itv r, double lo, double hi); // keeps a widened result within what the function returns

Itv pow_itv(const Math& m, const Itv& x, const Itv& y);
Itv mod_itv(const Math& m, const Itv& x, const Itv& y);
Itv step_itv(const Itv& e, const Itv& x);
Itv smoothstep_itv(const Math& m, const Itv& e0, const Itv& e1, const Itv& x);
Itv mix_itv(const Math& m, const Itv& a, const Itv& b, const Itv& t);
Itv sincos(const Math& m, Op op, const Itv& a);
Itv tan_itv(const Math& m, const Itv& a);

} // namespace lobe::range::detail
