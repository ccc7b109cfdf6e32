// The parser's class, shared by its two files: parser.cpp (declarations and statements, recursive
// descent with panic-mode recovery) and parser_expr.cpp (expressions, a Pratt parser). Internal to
// lang/; the interface is lang/parser.h.
#pragma once
#include <algorithm>
#include <map>
#include <string>
#include <string_view>

#include "lang/lexer.h"
#include "lang/parser.h"
#include "lang/precision.h"
#include "lang/preprocessor.h"

namespace lobe::parser_detail {

struct ParseError {}; // thrown to unwind to the nearest synchronization point

// The deepest nesting of blocks, statements and expressions, and the tallest expression tree
// (`a + b + ...` chains count one level per operator): far beyond real code, well within the stack.
inline constexpr int kMaxNesting = 1024;

class Parser {
  public:
    Parser(SourceManager& sm, uint32_t file, Diagnostics& diags, bool is_stdlib)
        : sm_(sm), diags_(diags), lexed_(preprocess(sm, file, diags)), toks_(lexed_.tokens) {
        drop_precision_qualifiers(toks_, sm);
        unit_.file = file;
        unit_.is_stdlib = is_stdlib;
    }

    Unit run() {
        while (!at(Tok::Eof) && !diags_.too_many()) {
            try {
                top_level();
            } catch (ParseError&) {
                sync_top_level();
            }
        }
        return std::move(unit_);
    }

  private:
    // ---- token helpers ----
    const Token& cur() const { return toks_[pos_]; }
    const Token& peek(size_t k = 1) const { return toks_[std::min(pos_ + k, toks_.size() - 1)]; }
    bool at(Tok t) const { return cur().kind == t; }
    const Token& advance() {
        const Token& t = toks_[pos_];
        if (pos_ + 1 < toks_.size()) ++pos_;
        return t;
    }
    bool accept(Tok t) {
        if (!at(t)) return false;
        advance();
        return true;
    }
    std::string_view text(const Token& t) const { return sm_.text(t.span); }
    // Location just after the previous token: where a missing ';' belongs.
    Span after_prev() const {
        Span p = pos_ > 0 ? toks_[pos_ - 1].span : cur().span;
        return {p.file, p.end, p.end + 1};
    }
    [[noreturn]] void fail(Span s, std::string msg) {
        // an invalid token was reported by the lexer: stop the construct without a second error
        if (!at(Tok::Error)) diags_.error(s, std::move(msg));
        throw ParseError{};
    }
    uint32_t line_of(Span s, uint32_t offset) const { return sm_.line_col(s.file, offset).line; }
    // A placeholder for a subexpression that failed to parse: sema reads it as already diagnosed.
    ExprPtr error_expr(Span s) {
        auto e = make_expr(ExprKind::Convert, s);
        e->type = Type::Error;
        return e;
    }
    std::string describe(const Token& t) const {
        switch (t.kind) {
        case Tok::Eof: return "end of file";
        case Tok::Ident: return "identifier '" + std::string(text(t)) + "'";
        case Tok::IntLit:
        case Tok::FloatLit: return "number '" + std::string(text(t)) + "'";
        case Tok::StringLit: return "string literal";
        default: return "'" + std::string(text(t)) + "'";
        }
    }
    const Token& expect(Tok t, std::string_view context) {
        if (at(t)) return advance();
        bool after = t == Tok::Semi || t == Tok::RParen || t == Tok::RBracket || t == Tok::Comma;
        std::string msg = "expected '" + std::string(tok_spelling(t)) + "' " + std::string(context);
        if (!after || at(Tok::Eof)) msg += ", found " + describe(cur());
        if (at(Tok::Eof)) after = true;  // point at the end of the text, not at a line past it
        if (at(Tok::Eq) && t != Tok::Eq) // `if (x = 1.0)`: an assignment where a value belongs
            fail(cur().span, "'=' assigns, and an assignment is a statement in lobe; did you mean '=='?");
        // `x = 1` <newline> `y = 2;`: the ';' was forgotten at the end of the line. Report it and go
        // on as if it were there, so the next line is not swallowed by recovery.
        if (t == Tok::Semi && pos_ > 0 && !at(Tok::Eof) && !at(Tok::Error) &&
            line_of(cur().span, cur().span.begin) > line_of(toks_[pos_ - 1].span, toks_[pos_ - 1].span.end)) {
            diags_.error(after_prev(), msg);
            return toks_[pos_ - 1];
        }
        fail(after ? after_prev() : cur().span, msg);
    }
    const Token& expect_ident(std::string_view what) {
        if (at(Tok::Ident)) return advance();
        if (cur().kind >= Tok::KwMaterial)
            fail(cur().span, "'" + std::string(text(cur())) + "' is a reserved word and cannot be used as " +
                                 std::string(what));
        fail(cur().span, "expected " + std::string(what) + ", found " + describe(cur()));
    }

    void cur_as_ident() { toks_[pos_].kind = Tok::Ident; }
    // A token that can begin an operand (where a ',' is missing between two of them).
    static bool starts_operand(Tok t) {
        return t == Tok::Ident || t == Tok::IntLit || t == Tok::FloatLit || t == Tok::KwTrue ||
               t == Tok::KwFalse || t == Tok::LParen || is_type_keyword(t);
    }

    // `vec5 v` / `flaot x`: the current identifier is used as a type name.
    void report_unknown_type() {
        std::string name(text(cur()));
        Diagnostic& d = diags_.error(cur().span, "unknown type '" + name + "'");
        std::vector<std::string> types = {"bool",  "int",  "float", "vec2", "vec3", "vec4",
                                          "color", "void", "mat2",  "mat3", "mat4"};
        for (const auto& scope : struct_scopes_)
            for (const auto& [n, decl] : scope) types.push_back(n);
        std::string best = closest_match(name, types);
        if (name.rfind("mat", 0) == 0 || name.rfind("dmat", 0) == 0)
            Diagnostics::note(d, cur().span, "lobe's matrices are mat2, mat3 and mat4 (square, float)");
        else if (name.rfind("vec", 0) == 0)
            Diagnostics::note(d, cur().span,
                              "lobe's vectors are vec2, vec3 and vec4 (and color, an alias of vec3)");
        else if (!best.empty())
            Diagnostics::note(d, cur().span, "did you mean '" + best + "'?");
        else
            Diagnostics::note(d, cur().span, "the types are bool, int, float, vec2, vec3, vec4 and color");
    }
    [[noreturn]] void fail_unknown_type() {
        report_unknown_type();
        throw ParseError{};
    }

    // ---- recovery ----
    void sync_top_level() {
        int depth = 0;
        while (!at(Tok::Eof)) {
            if (at(Tok::LBrace)) ++depth;
            if (at(Tok::RBrace)) {
                advance();
                if (--depth <= 0) return;
                continue;
            }
            if (depth == 0 && at(Tok::Semi)) {
                advance();
                return;
            }
            if (depth == 0 && (at(Tok::KwMaterial))) return;
            advance();
        }
    }
    // Skips to the end of the current statement: past ';' at this depth or before the enclosing '}'.
    void sync_statement() {
        int depth = 0;
        while (!at(Tok::Eof)) {
            if (at(Tok::LBrace))
                ++depth;
            else if (at(Tok::RBrace)) {
                if (depth == 0) return;
                if (--depth == 0) {
                    advance();
                    return;
                }
            } else if (at(Tok::Semi) && depth == 0) {
                advance();
                return;
            }
            advance();
        }
    }

    // ---- arrays (parser_expr.cpp) ----
    ExprPtr array_size(bool ctor = false);
    ExprPtr clone_size(const Expr& n);

    // ---- types ----
    // A type keyword, or a struct's name followed by a declarator's name (`S s`, `S f(`): a struct
    // name alone begins an expression (its constructor `S(...)`).
    bool at_type() const {
        return is_type_keyword(cur().kind) ||
               (at(Tok::Ident) && peek().kind == Tok::Ident && find_struct(text(cur())));
    }
    // The type; a struct's declaration is left in parsed_struct_ (null for the other types).
    Type parse_type(Span* span) {
        const Token& t = advance();
        if (span) *span = t.span;
        parsed_struct_ = t.kind == Tok::Ident ? find_struct(text(t)) : nullptr;
        if (parsed_struct_) return Type::Struct;
        return *parse_type_name(text(t));
    }
    // ---- structs (lang/parser_struct.cpp): visible from their declaration on, a material's in it ----
    StructDecl* find_struct(std::string_view name) const {
        for (auto it = struct_scopes_.rbegin(); it != struct_scopes_.rend(); ++it)
            if (auto f = it->find(name); f != it->end()) return f->second;
        return nullptr;
    }
    void struct_decl(std::vector<std::unique_ptr<StructDecl>>& out);
    void struct_fields(StructDecl& s);
    std::vector<std::map<std::string, StructDecl*, std::less<>>> struct_scopes_{1};
    const StructDecl* parsed_struct_ = nullptr;
    // `float g(` or `material`: the start of a definition, which no statement can be.
    bool at_next_definition() const {
        return at(Tok::KwMaterial) || (at_type() && peek().kind == Tok::Ident && peek(2).kind == Tok::LParen);
    }
    // `ident ident` at statement start looks like a declaration with an unknown type name.
    bool at_unknown_type_decl() const { return at(Tok::Ident) && peek().kind == Tok::Ident; }

    // ---- top level ----
    void top_level();
    // `uniform`, `in`, `out`, `varying`, `attribute` (GLSL's interface qualifiers): an error that says
    // what a material uses instead
    [[noreturn]] void fail_interface_qualifier();
    bool at_interface_qualifier() const;
    void material();
    std::unique_ptr<ParamDecl> param();
    // The `// ...` comment on the same line after `offset`, if any.
    std::string trailing_comment(uint32_t offset) const;
    std::unique_ptr<ConstDecl> const_decl();
    // `float g = 1.0;` (not followed by '('): a non-const global, one per declarator
    bool at_global_var() const {
        return at_type() && ((peek().kind == Tok::Ident &&
                              (peek(2).kind == Tok::Eq || peek(2).kind == Tok::Semi ||
                               peek(2).kind == Tok::Comma || peek(2).kind == Tok::LBracket)) ||
                             peek().kind == Tok::LBracket); // `float g[2]`, `float[2] g`
    }
    void global_vars(std::vector<std::unique_ptr<ConstDecl>>& out);
    std::unique_ptr<FuncDecl> function(MaterialDecl* m);

    // ---- statements ----
    StmtPtr make(StmtKind k, Span s);
    StmtPtr block();
    StmtPtr statement();
    StmtPtr var_decl();
    // Assignment, increment/decrement or expression statement (no trailing ';').
    StmtPtr simple_statement();
    StmtPtr if_stmt();
    StmtPtr for_stmt();
    StmtPtr while_stmt();
    StmtPtr do_while_stmt();

    // ---- nesting limits (docs/limits.md): the parser, sema and lowering recurse over the tree ----
    // The recursion of the parser itself: blocks, statements, (sub)expressions, unary operators.
    struct Nesting {
        Parser& p;
        explicit Nesting(Parser& parser, Span at) : p(parser) {
            if (++p.nesting_ > kMaxNesting) p.too_deep(at, "code");
        }
        ~Nesting() { --p.nesting_; }
    };
    // Sets e's height from its operands; an expression taller than kMaxNesting is an error.
    void finish(Expr& e) {
        int d = 1;
        for (const auto& a : e.args) d = std::max(d, a->depth + 1);
        e.depth = d;
        if (d > kMaxNesting) too_deep(e.span, "expression");
    }
    [[noreturn]] void too_deep(Span at, const char* what) {
        if (!depth_reported_) { // one report: every enclosing construct is too deep as well
            depth_reported_ = true;
            diags_.error(at, std::string(what) + " nested more than " + std::to_string(kMaxNesting) +
                                 " levels deep (docs/limits.md)");
        }
        throw ParseError{};
    }

    // ---- expressions (Pratt) ----
    ExprPtr make_expr(ExprKind k, Span s);
    ExprPtr expression(int min_prec = 0);
    ExprPtr unary();
    ExprPtr postfix(ExprPtr e);
    ExprPtr primary();
    ExprPtr name_or_call();

    const SourceManager& sm_;
    Diagnostics& diags_;
    LexResult lexed_;
    std::vector<Token>& toks_;
    size_t pos_ = 0;
    Unit unit_;
    bool eof_reported_ = false; // a missing '}' at the end of the file was reported
    size_t unclosed_reported_at_ =
        ~size_t{0};             // a missing '}' before the definition at this token was reported
    bool recovered_ = false;    // var_decl skipped to the end of its statement after an error
    uint32_t stmt_begin_ = ~0u; // where the current simple statement starts (for `i++;`)
    int nesting_ = 0;
    bool depth_reported_ = false;
};

} // namespace lobe::parser_detail
