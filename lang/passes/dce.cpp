// dce: removes pure instructions (and loads) whose results nobody uses, variables nobody loads
// (with their stores), and control flow left empty: an `if` with two empty branches, a light
// loop with an empty body, a loop whose body only tests its own exit condition and whose latch
// only updates variables read nowhere else.
#include <functional>

#include "lang/passes/passes.h"

namespace lobe {
namespace {

bool removable(const Inst& i) {
    return (op_is_pure(i.op) || i.op == Op::Load) && i.result != 0;
}

// Removes dead instructions bottom-up; returns true if anything went.
bool sweep(Region& r, std::vector<uint32_t>& uses) {
    bool changed = false;
    for (size_t k = r.insts.size(); k-- > 0;) {
        Inst& in = r.insts[k];
        for (auto& sub : in.regions) changed = sweep(sub, uses) || changed;
        bool dead = removable(in) && uses[in.result] == 0;
        bool empty_control =
            (in.op == Op::If && in.regions[0].insts.empty() && in.regions[1].insts.empty()) ||
            (in.op == Op::ForeachLight && in.regions[0].insts.empty()) ||
            (in.op == Op::Loop && in.regions[0].insts.empty() && in.regions[1].insts.empty());
        if (dead || empty_control) {
            for (ValueId a : in.args) --uses[a];
            r.insts.erase(r.insts.begin() + static_cast<long>(k));
            changed = true;
        }
    }
    return changed;
}

// A loop whose body is just `if (exit) { break }` over pure values and whose latch only stores
// to variables that are read only inside the loop's own condition/latch computes nothing.
bool loop_is_inert(const Inst& loop, const Function& f) {
    if (loop.op != Op::Loop) return false;
    std::vector<int> stored;
    bool effect = false;
    for (const Region& r : loop.regions)
        for_each_inst(r, [&](const Inst& i) {
            if (i.op == Op::Store)
                stored.push_back(i.imm);
            else if (!(op_is_pure(i.op) || i.op == Op::Load || i.op == Op::If || i.op == Op::Break ||
                       i.op == Op::Continue))
                effect = true;
        });
    if (effect) return false;
    // the stored variables must not be read outside the loop
    int outside_reads = 0;
    std::function<void(const Region&)> scan = [&](const Region& r) {
        for (const Inst& i : r.insts) {
            if (&i == &loop) continue;
            if (i.op == Op::Load)
                for (int v : stored) outside_reads += i.imm == v;
            for (const auto& sub : i.regions) scan(sub);
        }
    };
    scan(f.body);
    return outside_reads == 0;
}

bool remove_inert_loops(Region& r, const Function& f) {
    bool changed = false;
    for (size_t k = r.insts.size(); k-- > 0;) {
        if (loop_is_inert(r.insts[k], f)) {
            r.insts.erase(r.insts.begin() + static_cast<long>(k));
            changed = true;
            continue;
        }
        for (auto& sub : r.insts[k].regions) changed = remove_inert_loops(sub, f) || changed;
    }
    return changed;
}

} // namespace

bool eliminate_dead_code(Module& m) {
    bool changed = false;
    for (Function& f : m.functions) {
        for (;;) {
            auto uses = count_uses(f);
            bool round = sweep(f.body, uses);
            round = remove_inert_loops(f.body, f) || round;
            round = remove_dead_variables(f) || round;
            if (!round) break;
            changed = true;
        }
    }
    return changed;
}

} // namespace lobe
