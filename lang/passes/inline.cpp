// inline: splices each callee's body in place of its call (callees end in their only `ret`,
// see lang/lower.h), renumbering values and variables, until the entry function has no calls.
// Then the module holds only the entry function, and the module's global variables are its locals.
#include "lang/passes/passes.h"

namespace lobe {
namespace {

struct Inliner {
    Module& m;
    Function& caller;
    std::vector<ValueId> replace; // call result -> returned value
    bool changed = false;

    void region(Region& r) {
        std::vector<Inst> out;
        out.reserve(r.insts.size());
        for (Inst& in : r.insts) {
            if (in.op != Op::Call) {
                for (auto& sub : in.regions) region(sub);
                out.push_back(std::move(in));
                continue;
            }
            changed = true;
            const Function callee = m.functions[in.imm]; // copy: the caller may be the same vector's element
            int var_base = static_cast<int>(caller.vars.size());
            for (const Var& v : callee.vars) caller.vars.push_back(v);
            std::vector<ValueId> vmap(callee.values.size(), 0);
            for (size_t k = 0; k < callee.arg_count(); ++k) vmap[k + 1] = in.args[k];
            Region body;
            clone_region(caller, callee.body, body, vmap, var_base);
            // the callee ends in its only `ret` (lowering guarantees it): its operand is the call's value
            ValueId ret =
                !body.insts.empty() && !body.insts.back().args.empty() ? body.insts.back().args[0] : 0;
            body.insts.pop_back();
            for (auto& bi : body.insts) out.push_back(std::move(bi));
            if (in.result) {
                replace.resize(caller.values.size(), 0);
                replace[in.result] = ret;
            }
        }
        r.insts = std::move(out);
    }
};

bool has_calls(const Region& r) {
    bool any = false;
    for_each_inst(r, [&](const Inst& i) { any = any || i.op == Op::Call; });
    return any;
}

// With one function left, the module's global variables become locals of it: each entry (brdf, …)
// stored their initial values first, so a call inlined twice starts afresh both times.
bool localize_global_vars(Module& m) {
    if (m.global_vars.empty()) return false;
    Function& f = m.functions[m.entry];
    const int base = static_cast<int>(f.vars.size());
    for (const Var& v : m.global_vars) f.vars.push_back({v.name, v.type});
    for_each_inst(f.body, [&](Inst& i) {
        if (i.op == Op::LoadGlobalVar) i.op = Op::Load, i.imm += base;
        if (i.op == Op::StoreGlobalVar) i.op = Op::Store, i.imm += base;
    });
    m.global_vars.clear();
    return true;
}

} // namespace

bool inline_calls(Module& m) {
    bool changed = false;
    // no recursion exists (sema), so each round removes one level of the call tree, and sema bounds
    // the size it grows to (kMaxInlinedNodes): the loop ends after at most the call tree's depth
    while (has_calls(m.functions[m.entry].body)) {
        Inliner in{m, m.functions[m.entry], {}};
        in.region(m.functions[m.entry].body);
        replace_uses(m.functions[m.entry], in.replace);
        changed = changed || in.changed;
    }
    if (m.functions.size() > 1) {
        Function entry = std::move(m.functions[m.entry]);
        m.functions.clear();
        m.functions.push_back(std::move(entry));
        m.entry = 0;
        m.sample_fn = m.pdf_fn = -1; // only the entry is left
        changed = true;
    }
    return localize_global_vars(m) || changed;
}

} // namespace lobe
