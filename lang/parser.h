// Parser: tokens -> AST (Pratt table for expressions, recursive descent for the rest,
// panic-mode recovery so one run reports several errors).
#pragma once
#include "lang/ast.h"

namespace lobe {

// The file goes through the preprocessor first (lang/preprocessor.h), which may add the texts of
// macro expansions to `sm`.
Unit parse(SourceManager& sm, uint32_t file, Diagnostics& diags, bool is_stdlib = false);

} // namespace lobe
