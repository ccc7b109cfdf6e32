// Lowering: an analyzed material (and every function it reaches) -> one IR module.
// Early returns are removed here (a return flag and a result variable), so every IR function
// ends in its only `ret`, and inlining is a splice.
#pragma once
#include "lang/ast.h"
#include "lang/ir/ir.h"

namespace lobe {

// literals: the policy whose precision float literals and builtin constants keep (Exact and Fast:
// float, as GLSL; Double: the source's double value). `const` declarations are sema's float values.
Module lower_material(const MaterialDecl& m, MathPolicy literals = MathPolicy::Exact);

} // namespace lobe
