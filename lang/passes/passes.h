// IR passes: one file each, one exported function each, listed in one registry.
// Each returns true when it changed the module. Semantics are preserved exactly (bit for bit
// under lobe's op semantics); docs/ir.md lists the rewrite rules each pass applies.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "lang/ir/ir.h"

namespace lobe {

bool inline_calls(Module& m);        // inline: every call into the entry function
bool promote_variables(Module& m);   // promote: forward stores to loads, drop dead variables
bool fold_constants(Module& m);      // fold: evaluate constant ops, exact identities, constant ifs
bool eliminate_dead_code(Module& m); // dce: unused pure values, dead variables, empty regions
bool eliminate_common_subexpressions(Module& m); // cse: reuse equal pure values in dominating scope
bool remove_zero_terms(Module& m);               // zero: x*0, x+0, max(x,0) where proven exact

// Shared by promote and dce: drops variables that are never loaded (and their stores).
bool remove_dead_variables(Function& f);

struct SceneFacts;

// What a pass may need besides the module: the scene (specialize) and a place for its notes.
struct PassContext {
    const SceneFacts* scene = nullptr;
    std::vector<std::string>* notes = nullptr;
};

struct PassInfo {
    std::string_view name;
    std::string_view description;
    bool (*run)(Module&, const PassContext&); // null: fixpoint
    bool needs_scene = false;
};

const std::vector<PassInfo>& pass_registry();
const PassInfo* find_pass(std::string_view name);
// The -O2 pipeline: inline, then promote/fold/cse/dce to a fixed point.
std::vector<std::string> optimization_pipeline(int level);

struct PassTrace {
    std::string pass;
    bool changed;
};

// Runs the named passes in order, verifying after each one when `verify` is set.
// Returns an empty string on success, else the verifier's complaint (a compiler bug).
// A pass that needs a scene (specialize) without ctx.scene is an error.
std::string run_passes(Module& m, const std::vector<std::string>& names, bool verify,
                       std::vector<PassTrace>* trace = nullptr, const PassContext& ctx = {});

} // namespace lobe
