#include "lang/lexer.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <string>
#include <unordered_map>

namespace lobe {

std::string_view tok_spelling(Tok t) {
    static constexpr std::array spellings = {
#define TOKEN(name, spelling) std::string_view(spelling),
#define KEYWORD(name, spelling) std::string_view(spelling),
#include "lang/tokens.def"
    };
    return spellings[static_cast<size_t>(t)];
}

bool is_type_keyword(Tok t) {
    switch (t) {
    case Tok::KwVoid:
    case Tok::KwBool:
    case Tok::KwInt:
    case Tok::KwFloat:
    case Tok::KwVec2:
    case Tok::KwVec3:
    case Tok::KwVec4:
    case Tok::KwColor:
    case Tok::KwMat2:
    case Tok::KwMat3:
    case Tok::KwMat4:
    case Tok::KwBvec2:
    case Tok::KwBvec3:
    case Tok::KwBvec4:
    case Tok::KwIvec2:
    case Tok::KwIvec3:
    case Tok::KwIvec4: return true;
    default: return false;
    }
}

static const std::unordered_map<std::string_view, Tok>& keywords() {
    static const std::unordered_map<std::string_view, Tok> map = {
#define KEYWORD(name, spelling) {spelling, Tok::name},
#include "lang/tokens.def"
    };
    return map;
}

Tok keyword_or_ident(std::string_view word) {
    auto it = keywords().find(word);
    return it == keywords().end() ? Tok::Ident : it->second;
}

namespace {
struct Lexer {
    const std::string& src;
    uint32_t file;
    Diagnostics& diags;
    LexResult out;
    uint32_t i = 0;
    uint32_t n = static_cast<uint32_t>(src.size()); // lex [i, n)
    bool line_start = true;                         // only white space and comments so far on this line

    char peek(uint32_t k = 0) const { return i + k < n ? src[i + k] : '\0'; }
    void push(Tok t, uint32_t b) {
        out.tokens.push_back({t, {file, b, i}});
        line_start = false;
    }

    // The length of a `\` and the line break after it (\n, \r\n or \r), or 0.
    uint32_t continuation() const {
        if (peek() != '\\') return 0;
        if (peek(1) == '\r' && peek(2) == '\n') return 3;
        return peek(1) == '\n' || peek(1) == '\r' ? 2 : 0;
    }

    void skip_space_and_comments() {
        for (;;) {
            char c = peek();
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
                if (c == '\n' || c == '\r') line_start = true;
                ++i;
            } else if (uint32_t k = continuation()) { // GLSL ES 3.0: `\` before a line break joins the lines
                i += k;
            } else if (c == '/' && peek(1) == '/') {
                uint32_t b = i;
                i += 2;
                while (i < n && src[i] != '\n' && src[i] != '\r') ++i; // CR-only files too
                // trimmed in place: a span of the file, no copy (the stdlib has hundreds of comments)
                uint32_t s = b + 2, e = i;
                while (s < e && (src[s] == ' ' || src[s] == '\t' || src[s] == '/')) ++s;
                while (e > s && (src[e - 1] == ' ' || src[e - 1] == '\t' || src[e - 1] == '\r')) --e;
                out.comments.push_back({b, {file, s, e}});
            } else if (c == '/' && peek(1) == '*') {
                uint32_t b = i;
                i += 2;
                while (i < n && !(src[i] == '*' && peek(1) == '/')) {
                    if (src[i] == '\n' || src[i] == '\r') line_start = true;
                    ++i;
                }
                if (i >= n) {
                    diags.error({file, b, b + 2}, "unterminated block comment");
                    return;
                }
                i += 2;
            } else {
                return;
            }
        }
    }

    void number() {
        uint32_t b = i;
        bool is_float = false;
        if (peek() == '0' && (peek(1) == 'x' || peek(1) == 'X')) {
            i += 2;
            while (std::isxdigit(static_cast<unsigned char>(peek()))) ++i;
            if (i == b + 2) diags.error({file, b, i}, "hexadecimal literal has no digits");
        } else {
            while (std::isdigit(static_cast<unsigned char>(peek()))) ++i;
            if (peek() == '.') {
                is_float = true;
                ++i;
                while (std::isdigit(static_cast<unsigned char>(peek()))) ++i;
            }
            if (peek() == 'e' || peek() == 'E') {
                uint32_t save = i;
                ++i;
                if (peek() == '+' || peek() == '-') ++i;
                if (!std::isdigit(static_cast<unsigned char>(peek()))) {
                    i = save + 1;
                    diags.error({file, b, i}, "exponent has no digits");
                } else {
                    while (std::isdigit(static_cast<unsigned char>(peek()))) ++i;
                }
                is_float = true;
            }
            if (peek() == 'f' || peek() == 'F') {
                is_float = true;
                ++i;
            }
        }
        if (std::isalnum(static_cast<unsigned char>(peek())) || peek() == '_') {
            uint32_t s = i;
            while (std::isalnum(static_cast<unsigned char>(peek())) || peek() == '_') ++i;
            diags.error({file, s, i}, "invalid suffix '" + src.substr(s, i - s) + "' on numeric literal");
        }
        push(is_float ? Tok::FloatLit : Tok::IntLit, b);
    }

    void string_lit() {
        uint32_t b = i++;
        while (i < n && src[i] != '"' && src[i] != '\n' && src[i] != '\r') {
            if (src[i] == '\\' && i + 1 < n) ++i;
            ++i;
        }
        if (peek() != '"') {
            diags.error({file, b, i}, "unterminated string literal");
            push(Tok::Error, b);
            return;
        }
        ++i;
        push(Tok::StringLit, b);
    }

    bool punct() {
        struct P {
            const char* s;
            Tok t;
        };
        static constexpr P table[] = {
            {"&&", Tok::AmpAmp},     {"||", Tok::PipePipe},
            {"^^", Tok::CaretCaret}, {"==", Tok::EqEq},
            {"!=", Tok::BangEq},     {"<=", Tok::LessEq},
            {">=", Tok::GreaterEq},  {"+=", Tok::PlusEq},
            {"-=", Tok::MinusEq},    {"*=", Tok::StarEq},
            {"/=", Tok::SlashEq},    {"%=", Tok::PercentEq},
            {"++", Tok::PlusPlus},   {"--", Tok::MinusMinus},
            {"<<", Tok::LessLess},   {">>", Tok::GreaterGreater},
            {"(", Tok::LParen},      {")", Tok::RParen},
            {"{", Tok::LBrace},      {"}", Tok::RBrace},
            {"[", Tok::LBracket},    {"]", Tok::RBracket},
            {",", Tok::Comma},       {";", Tok::Semi},
            {".", Tok::Dot},         {"?", Tok::Question},
            {":", Tok::Colon},       {"+", Tok::Plus},
            {"-", Tok::Minus},       {"*", Tok::Star},
            {"/", Tok::Slash},       {"%", Tok::Percent},
            {"!", Tok::Bang},        {"=", Tok::Eq},
            {"<", Tok::Less},        {">", Tok::Greater},
            {"##", Tok::HashHash},   {"#", Tok::Hash},
            {"&", Tok::Amp},         {"|", Tok::Pipe},
            {"^", Tok::Caret},       {"~", Tok::Tilde},
        };
        for (const auto& p : table) {
            if (p.s[0] != src[i]) continue; // most entries differ in the first character
            std::string_view s(p.s);
            if (std::string_view(src).substr(i, std::min<size_t>(s.size(), n - i)) == s) {
                uint32_t b = i;
                i += static_cast<uint32_t>(s.size());
                push(p.t, b);
                return true;
            }
        }
        return false;
    }

    void run() {
        for (;;) {
            skip_space_and_comments();
            if (i >= n) break;
            char c = peek();
            uint32_t b = i;
            if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
                while (std::isalnum(static_cast<unsigned char>(peek())) || peek() == '_') ++i;
                push(keyword_or_ident(std::string_view(src).substr(b, i - b)), b);
            } else if (std::isdigit(static_cast<unsigned char>(c)) ||
                       (c == '.' && std::isdigit(static_cast<unsigned char>(peek(1))))) {
                number();
            } else if (c == '"') {
                string_lit();
            } else if (c == '#' && line_start) {
                // the whole line, up to a line comment (kept for param docs) or a line break; a
                // `\` line continuation and a block comment carry it over to the next line
                while (i < n && src[i] != '\n' && src[i] != '\r' && !(src[i] == '/' && peek(1) == '/')) {
                    if (src[i] == '/' && peek(1) == '*') {
                        i += 2;
                        while (i < n && !(src[i] == '*' && peek(1) == '/')) ++i;
                        i = std::min(i + 2, n);
                    } else if (uint32_t k = continuation()) {
                        i += k;
                    } else {
                        ++i;
                    }
                }
                push(Tok::Directive, b);
            } else if (!punct()) {
                ++i;
                unsigned char u = static_cast<unsigned char>(c);
                std::string what;
                if (u >= 0xc2 && u <= 0xf4) { // a UTF-8 sequence (`N·L`, `π`) is one character
                    while (i < n && (static_cast<unsigned char>(src[i]) & 0xc0) == 0x80 && i - b < 4) ++i;
                    what =
                        "'" + src.substr(b, i - b) + "' (lobe source is ASCII outside comments and strings)";
                } else if (std::isprint(u)) {
                    what = std::string("'") + c + "'";
                } else {
                    char hex[8];
                    std::snprintf(hex, sizeof hex, "0x%02x", u);
                    what = std::string("byte ") + hex;
                }
                diags.error({file, b, i}, "unexpected character " + what);
                push(Tok::Error, b); // the parser stops the statement here without a second error
            }
        }
        out.tokens.push_back({Tok::Eof, {file, i, i}});
    }
};
} // namespace

LexResult lex(const SourceManager& sm, uint32_t file, Diagnostics& diags) {
    Lexer lx{sm.file(file).text, file, diags, {}};
    lx.run();
    return std::move(lx.out);
}

LexResult lex_range(const SourceManager& sm, uint32_t file, uint32_t begin, uint32_t end,
                    Diagnostics& diags) {
    Lexer lx{sm.file(file).text, file, diags, {}};
    lx.i = begin;
    lx.n = end;
    lx.line_start = false;
    lx.run();
    return std::move(lx.out);
}

} // namespace lobe
