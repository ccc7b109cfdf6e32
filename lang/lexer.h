// Lexer: source text -> tokens with byte ranges. Line comments are kept aside (param doc strings
// may come from a trailing `// ...` comment).
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "lang/diagnostics.h"

namespace lobe {

enum class Tok : uint8_t {
#define TOKEN(name, spelling) name,
#define KEYWORD(name, spelling) name,
#include "lang/tokens.def"
};

std::string_view tok_spelling(Tok t);
bool is_type_keyword(Tok t);

struct Token {
    Tok kind = Tok::Eof;
    Span span;
};

struct LineComment {
    uint32_t offset; // of the `//`
    Span text;       // trimmed, without the slashes (empty for a blank comment)
};

struct LexResult {
    std::vector<Token> tokens; // always ends with Eof
    std::vector<LineComment> comments;
};

// A '#' that begins a line (after white space and comments) makes one Directive token spanning the
// rest of that line (the preprocessor reads it, lang/preprocessor.h); elsewhere '#' and '##' are
// ordinary tokens (only a macro body gives them a meaning).
LexResult lex(const SourceManager& sm, uint32_t file, Diagnostics& diags);
// The tokens of the bytes [begin, end) of a file (a directive's text), ending with Eof at `end`.
LexResult lex_range(const SourceManager& sm, uint32_t file, uint32_t begin, uint32_t end, Diagnostics& diags);
// The keyword spelled `word`, or Tok::Ident.
Tok keyword_or_ident(std::string_view word);

} // namespace lobe
