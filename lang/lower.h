// Lowering: an analyzed material (and every function it reaches) -> one IR module.
// Early returns are removed here (a return flag and a result variable), so every IR function
// ends in its only `ret`, and inlining is a splice.
#pragma once
#include "lang/ast.h"
#include "lang/ir/ir.h"

namespace lobe {

Module lower_material(const MaterialDecl& m);

} // namespace lobe
