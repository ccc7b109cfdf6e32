#include "lang/analysis/numerics.h"

#include <algorithm>
#include <unordered_map>

#include "lang/analysis/numerics_rules.h"

namespace lobe {

using range::AbsVal;
using range::Itv;
using range::kInf;

AbsVal param_value(const range::Math& math, const IrParam& p, const std::optional<Itv>& over) {
    AbsVal v = range::top(math, p.type);
    for (int k = 0; k < v.n(); ++k) {
        if (over)
            v.c[k] = *over;
        else if (p.lo && p.hi)
            v.c[k] = Itv::of(p.lo->v[0], p.hi->v[0]);
        else if (is_float_based(p.type))
            v.c[k] = Itv::of(-kInf, kInf); // a scene value beyond the largest float reads as ±inf
    }
    range::tighten(math, v);
    return v;
}

namespace {

// Which shading direction a value is, for the relational facts (recognized by value identity).
enum class Dir : uint8_t { None, N, V, L };

struct Val {
    AbsVal a;
    Origins o;
};

struct State {
    std::vector<Val> vars;
    bool live = true;
};

bool same_state(const State& a, const State& b) {
    if (a.live != b.live) return false;
    if (!a.live) return true;
    for (size_t k = 0; k < a.vars.size(); ++k)
        if (!(a.vars[k].a == b.vars[k].a)) return false;
    return true;
}

Origins join(const Origins& a, const Origins& b) {
    return {a.inf ? a.inf : b.inf, a.nan ? a.nan : b.nan, a.neg ? a.neg : b.neg};
}

State join(const State& a, const State& b) {
    if (!a.live) return b;
    if (!b.live) return a;
    State r = a;
    for (size_t k = 0; k < r.vars.size(); ++k)
        r.vars[k] = {range::join(a.vars[k].a, b.vars[k].a), join(a.vars[k].o, b.vars[k].o)};
    return r;
}

// Loop widening: a bound that still moves goes to infinity (ints: to the int range).
State widen(const State& old, const State& next) {
    if (!old.live) return next;
    State r = next;
    for (size_t k = 0; k < r.vars.size(); ++k) {
        AbsVal& v = r.vars[k].a;
        const AbsVal& o = old.vars[k].a;
        if (o.bottom()) continue;
        const bool is_int = v.type == Type::Int;
        for (int c = 0; c < v.n(); ++c) {
            if (v.c[c].lo < o.c[c].lo) v.c[c].lo = is_int ? INT32_MIN : -kInf;
            if (v.c[c].hi > o.c[c].hi) v.c[c].hi = is_int ? INT32_MAX : kInf;
        }
        if (v.len > o.len) v.len = kInf;
    }
    return r;
}

bool may_true(const Itv& b) {
    return !b.empty() && b.hi >= 1;
}
bool may_false(const Itv& b) {
    return !b.empty() && b.lo <= 0;
}

class Analyzer {
  public:
    Analyzer(const Module& m, const NumericsAssumptions& as)
        : m_(m), f_(m.functions[m.entry]), math_(m.math), as_(as) {}

    NumericsResult run() {
        NumericsResult res;
        const size_t nv = f_.values.size();
        vals_.assign(nv, {});
        orig_.assign(nv, {});
        seen_.assign(nv, {});
        def_.assign(nv, nullptr);
        dir_.assign(nv, Dir::None);
        for (size_t v = 0; v < nv; ++v) seen_[v] = range::bottom(f_.values[v]);
        if (m_.form == MaterialForm::Brdf) { // brdf(L, V, N): unit vectors; V and N are the globals
            const Dir roles[] = {Dir::L, Dir::V, Dir::N};
            for (size_t k = 0; k < f_.arg_count() && k < 3; ++k) {
                vals_[k + 1] = unit();
                seen_[k + 1] = vals_[k + 1];
                dir_[k + 1] = roles[k];
            }
        }
        bool has_calls = false;
        for_each_inst(f_.body, [&](const Inst& i) {
            if (i.result) def_[i.result] = &i;
            has_calls = has_calls || i.op == Op::Call;
        });
        if (has_calls) return res;
        State st;
        for (const Var& v : f_.vars) st.vars.push_back({range::of_constant(Constant::zero(v.type)), {}});
        ret_ = {range::bottom(f_.ret), {}};
        region(f_.body, st);
        res.analysed = true;
        res.output = ret_.a;
        res.output_origins = ret_.o;
        res.values = std::move(seen_);
        res.unranged_params.assign(unranged_.begin(), unranged_.end());
        return res;
    }

  private:
    struct LoopCtx { // the states that leave a loop's body through break and continue
        State brk{{}, false}, cont{{}, false};
    };
    struct Undo {
        ValueId v;
        AbsVal old;
    };

    AbsVal unit() const {
        const double b = math_.round_up(1 + 8 * math_.u);
        AbsVal v = range::splat_of(Type::Vec3, Itv::of(-b, b));
        v.len = 1 + 8 * math_.u;
        return v;
    }

    AbsVal global_value(int id) const {
        switch (static_cast<GlobalId>(id)) {
        case GlobalId::N:
        case GlobalId::Ng:
        case GlobalId::V:
        case GlobalId::T:
        case GlobalId::B: return unit();
        case GlobalId::Ambient:
        case GlobalId::Environment: return range::splat_of(Type::Vec3, Itv::of(0, as_.light_max));
        case GlobalId::UV: return range::splat_of(Type::Vec2, Itv::of(-math_.max, math_.max));
        case GlobalId::P: {
            AbsVal p = range::splat_of(Type::Vec3, Itv::of(-math_.max, math_.max));
            if (as_.position)
                for (int k = 0; k < 3; ++k) p.c[k] = (*as_.position)[k];
            range::tighten(math_, p);
            return p;
        }
        }
        return range::top(math_, Type::Vec3);
    }

    void define(const Inst& i, const AbsVal& a, const Origins& o) {
        vals_[i.result] = a;
        orig_[i.result] = o;
        seen_[i.result] = range::join(seen_[i.result], a);
    }

    // The origin of each hazard of a result: an operand that has it passes its origin on, else the
    // hazard starts here.
    Origins origins_of(const Inst& i, const AbsVal& r) const {
        Origins o;
        if (!is_float_based(r.type)) return o;
        auto from = [&](bool (AbsVal::*has)() const, const Inst* Origins::*field) -> const Inst* {
            for (ValueId a : i.args)
                if ((vals_[a].*has)() && orig_[a].*field) return orig_[a].*field;
            return &i;
        };
        if (r.may_inf()) o.inf = from(&AbsVal::may_inf, &Origins::inf);
        if (r.may_nan()) o.nan = from(&AbsVal::may_nan, &Origins::nan);
        if (r.may_neg()) o.neg = from(&AbsVal::may_neg, &Origins::neg);
        return o;
    }

    void region(const Region& r, State& st) {
        const size_t mark = undo_.size();
        for (const Inst& i : r.insts) {
            if (!st.live) break;
            step(i, st);
        }
        restore(mark);
    }

    void restore(size_t mark) {
        while (undo_.size() > mark) {
            vals_[undo_.back().v] = undo_.back().old;
            undo_.pop_back();
        }
    }

    void step(const Inst& i, State& st) {
        switch (i.op) {
        case Op::Const: define(i, range::of_constant(i.konst), {}); return;
        case Op::Param: {
            const IrParam& p = m_.params[i.imm];
            const auto& over =
                static_cast<size_t>(i.imm) < as_.params.size() ? as_.params[i.imm] : std::nullopt;
            if (!over && !(p.lo && p.hi) && p.type != Type::Bool) unranged_.push_back(i.imm);
            AbsVal a = param_value(math_, p, over);
            Origins o;
            if (a.may_neg()) o.neg = &i;
            if (a.may_inf()) o.inf = &i;
            define(i, a, o);
            return;
        }
        case Op::Global: define(i, global_value(i.imm), {}); return;
        case Op::LightField:
            if (i.imm == static_cast<int>(LightFieldId::L)) define(i, unit(), {});
            if (i.imm == static_cast<int>(LightFieldId::Color))
                define(i, range::splat_of(Type::Vec3, Itv::of(0, as_.light_max)), {});
            if (i.imm == static_cast<int>(LightFieldId::Distance)) {
                Origins o;
                o.inf = &i; // +inf for a directional light
                define(i, range::splat_of(Type::Float, Itv::of(0, kInf)), o);
            }
            return;
        case Op::Load: define(i, st.vars[i.imm].a, st.vars[i.imm].o); return;
        case Op::Store: st.vars[i.imm] = {vals_[i.args[0]], orig_[i.args[0]]}; return;
        case Op::Call: define(i, range::top(math_, i.type), {}); return;
        case Op::If: if_(i, st); return;
        case Op::Loop: loop(i, st); return;
        case Op::ForeachLight: {
            const State before = st;
            loops_.push_back({});
            region(i.regions[0], st);
            const LoopCtx ctx = loops_.back();
            loops_.pop_back();
            st = join(join(before, st), join(ctx.brk, ctx.cont)); // no light, or one abstract light
            return;
        }
        case Op::Break:
        case Op::Continue:
            if (!loops_.empty()) {
                State& to = i.op == Op::Break ? loops_.back().brk : loops_.back().cont;
                to = join(to, st);
            }
            st.live = false;
            return;
        case Op::Ret:
            if (!i.args.empty())
                ret_ = {range::join(ret_.a, vals_[i.args[0]]), join(ret_.o, orig_[i.args[0]])};
            st.live = false;
            return;
        default: pure(i); return;
        }
    }

    // The abstract result of pure op `i` on `args`: the op's transfer function, then the relational
    // facts that hold for these very operands.
    AbsVal compute(const Inst& i, const std::vector<AbsVal>& args) const {
        const bool same = i.args.size() == 2 && i.args[0] == i.args[1];
        AbsVal r = range::apply_op(math_, i.op, i.imm, i.type, args, same);
        if (same && i.op == Op::Sub) // x - x: 0, or NaN where x may be infinite or NaN
            for (int k = 0; k < r.n(); ++k)
                r.c[k] = args[0].c[k].empty() ? args[0].c[k]
                                              : Itv::of(0, 0, args[0].c[k].nan || args[0].c[k].may_inf());
        if (i.op == Op::Dot) r.c[0] = range::meet(r.c[0], dot_fact(i));
        const numerics::Dataflow flow{f_, def_, vals_};
        if ((i.op == Op::Add || i.op == Op::Sub) && is_vector(i.type)) {
            if (double l = numerics::mirror_bound(math_, flow, i); l < r.len) {
                r.len = l;
                range::tighten(math_, r);
            }
        }
        if (i.op == Op::Add) numerics::lerp_bound(math_, flow, i, r);
        return r;
    }

    void pure(const Inst& i) {
        std::vector<AbsVal> args;
        for (ValueId a : i.args) args.push_back(vals_[a]);
        AbsVal r = compute(i, args);
        if (i.op == Op::Select && may_true(args[0].c[0]) && may_false(args[0].c[0]))
            r = range::join(under(i.args[0], true, i.args[1]), under(i.args[0], false, i.args[2]));
        define(i, r, origins_of(i, r));
    }

    // The value of `v` where `cond` is `truth`: the pure ops that compute it evaluated again from the
    // values the condition narrows (a select's operands are computed whatever the condition is).
    AbsVal under(ValueId cond, bool truth, ValueId v) {
        const size_t mark = undo_.size();
        AbsVal out = range::bottom(f_.type_of(v));
        if (refine(cond, truth)) {
            std::unordered_map<ValueId, AbsVal> memo;
            int budget = 64;
            out = recompute(v, memo, budget);
        }
        restore(mark);
        return out;
    }

    AbsVal recompute(ValueId v, std::unordered_map<ValueId, AbsVal>& memo, int& budget) {
        const Inst* d = def_[v];
        if (!d || !op_is_pure(d->op) || d->op == Op::Const || d->op == Op::Param || d->op == Op::Global ||
            d->op == Op::LightField || budget <= 0)
            return vals_[v];
        if (auto it = memo.find(v); it != memo.end()) return it->second;
        --budget;
        std::vector<AbsVal> args;
        for (ValueId a : d->args) args.push_back(recompute(a, memo, budget));
        // compute() reads operands' facts through vals_: narrowed here for the duration
        std::vector<Undo> saved;
        for (size_t k = 0; k < d->args.size(); ++k)
            saved.push_back({d->args[k], vals_[d->args[k]]}), vals_[d->args[k]] = args[k];
        AbsVal r = range::meet(compute(*d, args), vals_[v]);
        for (auto it = saved.rbegin(); it != saved.rend(); ++it) vals_[it->v] = it->old;
        return memo[v] = r;
    }

    // ---- relational facts, by value identity ----

    Dir dir_of(ValueId v) const {
        if (dir_[v] != Dir::None) return dir_[v];
        const Inst* d = def_[v];
        if (d && d->op == Op::Global && d->imm == static_cast<int>(GlobalId::N)) return Dir::N;
        if (d && d->op == Op::Global && d->imm == static_cast<int>(GlobalId::V)) return Dir::V;
        return Dir::None;
    }

    Itv dot_fact(const Inst& i) const {
        const Dir a = dir_of(i.args[0]), b = dir_of(i.args[1]);
        auto is = [&](Dir x, Dir y) { return (a == x && b == y) || (a == y && b == x); };
        const Itv any = Itv::of(-kInf, kInf, true);
        if (is(Dir::N, Dir::V) && as_.n_dot_v) return Itv::of(0, kInf);
        if (is(Dir::N, Dir::L)) {
            if (as_.n_dot_l == NumericsAssumptions::NdotL::NonNegative) return Itv::of(0, kInf);
            if (as_.n_dot_l == NumericsAssumptions::NdotL::Negative) return Itv::of(-kInf, -math_.min_pos);
        }
        return any;
    }

    // ---- conditions ----

    bool narrow(ValueId v, const Itv& c) {
        AbsVal& x = vals_[v];
        if (x.n() != 1) return true;
        undo_.push_back({v, x});
        x.c[0] = range::meet(x.c[0], c);
        if (x.c[0].bottom()) return false;
        const Inst* d = def_[v]; // a component of a vector: narrow it there too
        if (d && d->op == Op::Swizzle && swizzle_count(d->imm) == 1 && vals_[d->args[0]].n() > 1) {
            AbsVal& vec = vals_[d->args[0]];
            undo_.push_back({d->args[0], vec});
            const int k = swizzle_comp(d->imm, 0);
            vec.c[k] = range::meet(vec.c[k], x.c[0]);
        }
        return true;
    }

    // a < b (strict) or a <= b holds
    bool holds(ValueId a, ValueId b, bool strict) {
        const Itv x = vals_[a].c[0], y = vals_[b].c[0];
        const bool is_int = vals_[a].type == Type::Int;
        auto below = [&](double v) { return !strict ? v : is_int ? v - 1 : math_.next_down(v); };
        auto above = [&](double v) { return !strict ? v : is_int ? v + 1 : math_.next_up(v); };
        return narrow(a, Itv::of(-kInf, below(y.hi))) && narrow(b, Itv::of(above(x.lo), kInf));
    }
    // !(a < b) or !(a <= b): a >= b (a > b), or an operand is NaN
    bool fails(ValueId a, ValueId b, bool strict) {
        const Itv x = vals_[a].c[0], y = vals_[b].c[0];
        const bool is_int = vals_[a].type == Type::Int;
        auto above = [&](double v) { return strict ? v : is_int ? v + 1 : math_.next_up(v); };
        auto below = [&](double v) { return strict ? v : is_int ? v - 1 : math_.next_down(v); };
        bool ok = true;
        if (!y.nan) ok = ok && narrow(a, Itv::of(above(y.lo), kInf, true));
        if (!x.nan) ok = ok && narrow(b, Itv::of(-kInf, below(x.hi), true));
        return ok;
    }

    // Narrows the values `cond` tests, given that it is `truth`; false when that cannot be.
    bool refine(ValueId cond, bool truth) {
        const Itv c = vals_[cond].c[0];
        if (truth ? !may_true(c) : !may_false(c)) return false;
        const Inst* d = def_[cond];
        if (!d) return true;
        switch (d->op) {
        case Op::Not: return refine(d->args[0], !truth);
        case Op::And: return !truth || (refine(d->args[0], true) && refine(d->args[1], true));
        case Op::Or: return truth || (refine(d->args[0], false) && refine(d->args[1], false));
        case Op::Lt:
        case Op::Le:
        case Op::Gt:
        case Op::Ge: {
            const bool swap = d->op == Op::Gt || d->op == Op::Ge, strict = d->op == Op::Lt || d->op == Op::Gt;
            const ValueId a = d->args[swap ? 1 : 0], b = d->args[swap ? 0 : 1];
            return truth ? holds(a, b, strict) : fails(a, b, strict);
        }
        default: return true;
        }
    }

    void if_(const Inst& i, State& st) {
        const ValueId cond = i.args[0];
        State s[2] = {st, st};
        for (int k = 0; k < 2; ++k) {
            const size_t mark = undo_.size();
            if (refine(cond, k == 0))
                region(i.regions[k], s[k]);
            else
                s[k].live = false;
            restore(mark);
        }
        st = join(s[0], s[1]);
        // a branch that ends in break / continue / ret: the rest of this region runs after the other
        if (st.live && (!s[0].live || !s[1].live)) refine(cond, s[1].live ? false : true);
    }

    State trip(const Inst& loop, State cur, State& exits) {
        loops_.push_back({});
        region(loop.regions[0], cur);
        State latch = join(cur, loops_.back().cont);
        exits = join(exits, loops_.back().brk);
        loops_.back() = {};
        region(loop.regions[1], latch);
        exits = join(exits, loops_.back().brk);
        loops_.pop_back();
        return latch;
    }

    void loop(const Inst& i, State& st) {
        State exits;
        exits.live = false;
        if (i.imm <= as_.unroll_limit) { // trip by trip: the body completes at most imm times
            State cur = st;
            for (int t = 0; t <= i.imm && cur.live; ++t) {
                State next = trip(i, cur, exits);
                if (t == i.imm || same_state(next, cur)) break;
                cur = std::move(next);
            }
        } else { // to a fixed point, widening after a few rounds, then two narrowing rounds
            State head = st;
            for (int k = 0;; ++k) {
                State next = join(st, trip(i, head, exits));
                if (same_state(next, head)) break;
                head = k < 4 ? next : widen(head, next);
            }
            for (int k = 0; k < 2; ++k) head = join(st, trip(i, head, exits));
        }
        st = exits;
    }

    const Module& m_;
    const Function& f_;
    range::Math math_;
    const NumericsAssumptions& as_;
    std::vector<AbsVal> vals_;
    std::vector<Origins> orig_;
    std::vector<AbsVal> seen_;
    std::vector<const Inst*> def_;
    std::vector<Dir> dir_;
    std::vector<Undo> undo_;
    std::vector<LoopCtx> loops_;
    std::vector<int> unranged_;
    Val ret_;
};

} // namespace

NumericsResult analyze_numerics(const Module& m, const NumericsAssumptions& a) {
    if (m.entry < 0 || static_cast<size_t>(m.entry) >= m.functions.size()) return {};
    NumericsResult r = Analyzer(m, a).run();
    std::sort(r.unranged_params.begin(), r.unranged_params.end());
    r.unranged_params.erase(std::unique(r.unranged_params.begin(), r.unranged_params.end()),
                            r.unranged_params.end());
    return r;
}

} // namespace lobe
