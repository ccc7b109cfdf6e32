// Parser: tokens -> AST (Pratt table for expressions, recursive descent for the rest,
// panic-mode recovery so one run reports several errors).
#pragma once
#include "lang/ast.h"

namespace lobe {

Unit parse(const SourceManager& sm, uint32_t file, Diagnostics& diags, bool is_stdlib = false);

} // namespace lobe
