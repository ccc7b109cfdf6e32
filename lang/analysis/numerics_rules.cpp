#include "lang/analysis/numerics_rules.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace lobe::numerics {

using range::AbsVal;
using range::Itv;
using range::kInf;

namespace {

const Inst* def_of(const Dataflow& d, ValueId v) {
    return v < d.def.size() ? d.def[v] : nullptr;
}

// v = c · dot(X, Y) · Y as a product tree (through mul, splat, neg and constants): X, Y and c.
bool scaled_projection(const Dataflow& d, ValueId v, ValueId& X, ValueId& Y, double& c) {
    std::vector<ValueId> factors, todo{v};
    double k = 1;
    while (!todo.empty() && factors.size() < 3) {
        const ValueId x = todo.back();
        todo.pop_back();
        const Inst* i = def_of(d, x);
        if (i && i->op == Op::Mul) {
            todo.push_back(i->args[0]), todo.push_back(i->args[1]);
        } else if (i && (i->op == Op::Splat || i->op == Op::Neg)) {
            if (i->op == Op::Neg) k = -k;
            todo.push_back(i->args[0]);
        } else if (i && i->op == Op::Const && i->konst.is_splat_of(i->konst.v[0])) {
            k *= i->konst.v[0];
        } else {
            factors.push_back(x);
        }
    }
    if (!todo.empty() || factors.size() != 2) return false;
    for (int j = 0; j < 2; ++j) {
        const ValueId vec = factors[j];
        const Inst* dot = def_of(d, factors[1 - j]);
        if (!is_vector(d.fn.type_of(vec)) || !dot || dot->op != Op::Dot) continue;
        if (dot->args[0] == vec || dot->args[1] == vec) {
            Y = vec;
            X = dot->args[0] == vec ? dot->args[1] : dot->args[0];
            c = k;
            return true;
        }
    }
    return false;
}

ValueId negated(const Dataflow& d, ValueId v) {
    const Inst* i = def_of(d, v);
    return i && i->op == Op::Neg ? i->args[0] : 0;
}

// An odd significand: a tie just above the value rounds up (to even), past it.
bool odd_significand(const range::Math& m, double x) {
    if (m.is_double) return std::bit_cast<uint64_t>(x) & 1;
    return std::bit_cast<uint32_t>(static_cast<float>(x)) & 1;
}

} // namespace

double mirror_bound(const range::Math& m, const Dataflow& d, const Inst& i) {
    const ValueId p = i.args[0], q = i.args[1];
    auto try_pair = [&](ValueId x, ValueId t, double want) -> double { // x + t, t = want (x·Y) Y
        ValueId X = 0, Y = 0;
        double c = 0;
        if (x && scaled_projection(d, t, X, Y, c) && X == x && c == want)
            return range::mirror_len(m, d.val[X].len, d.val[Y].len);
        return kInf;
    };
    if (i.op == Op::Sub) return std::min(try_pair(p, q, 2), try_pair(q, p, 2)); // X - 2(X·Y)Y, 2(X·Y)Y - X
    return std::min({try_pair(negated(d, p), q, 2), try_pair(negated(d, q), p, 2), try_pair(p, q, -2),
                     try_pair(q, p, -2)});
}

// With 0 <= P <= Q: fl(Q - P) is within half an ulp of Q of the difference, so fl(P + fl(Q - P)) is Q
// rounded from less than half an ulp above, which is Q (or, on a tie, Q's even neighbour above); and
// fl(fl(Q - P) * T) <= fl(Q - P) for T in [0, 1], so by monotone rounding P <= result <= that bound.
void lerp_bound(const range::Math& m, const Dataflow& d, const Inst& i, AbsVal& r) {
    for (int side = 0; side < 2; ++side) {
        const ValueId P = i.args[side];
        const Inst* mul = def_of(d, i.args[1 - side]);
        if (!mul || mul->op != Op::Mul) continue;
        for (int j = 0; j < 2; ++j) {
            const Inst* sub = def_of(d, mul->args[j]);
            if (!sub || sub->op != Op::Sub || sub->args[1] != P) continue;
            const AbsVal &p = d.val[P], &q = d.val[sub->args[0]], &t = d.val[mul->args[1 - j]];
            for (int k = 0; k < r.n(); ++k) {
                const Itv pk = p.c[k], qk = q.c[q.n() > 1 ? k : 0], tk = t.c[t.n() > 1 ? k : 0];
                if (pk.nan || qk.nan || tk.nan || pk.empty() || qk.empty() || tk.empty()) continue;
                if (pk.lo < 0 || qk.lo < pk.hi || tk.lo < 0 || tk.hi > 1 || qk.hi == kInf) continue;
                const double hi = qk.is_point() && !odd_significand(m, qk.hi) ? qk.hi : m.next_up(qk.hi);
                r.c[k] = range::meet(r.c[k], Itv::of(pk.lo, hi));
            }
            return;
        }
    }
}

} // namespace lobe::numerics
