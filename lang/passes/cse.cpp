// cse: a pure instruction equal to one that dominates it (same op, type, immediate, constant
// and operands; operands sorted for commutative ops) is replaced by the earlier value.
// Scopes follow the region tree, so a value is reused only where it is visible.
#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <tuple>

#include "lang/passes/passes.h"

namespace lobe {
namespace {

using Key = std::tuple<Op, Type, int32_t, std::array<uint64_t, 4>, std::vector<ValueId>>;

Key key_of(const Inst& i) {
    std::array<uint64_t, 4> bits{};
    if (i.op == Op::Const)
        for (int k = 0; k < 4; ++k) std::memcpy(&bits[k], &i.konst.v[k], sizeof(double));
    std::vector<ValueId> args = i.args;
    if (op_info(i.op).flags & COMM) std::sort(args.begin(), args.end());
    return {i.op, i.type, i.imm, bits, args};
}

struct Cse {
    std::vector<std::map<Key, ValueId>> scopes;
    std::vector<ValueId> replace;
    Function& f;
    bool changed = false;

    ValueId resolved(ValueId v) const {
        while (v < replace.size() && replace[v]) v = replace[v];
        return v;
    }

    void region(Region& r) {
        scopes.emplace_back();
        std::vector<Inst> out;
        out.reserve(r.insts.size());
        for (Inst& in : r.insts) {
            for (ValueId& a : in.args) a = resolved(a);
            for (auto& sub : in.regions) region(sub);
            if (op_is_pure(in.op) && in.result) {
                Key k = key_of(in);
                ValueId found = 0;
                for (auto s = scopes.rbegin(); s != scopes.rend() && !found; ++s)
                    if (auto it = s->find(k); it != s->end()) found = it->second;
                if (found) {
                    replace.resize(f.values.size(), 0);
                    replace[in.result] = found;
                    changed = true;
                    continue;
                }
                scopes.back().emplace(std::move(k), in.result);
            }
            out.push_back(std::move(in));
        }
        r.insts = std::move(out);
        scopes.pop_back();
    }
};

} // namespace

bool eliminate_common_subexpressions(Module& m) {
    bool changed = false;
    for (Function& f : m.functions) {
        Cse c{{}, {}, f};
        c.region(f.body);
        if (c.changed) replace_uses(f, c.replace);
        changed = changed || c.changed;
    }
    return changed;
}

} // namespace lobe
