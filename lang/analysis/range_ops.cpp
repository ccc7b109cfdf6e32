// Abstract values of whole IR values: componentwise ops through apply_scalar, comparisons, logic,
// conversions, shuffles and the geometric ops (composed from the scalar ops their semantics in
// lang/ir/semantics.h are written with, then clipped by the Cauchy-Schwarz and triangle bounds).
#include <algorithm>
#include <cmath>

#include "lang/analysis/range.h"
#include "lang/ir/eval_op.h"
#include "lang/ir/semantics.h"

namespace lobe::range {

bool AbsVal::bottom() const {
    for (int k = 0; k < n(); ++k)
        if (c[k].bottom()) return true;
    return n() == 0;
}
bool AbsVal::finite() const {
    for (int k = 0; k < n(); ++k)
        if (!c[k].finite()) return false;
    return true;
}
bool AbsVal::may_neg() const {
    for (int k = 0; k < n(); ++k)
        if (c[k].may_neg()) return true;
    return false;
}
bool AbsVal::may_nan() const {
    for (int k = 0; k < n(); ++k)
        if (c[k].nan) return true;
    return false;
}
bool AbsVal::may_inf() const {
    for (int k = 0; k < n(); ++k)
        if (c[k].may_inf()) return true;
    return false;
}
Itv AbsVal::hull() const {
    Itv r = Itv::none();
    for (int k = 0; k < n(); ++k) r = join(r, c[k]);
    return r;
}
bool AbsVal::operator==(const AbsVal& o) const {
    if (type != o.type || uniform != o.uniform || len != o.len) return false;
    for (int k = 0; k < n(); ++k)
        if (!(c[k] == o.c[k])) return false;
    return true;
}

AbsVal top(const Math& m, Type t) {
    AbsVal v;
    v.type = t;
    for (int k = 0; k < v.n(); ++k) v.c[k] = type_range(m, scalar_of(t));
    return v;
}
AbsVal bottom(Type t) {
    AbsVal v;
    v.type = t;
    return v;
}
AbsVal of_constant(const Constant& c) {
    AbsVal v;
    v.type = c.type;
    v.uniform = true;
    for (size_t k = 0; k < v.c.size(); ++k) {
        if (static_cast<int>(k) >= v.n()) break;
        v.c[k] = Itv::point(c.v[k]);
        v.uniform = v.uniform && (c.v[k] == c.v[0] || (c.v[k] != c.v[k] && c.v[0] != c.v[0]));
    }
    if (is_vector(c.type)) { // its length, up to double rounding (NaN or inf: none)
        double s = 0;
        for (int k = 0; k < v.n(); ++k) s += c.v[k] * c.v[k];
        v.len = std::isfinite(s) ? std::sqrt(s) * (1 + 1e-15) : kInf;
    }
    return v;
}
AbsVal splat_of(Type t, const Itv& x) {
    AbsVal v;
    v.type = t;
    for (int k = 0; k < v.n(); ++k) v.c[k] = x;
    return v;
}

AbsVal join(const AbsVal& a, const AbsVal& b) {
    if (a.bottom()) return b;
    if (b.bottom()) return a;
    AbsVal r;
    r.type = a.type;
    for (int k = 0; k < r.n(); ++k) r.c[k] = join(a.c[k], b.c[k]);
    r.len = std::max(a.len, b.len);
    r.uniform = a.uniform && b.uniform;
    return r;
}
AbsVal meet(const AbsVal& a, const AbsVal& b) {
    AbsVal r = a;
    for (int k = 0; k < r.n(); ++k) r.c[k] = meet(a.c[k], b.c[k]);
    r.len = std::min(a.len, b.len);
    r.uniform = a.uniform || b.uniform;
    return r;
}

void tighten(const Math& m, AbsVal& v) {
    if (!is_float_based(v.type) || v.bottom()) return;
    if (v.may_inf()) { // an infinite component: no length bound (a real bound of a sum need not hold)
        v.len = kInf;
        return;
    }
    double s = 0;
    for (int k = 0; k < v.n(); ++k) {
        const Itv& c = v.c[k];
        const double a = c.empty() ? 0.0 : std::max(std::fabs(c.lo), std::fabs(c.hi));
        s += a * a;
    }
    v.len = std::min(v.len, std::sqrt(s) * (1 + 1e-15)); // a real bound: double rounding margin
    if (v.len == kInf) return;
    const double b = m.round_up(v.len);
    for (int k = 0; k < v.n(); ++k)
        if (!v.c[k].empty()) v.c[k].lo = std::max(v.c[k].lo, -b), v.c[k].hi = std::min(v.c[k].hi, b);
}

std::string to_string(const AbsVal& v) {
    if (v.n() == 1) return to_string(v.c[0]);
    bool same = true;
    for (int k = 1; k < v.n(); ++k) same = same && v.c[k] == v.c[0];
    if (same) return to_string(v.c[0]) + " per component";
    std::string s = "(";
    for (int k = 0; k < v.n(); ++k) s += (k ? ", " : "") + to_string(v.c[k]);
    return s + ")";
}

double mirror_len(const Math& m, double lx, double ly) {
    const double l2 = ly * ly;
    return lx * (1 + 2 * l2 * std::max(0.0, l2 - 1) + 16 * m.u * std::max(1.0, l2)) * (1 + 1e-15);
}

namespace {

bool may_true(const Itv& b) {
    return !b.empty() && b.hi >= 1;
}
bool may_false(const Itv& b) {
    return !b.empty() && b.lo <= 0;
}
Itv boolean(bool t, bool f) {
    return Itv::of(f ? 0 : 1, t ? 1 : 0);
}
Itv sc(const Math& m, Op op, std::initializer_list<Itv> a) {
    return apply_scalar(m, op, false, std::span(a.begin(), a.size()));
}
double maxabs(const Itv& x) {
    return x.empty() ? 0.0 : std::max(std::fabs(x.lo), std::fabs(x.hi));
}
double minabs(const Itv& x) {
    return x.may_zero() || x.empty() ? 0.0 : std::min(std::fabs(x.lo), std::fabs(x.hi));
}
double gamma(const Math& m, int n) { // the error factor of an n-term float sum of products
    return n * m.u / (1 - n * m.u);
}

Itv compare(Op op, const Itv& a, const Itv& b) {
    if (op == Op::Gt) return compare(Op::Lt, b, a);
    if (op == Op::Ge) return compare(Op::Le, b, a);
    const bool both = !a.empty() && !b.empty(), nan = a.nan || b.nan;
    if (op == Op::Lt) return boolean(both && a.lo < b.hi, nan || (both && a.hi >= b.lo));
    return boolean(both && a.lo <= b.hi, nan || (both && a.hi > b.lo)); // Le
}

Itv dot_itv(const Math& m, const AbsVal& a, const AbsVal& b, bool same) {
    Itv s = same ? square(m, a.c[0]) : sc(m, Op::Mul, {a.c[0], b.c[0]});
    for (int k = 1; k < a.n(); ++k)
        s = sc(m, Op::Add, {s, same ? square(m, a.c[k]) : sc(m, Op::Mul, {a.c[k], b.c[k]})});
    if (same && !s.empty()) s.lo = std::max(s.lo, 0.0);
    // |fl(a·b)| <= (1 + γn) |a| |b| (Cauchy-Schwarz), where no product or partial sum can overflow
    if (a.len < kInf && b.len < kInf && a.len * b.len * a.n() < m.max / 2) {
        const double bound = m.round_up(a.len * b.len * (1 + gamma(m, a.n())) * (1 + 1e-15));
        s = meet(s, Itv::of(-bound, bound, s.nan));
    }
    return s;
}

AbsVal vec_of(Type t, std::initializer_list<Itv> comps) {
    AbsVal v;
    v.type = t;
    int k = 0;
    for (const Itv& c : comps) v.c[k++] = c;
    return v;
}

AbsVal normalize(const Math& m, const AbsVal& a) {
    // lobe's normalize (lang/ir/semantics.h): a / |a| for every finite a != 0, rescaled by a power of
    // two first where dot(a, a) would under- or overflow, so the result is unit up to rounding; the
    // zero vector when a is 0 or has a NaN or infinite component
    const Itv l2 = dot_itv(m, a, a, true);
    bool may_ok = false, all_may_zero = true, may_bad = false;
    for (int k = 0; k < a.n(); ++k) {
        const Itv& c = a.c[k];
        if (!c.empty() && !(c.lo == 0 && c.hi == 0) && c.lo < kInf && c.hi > -kInf) may_ok = true;
        all_may_zero = all_may_zero && (c.empty() ? c.nan : c.may_zero());
        may_bad = may_bad || c.nan || c.hi == kInf || c.lo == -kInf;
    }
    const bool may_zero = all_may_zero || may_bad;
    const double one = m.round_up(1 + 4 * m.u);
    AbsVal r = bottom(a.type);
    for (int k = 0; k < a.n(); ++k) {
        Itv c = Itv::none();
        if (may_ok) {
            c = Itv::of(a.c[k].lo < 0 || a.c[k].nan ? -one : 0.0, a.c[k].hi > 0 || a.c[k].nan ? one : 0.0);
            // a_k > 0: at least a_k / |a|, less rounding (relative) and a subnormal step (absolute: a
            // component far below the largest may become subnormal once rescaled)
            if (!a.c[k].empty() && !a.c[k].nan && a.c[k].lo > 0 && l2.hi < kInf)
                c.lo =
                    std::max(0.0, m.round_down(a.c[k].lo / std::sqrt(l2.hi) * (1 - 4 * m.u) - m.min_normal));
            if (!a.c[k].empty() && !a.c[k].nan && a.c[k].hi < 0 && l2.hi < kInf)
                c.hi = std::min(0.0, m.round_up(a.c[k].hi / std::sqrt(l2.hi) * (1 - 4 * m.u) + m.min_normal));
        }
        if (may_zero) c = join(c, Itv::point(0));
        r.c[k] = c;
    }
    r.len = may_ok ? 1 + 8 * m.u : 0.0;
    return r;
}

AbsVal geometric(const Math& m, Op op, Type result, std::span<const AbsVal> a, bool same) {
    const int n = a[0].n();
    switch (op) {
    case Op::Dot: return vec_of(Type::Float, {dot_itv(m, a[0], a[1], same)});
    case Op::Length: { // std::sqrt of dot(a, a) >= 0: NaN stays NaN
        const Itv dd = dot_itv(m, a[0], a[0], true);
        Itv l = sc(m, Op::Sqrt, {dd});
        l.nan = dd.nan;
        if (a[0].len < kInf && a[0].len * a[0].len * n < m.max / 2) // dot(a, a) cannot overflow
            l = meet(l, Itv::of(0, m.round_up(a[0].len * (1 + gamma(m, n + 1))), l.nan));
        return vec_of(Type::Float, {l});
    }
    case Op::Distance: {
        AbsVal d = bottom(a[0].type);
        for (int k = 0; k < n; ++k) d.c[k] = sc(m, Op::Sub, {a[0].c[k], a[1].c[k]});
        if (a[0].len < kInf && a[1].len < kInf) d.len = (a[0].len + a[1].len) * (1 + 2 * m.u);
        tighten(m, d); // an overflowing difference drops the bound
        return geometric(m, Op::Length, result, std::span(&d, 1), true);
    }
    case Op::Normalize: return normalize(m, a[0]);
    case Op::Cross: {
        auto c = [&](int i, int j) {
            return sc(m, Op::Sub,
                      {sc(m, Op::Mul, {a[0].c[i], a[1].c[j]}), sc(m, Op::Mul, {a[0].c[j], a[1].c[i]})});
        };
        AbsVal r = vec_of(Type::Vec3, {c(1, 2), c(2, 0), c(0, 1)});
        if (a[0].len < kInf && a[1].len < kInf) r.len = a[0].len * a[1].len * (1 + 8 * m.u);
        tighten(m, r);
        return r;
    }
    case Op::Reflect: { // I - 2 dot(N, I) N
        const AbsVal &i = a[0], &nrm = a[1];
        const Itv d = sc(m, Op::Mul, {Itv::point(2), dot_itv(m, nrm, i, false)});
        AbsVal r = bottom(result);
        for (int k = 0; k < n; ++k) r.c[k] = sc(m, Op::Sub, {i.c[k], sc(m, Op::Mul, {d, nrm.c[k]})});
        if (i.len < kInf && nrm.len < kInf) r.len = mirror_len(m, i.len, nrm.len);
        return r;
    }
    case Op::Refract: { // k = 1 - eta^2 (1 - d^2); k < 0: 0; else eta I - (eta d + sqrt(k)) N
        const AbsVal &i = a[0], &nrm = a[1];
        const Itv eta = a[2].c[0], d = dot_itv(m, nrm, i, false);
        const Itv k = sc(
            m, Op::Sub,
            {Itv::point(1), sc(m, Op::Mul, {square(m, eta), sc(m, Op::Sub, {Itv::point(1), square(m, d)})})});
        AbsVal r = bottom(result);
        const Itv kk =
            k.empty() ? Itv::nan_only() : Itv::of(std::max(k.lo, 0.0), k.hi, k.nan); // NaN < 0 is false
        const bool lit = k.nan || (!k.empty() && k.hi >= 0);
        Itv root = sc(m, Op::Sqrt, {kk}); // std::sqrt: NaN stays NaN
        root.nan = kk.nan;
        const Itv s = sc(m, Op::Add, {sc(m, Op::Mul, {eta, d}), root});
        for (int c = 0; c < n; ++c) {
            r.c[c] = lit ? sc(m, Op::Sub, {sc(m, Op::Mul, {eta, i.c[c]}), sc(m, Op::Mul, {s, nrm.c[c]})})
                         : Itv::none();
            if (k.may_neg()) r.c[c] = join(r.c[c], Itv::point(0));
        }
        return r;
    }
    case Op::Faceforward: { // dot(Nref, I) < 0 ? N : -N
        const Itv d = dot_itv(m, a[2], a[1], false);
        const bool keep = !d.empty() && d.lo < 0, flip = d.nan || (!d.empty() && d.hi >= 0);
        AbsVal r = bottom(result);
        for (int k = 0; k < n; ++k) {
            const Itv x = a[0].c[k];
            r.c[k] = join(keep ? x : Itv::none(), flip ? Itv::of(-x.hi, -x.lo, x.nan) : Itv::none());
            if (x.empty() && flip) r.c[k] = join(r.c[k], Itv::of(kInf, -kInf, x.nan));
        }
        r.len = a[0].len;
        return r;
    }
    default: return top(m, result);
    }
}

AbsVal convert(const Math& m, Type to_type, const AbsVal& a) {
    const Type from = scalar_of(a.type), to = scalar_of(to_type);
    AbsVal r = bottom(to_type);
    if (a.type == to_type) return a;
    for (int k = 0; k < r.n(); ++k) { // per component (bvecN, ivecN, vecN of one width)
        const Itv x = a.c[k];
        if (to == Type::Bool) { // x != 0 (NaN -> true)
            const bool t = x.nan || (!x.empty() && !(x.lo == 0 && x.hi == 0));
            r.c[k] = boolean(t, x.may_zero());
        } else if (from == Type::Bool) {
            r.c[k] = x;
        } else if (to == Type::Int) { // truncation, NaN -> 0, saturating: non-decreasing
            Itv c = x.empty() ? Itv::none() : Itv::of(sem::to_int(x.lo), sem::to_int(x.hi));
            r.c[k] = x.nan ? join(c, Itv::point(0)) : c;
        } else { // int -> float, rounded to the working type: non-decreasing
            r.c[k] = x.empty() ? x
                               : Itv::of(m.is_double ? x.lo : static_cast<float>(x.lo),
                                         m.is_double ? x.hi : static_cast<float>(x.hi));
        }
    }
    return r;
}

AbsVal shuffle(Op op, int imm, Type result, std::span<const AbsVal> a) {
    AbsVal r = bottom(result);
    switch (op) {
    case Op::Splat:
        for (int k = 0; k < r.n(); ++k) r.c[k] = a[0].c[0];
        r.uniform = true;
        r.len = kInf;
        return r;
    case Op::Construct: {
        int k = 0;
        for (const AbsVal& x : a)
            for (int j = 0; j < x.n(); ++j) r.c[k++] = x.c[j];
        r.len = kInf;
        return r;
    }
    case Op::Swizzle:
        for (int k = 0; k < std::min(swizzle_count(imm), 4); ++k) r.c[k] = a[0].c[swizzle_comp(imm, k)];
        r.len = a[0].len; // a subset of the components: no longer than the vector
        return r;
    default: // Insert
        for (int k = 0; k < a[0].n(); ++k) r.c[k] = a[0].c[k];
        for (int k = 0; k < std::min(swizzle_count(imm), 4); ++k)
            r.c[swizzle_comp(imm, k)] = a[1].n() > 1 ? a[1].c[k] : a[1].c[0];
        r.len = kInf;
        return r;
    }
}

// ldexp(x, e) = x * 2^e: monotone in x for each e, and in e for each sign of x, so the extremes lie at
// the corners (and at 0 when x may be 0).
Itv ldexp_itv(const Math& m, const Itv& x, const Itv& e) {
    if (x.empty() || e.empty()) return x.nan && !e.empty() ? Itv::nan_only() : Itv::none();
    auto at = [&](double v, double k) {
        const Constant args[] = {Constant::f(v), Constant::i(static_cast<long long>(k))};
        return eval_pure_op(Op::Ldexp, 0, Type::Float, args, m.policy).v[0];
    };
    Itv r = Itv::none();
    for (double v : {x.lo, x.hi})
        for (double k : {e.lo, e.hi}) r = join(r, Itv::point(at(v, k)));
    if (x.may_zero()) r = join(r, Itv::point(0));
    r.nan = x.nan;
    return r;
}

// The length bound of a componentwise result, where one is known from the operands' bounds.
double cw_len(const Math& m, Op op, std::span<const AbsVal> a) {
    auto splat_max = [&](const AbsVal& v) { return v.uniform ? maxabs(v.c[0]) : kInf; };
    switch (op) {
    case Op::Neg: return a[0].len;
    case Op::Add:
    case Op::Sub: return (a[0].len + a[1].len) * (1 + m.u);
    case Op::Mul: return std::min(a[0].len * splat_max(a[1]), a[1].len * splat_max(a[0])) * (1 + 2 * m.u);
    case Op::Div:
        if (a[1].uniform && minabs(a[1].c[0]) > 0) return a[0].len / minabs(a[1].c[0]) * (1 + 2 * m.u);
        return kInf;
    default: return kInf;
    }
}

} // namespace

AbsVal apply_op(const Math& m, Op op, int imm, Type result, std::span<const AbsVal> a, bool same) {
    for (const AbsVal& x : a)
        if (x.bottom()) return bottom(result);
    const uint32_t flags = op_info(op).flags;
    AbsVal r = bottom(result);
    if (flags & CW) { // componentwise, int or float
        const bool is_int = is_int_based(a[0].type);
        for (int k = 0; k < r.n(); ++k) {
            Itv args[3];
            for (size_t j = 0; j < a.size(); ++j) args[j] = a[j].c[a[j].n() > 1 ? k : 0];
            r.c[k] = same && op == Op::Mul ? square(m, args[0])
                                           : apply_scalar(m, op, is_int, std::span(args, a.size()));
        }
        bool uni = true;
        for (const AbsVal& x : a) uni = uni && x.uniform;
        r.uniform = uni;
        if (is_float_based(result) && result != Type::Float) r.len = cw_len(m, op, a);
        tighten(m, r);
        return r;
    }
    // component k of operand j (a scalar operand for every k)
    auto comp = [&](size_t j, int k) -> const Itv& { return a[j].c[a[j].n() > 1 ? k : 0]; };
    auto equal_itv = [](const Itv& x, const Itv& y, bool& t, bool& f) { // may be equal (t), unequal (f)
        t = t && !meet(Itv::of(x.lo, x.hi), Itv::of(y.lo, y.hi)).empty();
        f = f || x.nan || y.nan || !(x.is_point() && y.is_point() && x.lo == y.lo);
    };
    switch (op) {
    case Op::Rem:
        for (int k = 0; k < r.n(); ++k)
            r.c[k] = apply_scalar(m, op, true, std::array{comp(0, k), comp(1, k)});
        return r;
    case Op::Lt:
    case Op::Le:
    case Op::Gt:
    case Op::Ge:
        for (int k = 0; k < r.n(); ++k) r.c[k] = compare(op, comp(0, k), comp(1, k));
        return r;
    case Op::EqualCw:
    case Op::NotEqualCw:
        for (int k = 0; k < r.n(); ++k) {
            bool t = true, f = false;
            equal_itv(comp(0, k), comp(1, k), t, f);
            r.c[k] = op == Op::EqualCw ? boolean(t, f) : boolean(f, t);
        }
        return r;
    case Op::Any:
    case Op::All: {
        bool some_t = false, some_f = false, all_t = true, all_f = true;
        for (int k = 0; k < a[0].n(); ++k) {
            const bool t = may_true(a[0].c[k]), f = may_false(a[0].c[k]);
            some_t = some_t || t, some_f = some_f || f, all_t = all_t && t, all_f = all_f && f;
        }
        r.c[0] = op == Op::Any ? boolean(some_t, all_f) : boolean(all_t, some_f);
        return r;
    }
    case Op::Eq:
    case Op::Ne: {
        bool t = true, f = false;
        for (int k = 0; k < a[0].n(); ++k) {
            equal_itv(a[0].c[k], a[1].c[k], t, f);
        }
        r.c[0] = op == Op::Eq ? boolean(t, f) : boolean(f, t);
        return r;
    }
    case Op::And:
    case Op::Or:
    case Op::Xor:
        for (int k = 0; k < r.n(); ++k) {
            const Itv &x = comp(0, k), &y = comp(1, k);
            const bool xt = may_true(x), xf = may_false(x), yt = may_true(y), yf = may_false(y);
            if (op == Op::And) r.c[k] = boolean(xt && yt, xf || yf);
            if (op == Op::Or) r.c[k] = boolean(xt || yt, xf && yf);
            if (op == Op::Xor) r.c[k] = boolean((xt && yf) || (xf && yt), (xt && yt) || (xf && yf));
        }
        return r;
    case Op::Not:
        for (int k = 0; k < r.n(); ++k) r.c[k] = boolean(may_false(comp(0, k)), may_true(comp(0, k)));
        return r;
    case Op::Select: {
        if (a[0].n() > 1) { // a bvecN selector: per component
            for (int k = 0; k < r.n(); ++k) {
                const Itv c = a[0].c[k];
                r.c[k] = !may_false(c) ? a[1].c[k] : !may_true(c) ? a[2].c[k] : join(a[1].c[k], a[2].c[k]);
            }
            r.len = kInf;
            tighten(m, r);
            return r;
        }
        const Itv c = a[0].c[0];
        if (!may_false(c)) return a[1];
        if (!may_true(c)) return a[2];
        return join(a[1], a[2]);
    }
    case Op::Convert: return convert(m, result, a[0]);
    case Op::Ldexp:
        for (int k = 0; k < r.n(); ++k) r.c[k] = ldexp_itv(m, comp(0, k), comp(1, k));
        r.len = kInf;
        tighten(m, r);
        return r;
    case Op::IsNan:
        for (int k = 0; k < r.n(); ++k) r.c[k] = boolean(comp(0, k).nan, !comp(0, k).empty());
        return r;
    case Op::IsInf:
        for (int k = 0; k < r.n(); ++k) {
            const Itv& x = comp(0, k);
            r.c[k] = boolean(x.may_inf(), x.nan || (!x.empty() && !(x.lo == -kInf && x.hi == -kInf) &&
                                                    !(x.lo == kInf && x.hi == kInf)));
        }
        return r;
    case Op::Splat:
    case Op::Construct:
    case Op::Swizzle:
    case Op::Insert: {
        r = shuffle(op, imm, result, a);
        tighten(m, r);
        return r;
    }
    case Op::ExtractDyn:
    case Op::InsertDyn: {
        const int n = a[0].n();
        const Itv i = a[1].c[0];
        const int lo = sem::clamp_index(static_cast<int32_t>(std::max(i.lo, -1.0)), n);
        const int hi = sem::clamp_index(static_cast<int32_t>(std::min(i.hi, 1e9)), n);
        if (op == Op::ExtractDyn) {
            r.c[0] = Itv::none();
            for (int k = lo; k <= hi; ++k) r.c[0] = join(r.c[0], a[0].c[k]);
            return r;
        }
        r = a[0];
        for (int k = lo; k <= hi; ++k) r.c[k] = lo == hi ? a[2].c[0] : join(a[0].c[k], a[2].c[0]);
        r.len = kInf;
        r.uniform = false;
        tighten(m, r);
        return r;
    }
    default:
        if (op_is_pure(op)) {
            r = geometric(m, op, result, a, same);
            tighten(m, r);
            return r;
        }
        return top(m, result);
    }
}

} // namespace lobe::range
