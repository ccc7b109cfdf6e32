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
// The most work per shading point: operations executed, each loop body's size times its trips,
// nested loops multiplied (sema counts AST nodes of the material's own code, the pipeline IR
// instructions of the prepared module with the environment integral). Within it, the loop limit
// alone allows 65536 trips of a body of any size; this bounds the product: at 2^24 a shading point
// costs the interpreter well under a second, and every legal environment integral of a stdlib
// material (32768 directions) fits. docs/limits.md.
inline constexpr long long kMaxWorkPerPoint = 1LL << 24;
// The most parameters per material: each is a uniform vector in the GLSL it compiles to, and a
// fragment shader for essl300 may count on 224 uniform vectors only, 115 of which the lighting
// uniforms take (lang/glsl/interface.cpp), plus the view's.
inline constexpr int kMaxParams = 96;
// The most elements of an array: lowering gives each its own variable, and a dynamic index reads
// through a select per element (docs/limits.md).
inline constexpr int kMaxArrayLength = 256;
// The most scalars and vectors a struct flattens into (lowering gives each a variable, an argument and
// a slot), and the most levels of structs inside structs (docs/limits.md).
inline constexpr int kMaxStructLeaves = 256;
inline constexpr int kMaxStructNesting = 16;
// The most functions in the user's files together (the stdlib's not counted).
inline constexpr int kMaxFunctions = 4096;

// Everything visible to a compilation: the stdlib units and the user's units.
struct AnalyzedProgram {
    std::vector<Unit> units;
    // filled by sema
    std::map<std::string, MaterialDecl*, std::less<>> materials; // user materials hide stdlib ones
};

void analyze(AnalyzedProgram& prog, const SourceManager& sm, Diagnostics& diags);

// Shared with lowering: the IR op of a binary / unary source operator.
Op binary_op(Tok t);
// Shared with lowering: a call that writes some of its arguments (out / inout parameters, modf, frexp),
// and the qualifiers of the parameters a checked call binds (lang/sema_out_params.cpp).
bool call_copies_out(const Expr& call);
std::vector<ParamQual> call_quals(const Expr& call);

} // namespace lobe
