// fold: evaluates pure ops whose operands are all constants through ir/eval_op.h (the same code
// the reference evaluator runs), applies identities that are exact for every input (NaN, ±0
// and ±inf included), and replaces an `if` on a constant by the branch it takes.
// Rules (docs/ir.md):
//   x * 1 -> x, 1 * x -> x           exact for all floats and ints
//   x + (-0.0) -> x, x - 0.0 -> x    exact (x + 0.0 is NOT: -0 + 0 = +0)
//   int: x + 0, x - 0 -> x; x * 0 -> 0
//   neg(neg x) -> x, not(not x) -> x
//   select(true, a, b) -> a, select(false, a, b) -> b, select(c, a, a) -> a
//   and/or with a constant operand; x && x -> x, x || x -> x
//   swizzle: identity -> x; of a swizzle -> one swizzle; of a splat -> the scalar or a splat;
//            one component of a construct -> that scalar
// Not applied (wrong for some inputs): x * 0 -> 0 (NaN, inf), x / 1 -> x (lobe's x/1 is 0 for
// x = inf), x + 0 -> x (-0), x - x -> 0 (NaN, inf).
#include <optional>

#include "lang/ir/eval_op.h"
#include "lang/passes/passes.h"

namespace lobe {
namespace {

struct Def { // what defined a value (a copy: instructions move while regions are rebuilt)
    Op op;
    int32_t imm;
    std::vector<ValueId> args;
};

struct Folder {
    Function& f;
    std::vector<std::optional<Def>> def;
    std::vector<std::optional<Constant>> konst;
    std::vector<ValueId> replace;
    MathPolicy math = MathPolicy::Exact; // the module's arithmetic: folding = executing in it
    bool changed = false;

    ValueId resolved(ValueId v) const {
        while (v < replace.size() && replace[v]) v = replace[v];
        return v;
    }
    const Constant* c(ValueId v) const { return v < konst.size() && konst[v] ? &*konst[v] : nullptr; }
    bool is(ValueId v, double x) const { return c(v) && c(v)->is_splat_of(x); }
    void to(Inst& in, ValueId v) {
        replace.resize(f.values.size(), 0);
        replace[in.result] = v;
        changed = true;
    }
    void make_const(Inst& in, const Constant& k) {
        in.op = Op::Const;
        in.args.clear();
        in.imm = 0;
        in.konst = k;
        konst[in.result] = k;
        changed = true;
    }

    // Returns false if `in` should be dropped from its region (replaced by another value).
    bool simplify(Inst& in) {
        const auto& a = in.args;
        bool all_const = !a.empty();
        for (ValueId v : a) all_const = all_const && c(v);
        if (op_is_pure(in.op) && in.op != Op::Const && all_const) {
            std::vector<Constant> args;
            for (ValueId v : a) args.push_back(*c(v));
            make_const(in, eval_pure_op(in.op, in.imm, in.type, args, math));
            return true;
        }
        const bool is_int = is_int_based(in.type);
        switch (in.op) {
        case Op::Mul:
            if (is(a[1], 1)) return to(in, a[0]), false;
            if (is(a[0], 1)) return to(in, a[1]), false;
            if (is_int && (is(a[0], 0) || is(a[1], 0))) return make_const(in, Constant::zero(in.type)), true;
            break;
        case Op::Add:
            if (is(a[1], is_int ? 0.0 : -0.0)) return to(in, a[0]), false;
            if (is(a[0], is_int ? 0.0 : -0.0)) return to(in, a[1]), false;
            break;
        case Op::Sub:
            if (is(a[1], 0.0)) return to(in, a[0]), false;
            break;
        case Op::Neg:
        case Op::Not:
            if (const auto& d = def[a[0]]; d && d->op == in.op) return to(in, d->args[0]), false;
            break;
        case Op::Select:
            // a constant bool selector (a bvecN one chooses per component: the folder above, when constant)
            if (c(a[0]) && f.type_of(a[0]) == Type::Bool)
                return to(in, c(a[0])->v[0] != 0 ? a[1] : a[2]), false;
            if (a[1] == a[2]) return to(in, a[1]), false;
            break;
        case Op::And:
        case Op::Or:
            if (a[0] == a[1]) return to(in, a[0]), false; // x && x, x || x
            if (in.type != Type::Bool) break;
            for (int k = 0; k < 2; ++k)
                if (const Constant* x = c(a[k])) {
                    bool v = x->v[0] != 0;
                    if (v == (in.op == Op::And)) return to(in, a[1 - k]), false; // and(x, true), or(x, false)
                    return make_const(in, Constant::b(v)), true;                 // and(x, false), or(x, true)
                }
            break;
        case Op::Swizzle: return swizzle(in);
        default: break;
        }
        return true;
    }

    bool swizzle(Inst& in) {
        ValueId src = in.args[0];
        int n = swizzle_count(in.imm);
        bool identity = n == width(f.type_of(src));
        for (int k = 0; identity && k < n; ++k) identity = swizzle_comp(in.imm, k) == k;
        if (identity) return to(in, src), false;
        if (!def[src]) return true;
        const Def d_copy = *def[src];
        const Def* d = &d_copy;
        if (d->op == Op::Swizzle) {
            int comps[4];
            for (int k = 0; k < n; ++k) comps[k] = swizzle_comp(d->imm, swizzle_comp(in.imm, k));
            in.args[0] = d->args[0];
            in.imm = make_swizzle(comps, n);
            changed = true;
            return swizzle(in);
        }
        if (d->op == Op::Splat) {
            if (n == 1) return to(in, d->args[0]), false;
            in.op = Op::Splat;
            in.args[0] = d->args[0];
            in.imm = 0;
            changed = true;
            return true;
        }
        if (d->op == Op::Construct && n == 1) {
            int want = swizzle_comp(in.imm, 0), at = 0;
            for (ValueId part : d->args) {
                int w = width(f.type_of(part));
                if (want >= at && want < at + w) {
                    if (w == 1) return to(in, part), false;
                    in.args[0] = part;
                    int comp = want - at;
                    in.imm = make_swizzle(&comp, 1);
                    changed = true;
                    return true;
                }
                at += w;
            }
        }
        return true;
    }

    void region(Region& r) {
        std::vector<Inst> out;
        out.reserve(r.insts.size());
        for (size_t idx = 0; idx < r.insts.size(); ++idx) {
            Inst in = std::move(r.insts[idx]);
            for (ValueId& a : in.args) a = resolved(a);
            if (in.op == Op::If && c(in.args[0])) {
                // splice the taken branch; anything after a terminator in it is unreachable
                Region taken = std::move(in.regions[c(in.args[0])->v[0] != 0 ? 0 : 1]);
                changed = true;
                region(taken);
                bool ends = !taken.insts.empty() && (op_info(taken.insts.back().op).flags & TERM);
                for (auto& t : taken.insts) out.push_back(std::move(t));
                if (ends) break;
                continue;
            }
            for (auto& sub : in.regions) region(sub);
            if (in.op == Op::Const) konst[in.result] = in.konst;
            bool keep = simplify(in);
            if (!keep) continue;
            if (in.result) def[in.result] = Def{in.op, in.imm, in.args};
            out.push_back(std::move(in));
        }
        r.insts = std::move(out);
    }
};

} // namespace

bool fold_constants(Module& m) {
    bool changed = false;
    for (Function& f : m.functions) {
        Folder fo{f,
                  std::vector<std::optional<Def>>(f.values.size()),
                  std::vector<std::optional<Constant>>(f.values.size()),
                  {},
                  m.math};
        fo.region(f.body);
        if (!fo.replace.empty()) replace_uses(f, fo.replace);
        changed = changed || fo.changed;
    }
    return changed;
}

} // namespace lobe
