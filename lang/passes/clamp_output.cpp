#include "lang/passes/clamp_output.h"

#include "lang/ir/builder.h"

namespace lobe {
namespace {

// Inserts the clamp before every `ret` of `r` (and of the regions nested in it).
void clamp_returns(Function& f, Region& r) {
    for (size_t k = 0; k < r.insts.size(); ++k) {
        for (Region& sub : r.insts[k].regions) clamp_returns(f, sub);
        if (r.insts[k].op != Op::Ret || r.insts[k].args.empty()) continue;
        const ValueId v = r.insts[k].args[0];
        const Type t = f.type_of(v);
        if (!is_float_based(t)) continue;
        const Span loc = r.insts[k].loc;
        Region pre;
        Builder b(f, pre);
        const ValueId zero = b.f(0.0);
        std::vector<ValueId> parts;
        for (int c = 0; c < width(t); ++c) {
            ValueId x = v;
            if (t != Type::Float) {
                const int comp[1] = {c};
                x = b.swizzle(v, make_swizzle(comp, 1));
            }
            const ValueId neg = b.op(Op::Lt, {x, zero});
            parts.push_back(b.op(Op::Select, {neg, zero, x}));
        }
        const ValueId out = t == Type::Float ? parts[0] : b.construct(t, parts);
        for (Inst& i : pre.insts) i.loc = loc;
        r.insts[k].args[0] = out;
        r.insts.insert(r.insts.begin() + static_cast<long>(k), pre.insts.begin(), pre.insts.end());
        k += pre.insts.size();
    }
}

} // namespace

void clamp_negative_output(Module& m) {
    Function& f = m.functions[m.entry];
    clamp_returns(f, f.body);
}

} // namespace lobe
