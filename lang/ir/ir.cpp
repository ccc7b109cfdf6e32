#include "lang/ir/ir.h"

namespace lobe {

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
        map[v] = r == v ? 0 : r;  // path compression
        return r;
    };
    for_each_inst(fn.body, [&](Inst& i) {
        for (ValueId& a : i.args) a = resolve(a);
    });
}

}  // namespace lobe
