// The interval domain of `lobe check --numerics` (docs/numerics.md): per component an interval
// [lo, hi] of non-NaN values (bounds are values of the working type, ±inf included) plus a may-be-NaN
// flag; for float vectors also an upper bound on the Euclidean length ("unit or zero" is len ≤ 1+δ).
//
// The transfer functions agree with lang/ir/semantics.h by construction: wherever an op is monotone
// on a piece of its domain, the bounds are the op's own semantics (eval_pure_op in the module's
// policy) evaluated at the piece's endpoints — library functions widened outward by their error
// bound, since a ≤ 1 ulp function need not be monotone — and the hard cases (x/0, pow(0, y),
// sqrt(x < 0), normalize(0), NaN rules of min/max ...) are pieces of their own. Non-monotone ops
// (mul, pow, sin, cos, tan, mod, dot, smoothstep ...) are split into monotone pieces or composed
// from the ops their semantics are written with.
#pragma once
#include <algorithm>
#include <array>
#include <limits>
#include <span>
#include <string>

#include "lang/constant.h"
#include "lang/ir/ops.h"
#include "lang/ir/policy.h"
#include "lang/types.h"

namespace lobe::range {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct Itv {
    double lo = kInf, hi = -kInf; // the non-NaN values; lo > hi: none (-0 and +0 are one value 0)
    bool nan = false;             // NaN is possible

    static Itv none() { return {}; }
    static Itv of(double lo, double hi, bool nan = false) { return {lo, hi, nan}; }
    static Itv point(double x) { return x != x ? Itv{kInf, -kInf, true} : Itv{x, x, false}; }
    static Itv nan_only() { return {kInf, -kInf, true}; }

    bool empty() const { return lo > hi; } // no non-NaN value (NaN may still be possible)
    bool bottom() const { return empty() && !nan; }
    bool may_inf() const { return !empty() && (lo == -kInf || hi == kInf); }
    bool finite() const { return !nan && !may_inf(); }
    bool may_neg() const { return !empty() && lo < 0; }
    bool may_pos() const { return !empty() && hi > 0; }
    bool may_zero() const { return !empty() && lo <= 0 && hi >= 0; }
    bool is_point() const { return !nan && lo == hi; }
    bool contains(double x) const { return x != x ? nan : (lo <= x && x <= hi); }
    bool operator==(const Itv& o) const {
        return nan == o.nan && ((empty() && o.empty()) || (lo == o.lo && hi == o.hi));
    }
};

Itv join(const Itv& a, const Itv& b);
Itv meet(const Itv& a, const Itv& b);
std::string to_string(const Itv& a); // "[0, 1.5]", "[-inf, 3] or NaN", "{2}"

// The arithmetic of one policy: its precision, its limits, and its semantics at a point.
struct Math {
    explicit Math(MathPolicy p);
    MathPolicy policy;
    bool is_double;
    double u;          // unit roundoff: 2^-24 (float), 2^-53 (double)
    double max;        // the largest finite value
    double min_pos;    // the smallest positive value (a denormal)
    double min_normal; // the smallest normal value
    int lib_ulps;      // the outward widening of a library function's result (2 × its error bound)

    // The op's semantics (lang/ir/semantics.h through eval_pure_op) on float (or int) scalars.
    double eval(Op op, double a) const;
    double eval(Op op, double a, double b) const;
    double eval(Op op, double a, double b, double c) const;
    double eval_int(Op op, double a, double b = 0) const;
    double next_up(double x, int k = 1) const;   // k representable steps toward +inf
    double next_down(double x, int k = 1) const; // toward -inf
    double round_up(double x) const;             // the smallest working-type value >= x
    double round_down(double x) const;
};

// A scalar componentwise op (ops.def's SameN/SameF ops) on intervals; `is_int` for int operands.
// Every componentwise op of ops.def is a case; anything else returns the whole range.
Itv apply_scalar(const Math& m, Op op, bool is_int, std::span<const Itv> args);
Itv square(const Math& m, const Itv& a); // a * a, both operands the same value

// The whole range of a scalar type: every finite float and ±inf, or NaN (ints: INT_MIN..INT_MAX).
Itv type_range(const Math& m, Type scalar);

// The abstract value of an IR value: one interval per component (bool: within [0, 1], int: integer
// bounds) and, for float vectors, an upper bound of the Euclidean length and whether all components
// are one value (a splat). A bottom component means "never computed" (unreachable code).
struct AbsVal {
    Type type = Type::Void;
    std::array<Itv, 4> c{};
    double len = kInf;    // float vectors without NaN components: |v| <= len (real arithmetic)
    bool uniform = false; // every component is the same value

    int n() const { return std::min(width(type), 4); }
    bool bottom() const;
    bool finite() const;  // no component may be ±inf or NaN
    bool may_neg() const; // some component may be < 0
    bool may_nan() const;
    bool may_inf() const;
    Itv hull() const; // the join of the components
    bool operator==(const AbsVal& o) const;
};

AbsVal top(const Math& m, Type t);
AbsVal bottom(Type t);
AbsVal of_constant(const Constant& c);
AbsVal splat_of(Type t, const Itv& x); // every component x (not known to be one value)
AbsVal join(const AbsVal& a, const AbsVal& b);
AbsVal meet(const AbsVal& a, const AbsVal& b);
// Recomputes `len` from the components and clips the components by `len`.
void tighten(const Math& m, AbsVal& v);
std::string to_string(const AbsVal& v); // "[0, 1]" or "([0, 1], [0, 1], {0})"

// Every pure op of ops.def on abstract operands: `result` is the instruction's type, `imm` its
// immediate (swizzle codes). `same` says the two operands are one value (x * x, dot(v, v)).
AbsVal apply_op(const Math& m, Op op, int imm, Type result, std::span<const AbsVal> args, bool same = false);

// The bound of |R| for R = X - 2 (X·Y) Y computed in the working precision (a mirror image: |X| when
// |Y| = 1), given |X| <= lx and |Y| <= ly.
double mirror_len(const Math& m, double lx, double ly);

} // namespace lobe::range
