// zero: removes terms whose factor is a constant zero, where that is exact. It first proves facts
// about values (an interval, whether NaN or -0 can occur, whether a vector's length is at most 1)
// from the ops' lobe semantics and from what the renderer guarantees about its inputs (below);
// then rewrites:
//   x * 0 -> 0        when x is finite and >= +0 (so the product is +0 exactly)
//   x + 0 -> x        when x cannot be -0 (-0 + 0 = +0; every other x, NaN and inf included, stays)
//   max(x, 0) -> x    when x >= 0 (also -0: lobe's max(-0, 0) is -0) and x is not NaN
// Inside `if (x > c)` with c >= 0 the facts about x are refined. Facts about inputs (docs/ir.md):
// N, Ng, V, T, B and light.L are unit or zero vectors; light.color, ambient and environment are
// finite and >= 0; light.distance is >= 0; P and uv are finite. Parameters and variables are unknown.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "lang/passes/passes.h"

namespace lobe {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxF = std::numeric_limits<float>::max();
constexpr double kSlack = 1e-5; // float rounding of the bounds below

struct Fact {
    double lo = -kInf, hi = kInf; // every component (may be +-inf)
    bool nan = true;              // may be NaN
    bool negzero = true;          // may be -0
    bool unit = false;            // vectors: length <= 1 (+ rounding)
    bool finite() const { return !nan && lo > -kMaxF && hi < kMaxF; }
    static Fact top() { return {}; }
    static Fact range(double lo, double hi, bool negzero = true) { return {lo, hi, false, negzero, false}; }
};

Fact unit_vec() {
    return {-1 - kSlack, 1 + kSlack, false, true, true};
}

// Widens bounds that left the float range to infinity.
Fact clampf(Fact f) {
    if (f.lo < -kMaxF) f.lo = -kInf;
    if (f.hi > kMaxF) f.hi = kInf;
    return f;
}

Fact add(const Fact& a, const Fact& b) {
    Fact r;
    r.lo = a.lo + b.lo - kSlack * std::fabs(a.lo + b.lo);
    r.hi = a.hi + b.hi + kSlack * std::fabs(a.hi + b.hi);
    if (std::isnan(r.lo)) r.lo = -kInf;
    if (std::isnan(r.hi)) r.hi = kInf;
    r.nan = a.nan || b.nan || ((a.lo == -kInf || b.lo == -kInf) && (a.hi == kInf || b.hi == kInf));
    r.negzero = a.negzero && b.negzero;
    return clampf(r);
}

Fact mul(const Fact& a, const Fact& b) {
    double c[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
    Fact r;
    r.lo = kInf, r.hi = -kInf;
    for (double v : c) {
        if (std::isnan(v)) v = 0; // 0 * inf: covered by the nan flag below
        r.lo = std::min(r.lo, v), r.hi = std::max(r.hi, v);
    }
    r.lo -= kSlack * std::fabs(r.lo), r.hi += kSlack * std::fabs(r.hi);
    bool a0 = a.lo <= 0 && a.hi >= 0, b0 = b.lo <= 0 && b.hi >= 0;
    bool ainf = a.lo == -kInf || a.hi == kInf, binf = b.lo == -kInf || b.hi == kInf;
    r.nan = a.nan || b.nan || (a0 && binf) || (b0 && ainf);
    r.negzero = a.negzero || b.negzero || (a0 && b.lo < 0) || (b0 && a.lo < 0);
    return clampf(r);
}

Fact join(const Fact& a, const Fact& b) {
    return {std::min(a.lo, b.lo), std::max(a.hi, b.hi), a.nan || b.nan, a.negzero || b.negzero,
            a.unit && b.unit};
}

struct Analysis {
    Function& f;
    std::vector<Fact> facts;
    bool changed = false;
    std::vector<ValueId> replace;

    Fact of(ValueId v) const { return facts[v]; }

    Fact transfer(const Inst& i) {
        auto A = [&](size_t k) { return of(i.args[k]); };
        switch (i.op) {
        case Op::Const: {
            Fact r{kInf, -kInf, false, false, false};
            double len2 = 0;
            for (int k = 0; k < width(i.type); ++k) {
                double v = i.konst.v[k];
                if (std::isnan(v))
                    r.nan = true;
                else
                    r.lo = std::min(r.lo, v), r.hi = std::max(r.hi, v);
                if (v == 0 && std::signbit(v)) r.negzero = true;
                len2 += v * v;
            }
            if (r.lo > r.hi) r.lo = -kInf, r.hi = kInf;
            r.unit = is_vector(i.type) && len2 <= 1.0 + kSlack; // a normalized constant may round above 1
            return r;
        }
        case Op::Global:
            switch (static_cast<GlobalId>(i.imm)) {
            case GlobalId::N:
            case GlobalId::Ng:
            case GlobalId::V:
            case GlobalId::T:
            case GlobalId::B: return unit_vec();
            case GlobalId::Ambient:
            case GlobalId::Environment: return Fact::range(0, kMaxF);
            default: return Fact::range(-kMaxF, kMaxF);
            }
        case Op::LightField:
            if (i.imm == static_cast<int>(LightFieldId::L)) return unit_vec();
            if (i.imm == static_cast<int>(LightFieldId::Color)) return Fact::range(0, kMaxF);
            return Fact::range(0, kInf);
        case Op::Add: return add(A(0), A(1));
        case Op::Sub: {
            Fact b = A(1);
            Fact nb{-b.hi, -b.lo, b.nan, b.lo <= 0 && b.hi >= 0, b.unit};
            Fact r = add(A(0), nb);
            r.negzero = A(0).negzero && (b.lo <= 0 && b.hi >= 0); // -0 - (+0) = -0
            return r;
        }
        case Op::Neg: {
            Fact a = A(0);
            return {-a.hi, -a.lo, a.nan, a.lo <= 0 && a.hi >= 0, a.unit};
        }
        case Op::Mul: return mul(A(0), A(1));
        case Op::Div: {
            // lobe's division never gives NaN or inf; bounds only when the divisor keeps away from 0
            Fact a = A(0), b = A(1);
            if (b.lo > 0 && a.finite()) {
                double c[4] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
                Fact r{*std::min_element(c, c + 4), *std::max_element(c, c + 4), false, true, false};
                if (!std::isfinite(r.lo)) r.lo = -kMaxF;
                if (!std::isfinite(r.hi)) r.hi = kMaxF;
                r.lo = std::min(r.lo, 0.0) - kSlack * std::fabs(r.lo),
                r.hi = std::max(r.hi, 0.0) + kSlack * std::fabs(r.hi);
                r.negzero = a.negzero || (a.lo < 0);
                return r;
            }
            return Fact::range(-kMaxF, kMaxF);
        }
        case Op::Max:
        case Op::Min: {
            Fact a = A(0), b = A(1);
            bool mx = i.op == Op::Max;
            Fact r{mx ? std::max(a.lo, b.lo) : std::min(a.lo, b.lo),
                   mx ? std::max(a.hi, b.hi) : std::min(a.hi, b.hi), a.nan && b.nan, a.negzero || b.negzero,
                   false};
            if (a.nan || b.nan) r = join(r, join(a, b)), r.nan = a.nan && b.nan; // a NaN yields the other
            return r;
        }
        case Op::Clamp: { // clamp(x, lo, hi) = min(max(x, lo), hi) is never NaN unless lo or hi is
            Fact lo = A(1), hi = A(2);
            return {std::min(lo.lo, hi.lo), std::max(lo.hi, hi.hi), lo.nan || hi.nan, true, false};
        }
        case Op::Dot: {
            Fact a = A(0), b = A(1);
            if (a.unit && b.unit && !a.nan && !b.nan) return Fact::range(-1 - kSlack, 1 + kSlack);
            Fact p = mul(a, b);
            int n = width(f.type_of(i.args[0]));
            Fact s = p;
            for (int k = 1; k < n; ++k) s = add(s, p);
            return s;
        }
        case Op::Length:
        case Op::Distance: {
            bool u = i.op == Op::Length && A(0).unit;
            return Fact::range(0, u ? 1 + kSlack : kInf, false);
        }
        case Op::Normalize: return unit_vec(); // 0 for zero, NaN or overflowing inputs
        case Op::Reflect: {
            Fact a = A(0), b = A(1);
            if (a.unit && b.unit) return unit_vec();
            return Fact::top();
        }
        case Op::Pow: {
            Fact x = A(0), y = A(1);
            if (x.lo >= 0 && !x.nan && !y.nan && y.lo > 0 && x.hi < kInf && y.hi < kInf) {
                double hi = x.hi <= 1 ? 1 : std::pow(x.hi, y.hi);
                return clampf({0, hi * (1 + kSlack), false, false, false});
            }
            return Fact::top();
        }
        case Op::Sqrt: {
            Fact x = A(0);
            return {0, x.hi < 0 ? 0 : std::sqrt(std::max(x.hi, 0.0)) * (1 + kSlack), x.nan, false, false};
        }
        case Op::Smoothstep: return Fact::range(0, 1);
        case Op::Splat: {
            Fact r = A(0);
            r.unit = false;
            return r;
        }
        case Op::Swizzle: return A(0); // a sub-vector of a vector of length <= 1 has length <= 1
        case Op::Construct: {
            Fact r = A(0);
            for (size_t k = 1; k < i.args.size(); ++k) r = join(r, A(k));
            r.unit = false;
            return r;
        }
        case Op::Select: return join(A(1), A(2));
        case Op::Convert:
            if (i.type == Type::Float) return Fact::range(-2147483648.0, 2147483648.0, false);
            return Fact::top();
        default: return Fact::top();
        }
    }

    bool is_zero(ValueId v) const {
        const Fact& x = facts[v];
        return !x.nan && !x.negzero && x.lo == 0 && x.hi == 0;
    }

    void region(Region& r, std::vector<std::pair<ValueId, Fact>> refine) {
        for (auto& [v, fact] : refine) facts[v] = fact;
        std::vector<Inst> out;
        out.reserve(r.insts.size());
        for (Inst& in : r.insts) {
            for (ValueId& a : in.args)
                while (a < replace.size() && replace[a]) a = replace[a];
            if (in.op == Op::If) {
                std::vector<std::pair<ValueId, Fact>> then_refine;
                // if (x > c) / if (x >= c) with c >= 0 (c > 0 for >=): x is positive there
                if (const Inst* cmp = def_of(in.args[0]); cmp && (cmp->op == Op::Gt || cmp->op == Op::Ge)) {
                    const Fact& c = facts[cmp->args[1]];
                    if (c.lo == c.hi && !c.nan && (c.lo > 0 || (cmp->op == Op::Gt && c.lo >= 0))) {
                        Fact x = facts[cmp->args[0]];
                        x.lo = std::max(x.lo, c.lo);
                        x.nan = false;
                        x.negzero = false;
                        then_refine.push_back({cmp->args[0], x});
                    }
                }
                std::vector<Fact> saved = facts;
                region(in.regions[0], then_refine);
                facts = saved;
                region(in.regions[1], {});
                facts = saved;
                out.push_back(std::move(in));
                continue;
            }
            for (auto& sub : in.regions) {
                std::vector<Fact> saved = facts;
                region(sub, {});
                facts = saved;
            }
            if (in.result) {
                // the rewrites
                if (in.op == Op::Mul && is_float_based(in.type)) {
                    for (int k = 0; k < 2; ++k) {
                        const Fact& x = facts[in.args[1 - k]];
                        if (is_zero(in.args[k]) && x.finite() && x.lo >= 0 && !x.negzero) {
                            to_zero(in);
                            break;
                        }
                    }
                } else if (in.op == Op::Add && is_float_based(in.type)) {
                    for (int k = 0; k < 2; ++k)
                        if (is_zero(in.args[k]) && !facts[in.args[1 - k]].negzero) {
                            forward(in, in.args[1 - k]);
                            break;
                        }
                } else if (in.op == Op::Max && is_zero(in.args[1]) && facts[in.args[0]].lo >= 0 &&
                           !facts[in.args[0]].nan) {
                    forward(in, in.args[0]);
                }
                if (in.op == Op::Const || replace.size() <= in.result || !replace[in.result])
                    facts[in.result] = transfer(in);
                defs[in.result] = {in.op, in.args};
                if (replace.size() > in.result && replace[in.result]) continue; // forwarded: drop it
            }
            out.push_back(std::move(in));
        }
        r.insts = std::move(out);
    }

    struct Def {
        Op op;
        std::vector<ValueId> args;
    };
    std::map<ValueId, Def> defs;
    std::vector<Inst> scratch;
    const Inst* def_of(ValueId v) {
        auto it = defs.find(v);
        if (it == defs.end()) return nullptr;
        scratch.assign(1, Inst{});
        scratch[0].op = it->second.op;
        scratch[0].args = it->second.args;
        return &scratch[0];
    }

    void to_zero(Inst& in) {
        in.op = Op::Const;
        in.args.clear();
        in.konst = Constant::zero(in.type);
        changed = true;
    }
    void forward(Inst& in, ValueId to) {
        replace.resize(f.values.size(), 0);
        replace[in.result] = to;
        changed = true;
    }
};

} // namespace

bool remove_zero_terms(Module& m) {
    bool changed = false;
    for (Function& f : m.functions) {
        Analysis a{f, std::vector<Fact>(f.values.size()), false, {}, {}, {}};
        a.region(f.body, {});
        if (!a.replace.empty()) replace_uses(f, a.replace);
        changed = changed || a.changed;
    }
    return changed;
}

} // namespace lobe
