// promote: forwards the value of a store to later loads of the same variable while the store
// is known to reach them (structured code: a store in a nested region is forgotten after the
// region; a store anywhere in a loop is forgotten at its head), then drops variables nobody loads.
#include <functional>
#include <map>
#include <set>

#include "lang/passes/passes.h"

namespace lobe {
namespace {

void collect_stores(const Region& r, std::set<int>& out) {
    for_each_inst(r, [&](const Inst& i) {
        if (i.op == Op::Store) out.insert(i.imm);
    });
}

struct Promoter {
    Function& f;
    std::vector<ValueId> replace;
    bool changed = false;

    ValueId resolved(ValueId v) const {
        while (v < replace.size() && replace[v]) v = replace[v];
        return v;
    }

    void region(Region& r, std::map<int, ValueId> known) { walk(r, known); }

    void walk(Region& r, std::map<int, ValueId>& known) {
        std::vector<Inst> out;
        out.reserve(r.insts.size());
        for (Inst& in : r.insts) {
            for (ValueId& a : in.args) a = resolved(a);
            if (in.op == Op::Load) {
                auto it = known.find(in.imm);
                if (it != known.end()) {
                    replace.resize(f.values.size(), 0);
                    replace[in.result] = it->second;
                    changed = true;
                    continue;
                }
            } else if (in.op == Op::Store) {
                known[in.imm] = in.args[0];
            } else if (in.op == Op::If) {
                region(in.regions[0], known);
                region(in.regions[1], known);
                std::set<int> killed;
                collect_stores(in.regions[0], killed);
                collect_stores(in.regions[1], killed);
                for (int v : killed) known.erase(v);
            } else if (!in.regions.empty()) { // loops: a store anywhere may reach the head again
                std::set<int> killed;
                for (auto& sub : in.regions) collect_stores(sub, killed);
                for (int v : killed) known.erase(v);
                for (auto& sub : in.regions) region(sub, known);
            }
            out.push_back(std::move(in));
        }
        r.insts = std::move(out);
    }
};

} // namespace

// Removes variables that are never loaded (with their stores) and renumbers the rest.
bool remove_dead_variables(Function& f) {
    std::vector<bool> loaded(f.vars.size(), false);
    for_each_inst(f.body, [&](const Inst& i) {
        if (i.op == Op::Load) loaded[i.imm] = true;
    });
    std::vector<int> renum(f.vars.size(), -1);
    std::vector<Var> kept;
    for (size_t k = 0; k < f.vars.size(); ++k)
        if (loaded[k]) {
            renum[k] = static_cast<int>(kept.size());
            kept.push_back(f.vars[k]);
        }
    if (kept.size() == f.vars.size()) return false;
    std::function<void(Region&)> strip = [&](Region& r) {
        std::vector<Inst> out;
        for (Inst& in : r.insts) {
            if (in.op == Op::Store && renum[in.imm] < 0) continue;
            if (in.op == Op::Load || in.op == Op::Store) in.imm = renum[in.imm];
            for (auto& sub : in.regions) strip(sub);
            out.push_back(std::move(in));
        }
        r.insts = std::move(out);
    };
    strip(f.body);
    f.vars = std::move(kept);
    return true;
}

bool promote_variables(Module& m) {
    bool changed = false;
    for (Function& f : m.functions) {
        Promoter p{f, {}};
        p.region(f.body, {});
        if (p.changed) replace_uses(f, p.replace);
        changed = changed || p.changed;
        changed = remove_dead_variables(f) || changed;
    }
    return changed;
}

} // namespace lobe
