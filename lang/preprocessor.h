// The GLSL preprocessor (GLSL ES 3.0 / GLSL 4.50 semantics): a token stage between the lexer and
// the parser. Directives (#define, #undef, #if/#ifdef/#ifndef/#elif/#else/#endif, #line, #error,
// #pragma, #extension, #version) are read from the lexer's Directive tokens; macros are expanded
// on tokens, each top-level expansion spelled in a file of its own whose ExpansionOrigin makes
// diagnostics point at the use (lang/source.h). docs/language.md "Preprocessor".
#pragma once
#include "lang/lexer.h"

namespace lobe {

// Untrusted input (docs/limits.md): the tokens macro expansion may produce in one file (`#define a
// b b` chains double at each level), and how deeply expansions may nest (a macro's body or
// arguments using macros, which the expander follows on its own stack or by recursion).
inline constexpr long long kMaxMacroTokens = 1 << 20;
inline constexpr int kMaxMacroDepth = 200;

// The closed lists of the preprocessor: its directives (what may follow a line's `#`) and the macros
// every file starts with. (The fuzz targets' dictionaries are made from these too, tests/fuzz.)
inline constexpr std::string_view kDirectives[] = {"if",    "ifdef",   "ifndef",   "elif",  "else",
                                                   "endif", "version", "define",   "undef", "line",
                                                   "error", "pragma",  "extension"};
inline constexpr std::string_view kPredefinedMacros[] = {"__LINE__", "__FILE__", "__VERSION__"};

// The file's tokens, preprocessed, ending with Eof; line comments as the lexer kept them.
LexResult preprocess(SourceManager& sm, uint32_t file, Diagnostics& diags);

} // namespace lobe
