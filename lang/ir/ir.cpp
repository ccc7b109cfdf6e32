#include "lang/ir/ir.h"

namespace lobe {

void clone_region(Function& into, const Region& src, Region& dst, std::vector<ValueId>& vmap, int var_base,
                  const CloneHook& hook) {
    for (const Inst& in : src.insts) {
        if (hook && hook(in, dst, vmap)) continue;
        Inst out;
        out.op = in.op;
        out.type = in.type;
        out.imm = in.imm;
        out.konst = in.konst;
        out.loc = in.loc;
        out.args.reserve(in.args.size());
        for (ValueId a : in.args) out.args.push_back(vmap[a]);
        if (in.op == Op::Load || in.op == Op::Store) out.imm = in.imm + var_base;
        if (in.result) {
            out.result = into.new_value(in.type);
            if (vmap.size() <= in.result) vmap.resize(in.result + 1, 0);
            vmap[in.result] = out.result;
        }
        out.regions.resize(in.regions.size());
        for (size_t r = 0; r < in.regions.size(); ++r)
            clone_region(into, in.regions[r], out.regions[r], vmap, var_base, hook);
        dst.insts.push_back(std::move(out));
    }
}

std::vector<uint32_t> count_uses(const Function& fn) {
    std::vector<uint32_t> uses(fn.values.size(), 0);
    for_each_inst(fn.body, [&](const Inst& i) {
        for (ValueId a : i.args) ++uses[a];
    });
    return uses;
}

void replace_uses(Function& fn, std::vector<ValueId>& map) {
    map.resize(fn.values.size(), 0);
    auto resolve = [&](ValueId v) {
        ValueId r = v;
        while (map[r] != 0 && map[r] != r) r = map[r];
        map[v] = r == v ? 0 : r; // path compression
        return r;
    };
    for_each_inst(fn.body, [&](Inst& i) {
        for (ValueId& a : i.args) a = resolve(a);
    });
}

} // namespace lobe
