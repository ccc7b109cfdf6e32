#include "lang/ir/verify.h"
#include "lang/passes/passes.h"

namespace lobe {

const std::vector<PassInfo>& pass_registry() {
    static const std::vector<PassInfo> passes = {
        {"inline", "inline every call into the entry function (no recursion exists)", inline_calls},
        {"promote", "forward stored values to loads; remove variables nobody reads", promote_variables},
        {"fold", "evaluate ops on constants through the shared semantics; exact identities only",
         fold_constants},
        {"cse", "replace a pure op by an equal one that dominates it", eliminate_common_subexpressions},
        {"dce", "remove unused pure values, dead variables and empty control flow", eliminate_dead_code},
        {"zero", "drop terms with a constant zero factor where value facts prove it exact",
         remove_zero_terms},
        {"fixpoint", "repeat promote, fold, cse, dce until nothing changes", nullptr},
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

static std::string run_one(Module& m, const PassInfo& p, bool verify, std::vector<PassTrace>* trace) {
    bool changed = p.run(m);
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
                       std::vector<PassTrace>* trace) {
    for (const auto& n : names) {
        const PassInfo* p = find_pass(n);
        if (!p) return "unknown pass '" + n + "'";
        if (p->run) {
            if (auto e = run_one(m, *p, verify, trace); !e.empty()) return e;
            continue;
        }
        // fixpoint: bounded, since every pass only shrinks or simplifies the IR
        for (int round = 0; round < 16; ++round) {
            bool any = false;
            for (const char* sub : {"promote", "fold", "cse", "dce"}) {
                std::vector<PassTrace> local;
                if (auto e = run_one(m, *find_pass(sub), verify, &local); !e.empty()) return e;
                any = any || local.back().changed;
                if (trace) trace->push_back(local.back());
            }
            if (!any) break;
        }
    }
    return {};
}

} // namespace lobe
