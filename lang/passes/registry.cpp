#include "lang/ir/verify.h"
#include "lang/passes/passes.h"
#include "lang/passes/specialize.h"

namespace lobe {

const std::vector<PassInfo>& pass_registry() {
    static const std::vector<PassInfo> passes = {
        {"inline", "inline every call into the entry function (no recursion exists)",
         [](Module& m, const PassContext&) { return inline_calls(m); }},
        {"promote", "forward stored values to loads; remove variables nobody reads",
         [](Module& m, const PassContext&) { return promote_variables(m); }},
        {"fold", "evaluate ops on constants through the shared semantics; exact identities only",
         [](Module& m, const PassContext&) { return fold_constants(m); }},
        {"cse", "replace a pure op by an equal one that dominates it",
         [](Module& m, const PassContext&) { return eliminate_common_subexpressions(m); }},
        {"dce", "remove unused pure values, dead variables and empty control flow",
         [](Module& m, const PassContext&) { return eliminate_dead_code(m); }},
        {"zero", "drop terms with a constant zero factor where value facts prove it exact",
         [](Module& m, const PassContext&) { return remove_zero_terms(m); }},
        {"fixpoint", "repeat promote, fold, cse, dce until nothing changes", nullptr},
        {"specialize",
         "bind the scene's parameters, ambient and environment; unroll the light loop per light kind "
         "(needs a scene)",
         [](Module& m, const PassContext& ctx) {
             specialize(m, *ctx.scene, ctx.notes);
             return true;
         },
         true},
    };
    return passes;
}

const PassInfo* find_pass(std::string_view name) {
    for (const auto& p : pass_registry())
        if (p.name == name) return &p;
    return nullptr;
}

std::vector<std::string> optimization_pipeline(int level) {
    if (level <= 0) return {};
    if (level == 1) return {"inline", "promote", "fold", "dce"};
    return {"inline", "fixpoint"};
}

static std::string run_one(Module& m, const PassInfo& p, bool verify, std::vector<PassTrace>* trace,
                           const PassContext& ctx) {
    if (p.needs_scene && !ctx.scene) return "pass '" + std::string(p.name) + "' needs a scene";
    bool changed = p.run(m, ctx);
    if (trace) trace->push_back({std::string(p.name), changed});
    if (verify) {
        auto errs = verify_module(m);
        if (!errs.empty()) {
            std::string msg = "IR verification failed after pass '" + std::string(p.name) + "':";
            for (const auto& e : errs) msg += "\n  " + e;
            return msg;
        }
    }
    return {};
}

std::string run_passes(Module& m, const std::vector<std::string>& names, bool verify,
                       std::vector<PassTrace>* trace, const PassContext& ctx) {
    for (const auto& n : names) {
        const PassInfo* p = find_pass(n);
        if (!p) return "unknown pass '" + n + "'";
        if (p->run) {
            if (auto e = run_one(m, *p, verify, trace, ctx); !e.empty()) return e;
            continue;
        }
        // fixpoint: bounded, since every pass only shrinks or simplifies the IR
        for (int round = 0; round < 16; ++round) {
            bool any = false;
            for (const char* sub : {"promote", "fold", "cse", "dce"}) {
                std::vector<PassTrace> local;
                if (auto e = run_one(m, *find_pass(sub), verify, &local, ctx); !e.empty()) return e;
                any = any || local.back().changed;
                if (trace) trace->push_back(local.back());
            }
            if (!any) break;
        }
    }
    return {};
}

} // namespace lobe
