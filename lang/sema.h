// Semantic analysis: resolves names and overloads, inserts implicit conversions, checks types,
// control flow (missing return, bounded loops, light loops) and materials. Annotates the AST
// in place; lowering reads only annotated ASTs of programs without errors.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "lang/ast.h"

namespace lobe {

// The most AST nodes a material's entry may grow to once the inline pass has copied every callee
// into it (sema checks it before any pass runs; docs/limits.md).
inline constexpr unsigned long long kMaxInlinedNodes = 1ull << 20;
// The most loop iterations per shading point, each loop instance's trips plus its exit test, nested
// loops multiplied, a light loop counting as 16 (the GL back end's). llvmpipe silently stops a
// shader's loops beyond about 65535; sema checks the material's own code, the pipeline checks it
// again with the environment integral (lang/pipeline.h), so both back ends accept the same.
inline constexpr long long kMaxLoopIterations = 65536;

// Everything visible to a compilation: the stdlib units and the user's units.
struct AnalyzedProgram {
    std::vector<Unit> units;
    // filled by sema
    std::map<std::string, MaterialDecl*, std::less<>> materials; // user materials hide stdlib ones
};

void analyze(AnalyzedProgram& prog, const SourceManager& sm, Diagnostics& diags);

// Shared with lowering: the IR op of a binary / unary source operator.
Op binary_op(Tok t);

} // namespace lobe
