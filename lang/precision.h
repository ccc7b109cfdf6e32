// GLSL precision qualifiers, accepted and ignored (docs/language.md): lobe computes in float
// everywhere, and the GLSL emitter writes its own precision header for essl300.
#pragma once
#include <vector>

#include "lang/lexer.h"

namespace lobe {

// Removes `highp`, `mediump` and `lowp` before a type (declarations, parameters, return types) and
// whole `precision QUALIFIER TYPE;` statements, so the parser never sees them.
void drop_precision_qualifiers(std::vector<Token>& toks, const SourceManager& sm);

} // namespace lobe
