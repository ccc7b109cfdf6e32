#include "lang/parser.h"

#include <charconv>
#include <cstdlib>

namespace lobe {
namespace {

// Binary operator precedence (higher binds tighter); 0 = not a binary operator.
int binary_precedence(Tok t) {
    switch (t) {
    case Tok::PipePipe: return 2;
    case Tok::CaretCaret: return 3;
    case Tok::AmpAmp: return 4;
    case Tok::EqEq:
    case Tok::BangEq: return 5;
    case Tok::Less:
    case Tok::LessEq:
    case Tok::Greater:
    case Tok::GreaterEq: return 6;
    case Tok::Plus:
    case Tok::Minus: return 7;
    case Tok::Star:
    case Tok::Slash:
    case Tok::Percent: return 8;
    default: return 0;
    }
}
constexpr int kTernaryPrecedence = 1;

bool is_assign_op(Tok t) {
    switch (t) {
    case Tok::Eq:
    case Tok::PlusEq:
    case Tok::MinusEq:
    case Tok::StarEq:
    case Tok::SlashEq:
    case Tok::PercentEq: return true;
    default: return false;
    }
}

struct ParseError {}; // thrown to unwind to the nearest synchronization point

class Parser {
  public:
    Parser(const SourceManager& sm, uint32_t file, Diagnostics& diags, bool is_stdlib)
        : sm_(sm), diags_(diags), lexed_(lex(sm, file, diags)), toks_(lexed_.tokens) {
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
    uint32_t line_of(uint32_t offset) const { return sm_.line_col(cur().span.file, offset).line; }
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
            line_of(cur().span.begin) > line_of(toks_[pos_ - 1].span.end)) {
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
        std::string best =
            closest_match(name, {"bool", "int", "float", "vec2", "vec3", "vec4", "color", "void"});
        if (name.rfind("vec", 0) == 0)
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

    // ---- types ----
    bool at_type() const { return is_type_keyword(cur().kind); }
    Type parse_type(Span* span) {
        const Token& t = advance();
        if (span) *span = t.span;
        return *parse_type_name(text(t));
    }
    // `float g(` or `material`: the start of a definition, which no statement can be.
    bool at_next_definition() const {
        return at(Tok::KwMaterial) || (at_type() && peek().kind == Tok::Ident && peek(2).kind == Tok::LParen);
    }
    // `ident ident` at statement start looks like a declaration with an unknown type name.
    bool at_unknown_type_decl() const { return at(Tok::Ident) && peek().kind == Tok::Ident; }

    // ---- top level ----
    void top_level() {
        if (at(Tok::KwMaterial)) {
            material();
        } else if (at(Tok::KwConst)) {
            unit_.consts.push_back(const_decl());
        } else if (at_type()) {
            unit_.funcs.push_back(function(nullptr));
        } else if (at_unknown_type_decl()) {
            fail_unknown_type();
        } else if (at(Tok::KwParam)) {
            fail(cur().span, "'param' is only allowed inside a material");
        } else {
            fail(cur().span,
                 "expected a material, a function or a const declaration, found " + describe(cur()));
        }
    }

    void material() {
        auto m = std::make_unique<MaterialDecl>();
        Span kw = advance().span;
        const Token& name = expect_ident("a material name");
        m->name = std::string(text(name));
        m->name_span = name.span;
        m->file = unit_.file;
        expect(Tok::LBrace, "to open the material body");
        MaterialDecl* mp = m.get();
        unit_.materials.push_back(std::move(m));
        while (!at(Tok::RBrace) && !at(Tok::Eof) && !at(Tok::KwMaterial) && !diags_.too_many()) {
            try {
                if (at(Tok::KwParam))
                    mp->params.push_back(param());
                else if (at(Tok::KwConst))
                    mp->consts.push_back(const_decl());
                else if (at_type())
                    mp->funcs.push_back(function(mp));
                else if (at_unknown_type_decl())
                    fail_unknown_type();
                else
                    fail(cur().span, "expected 'param', 'const' or a function in material '" + mp->name +
                                         "', found " + describe(cur()));
            } catch (ParseError&) {
                sync_statement();
            }
        }
        if (at(Tok::KwMaterial)) { // the next material starts: this one was never closed
            if (unclosed_reported_at_ != pos_) {
                Diagnostic& d = diags_.error(after_prev(), "expected '}' to close material '" + mp->name +
                                                               "' before the next material");
                Diagnostics::note(d, mp->name_span, "material '" + mp->name + "' starts here");
            }
            mp->span = Span::join(kw, toks_[pos_ - 1].span);
            return;
        }
        Span end = cur().span;
        if (at(Tok::Eof) && eof_reported_) return; // an unclosed block inside was reported
        expect(Tok::RBrace, "to close material '" + mp->name + "'");
        mp->span = Span::join(kw, end);
    }

    std::unique_ptr<ParamDecl> param() {
        auto p = std::make_unique<ParamDecl>();
        Span kw = advance().span;
        if (!at_type()) {
            if (at_unknown_type_decl()) fail_unknown_type();
            fail(cur().span, "expected a type after 'param', found " + describe(cur()));
        }
        p->is_color = at(Tok::KwColor);
        p->type = parse_type(&p->type_span);
        if (p->type == Type::Void) fail(p->type_span, "a parameter cannot have type 'void'");
        const Token& name = expect_ident("a parameter name");
        p->name = std::string(text(name));
        p->name_span = name.span;
        if (!at(Tok::Eq)) {
            // report, and keep the parameter so that its uses stay quiet
            diags_.error(after_prev(), "parameter '" + p->name + "' needs a default value ('= ...')");
            p->default_value = error_expr(p->name_span);
            sync_statement();
            p->span = Span::join(kw, toks_[pos_ - 1].span);
            return p;
        }
        advance();
        try {
            p->default_value = expression();
        } catch (ParseError&) {
            p->default_value = error_expr(p->name_span);
            sync_statement();
            p->span = Span::join(kw, toks_[pos_ - 1].span);
            return p;
        }
        if (accept(Tok::KwIn)) {
            expect(Tok::LBracket, "to open the parameter range");
            p->range_lo = expression();
            expect(Tok::Comma, "between the range bounds");
            p->range_hi = expression();
            expect(Tok::RBracket, "to close the parameter range");
        }
        if (at(Tok::StringLit)) {
            std::string_view s = text(advance());
            p->doc = std::string(s.substr(1, s.size() - 2));
        } else if (at(Tok::Error) && text(cur()).substr(0, 1) == "\"") {
            // an unterminated doc string (reported by the lexer) ran to the end of the line and took
            // the ';' with it: keep the parameter and go on with the next line
            Span str = advance().span;
            accept(Tok::Semi);
            p->span = Span::join(kw, str);
            return p;
        }
        const Token& semi = expect(Tok::Semi, "after the parameter declaration");
        p->span = Span::join(kw, semi.span);
        if (p->doc.empty()) p->doc = trailing_comment(semi.span.end);
        return p;
    }

    // The `// ...` comment on the same line after `offset`, if any.
    std::string trailing_comment(uint32_t offset) const {
        uint32_t line = sm_.line_col(unit_.file, offset).line;
        for (const auto& c : lexed_.comments)
            if (c.offset >= offset && sm_.line_col(unit_.file, c.offset).line == line) return c.text;
        return "";
    }

    std::unique_ptr<ConstDecl> const_decl() {
        auto c = std::make_unique<ConstDecl>();
        Span kw = advance().span;
        if (!at_type()) fail(cur().span, "expected a type after 'const', found " + describe(cur()));
        c->var.type = parse_type(&c->var.type_span);
        c->var.is_const = true;
        const Token& name = expect_ident("a constant name");
        c->var.name = std::string(text(name));
        c->var.name_span = name.span;
        if (!at(Tok::Eq)) fail(after_prev(), "constant '" + c->var.name + "' needs an initializer");
        advance();
        c->var.init = expression();
        const Token& semi = expect(Tok::Semi, "after the constant declaration");
        c->span = Span::join(kw, semi.span);
        return c;
    }

    std::unique_ptr<FuncDecl> function(MaterialDecl* m) {
        auto f = std::make_unique<FuncDecl>();
        f->material = m;
        f->file = unit_.file;
        f->is_stdlib = unit_.is_stdlib;
        f->ret = parse_type(&f->ret_span);
        const Token& name = expect_ident("a function name");
        f->name = std::string(text(name));
        f->name_span = name.span;
        if (!at(Tok::LParen)) {
            if (at(Tok::Eq) || at(Tok::Semi))
                fail(name.span, "global variables are not supported: make '" + f->name +
                                    "' a 'const' (or a 'param' inside a material)");
            expect(Tok::LParen, "after the function name");
        }
        advance();
        if (at(Tok::KwVoid) && peek().kind == Tok::RParen) advance();
        if (!at(Tok::RParen)) {
            do {
                if (at(Tok::KwIn) || (at(Tok::Ident) && (text(cur()) == "out" || text(cur()) == "inout"))) {
                    if (at(Tok::KwIn))
                        advance();
                    else
                        fail(cur().span, "'" + std::string(text(cur())) +
                                             "' parameters are not supported; return a value instead");
                }
                if (!at_type()) {
                    if (at_unknown_type_decl()) fail_unknown_type();
                    fail(cur().span, "expected a parameter type, found " + describe(cur()));
                }
                FuncArg a;
                Span ts;
                a.type = parse_type(&ts);
                if (a.type == Type::Void) fail(ts, "a function parameter cannot have type 'void'");
                const Token& an = expect_ident("a parameter name");
                a.name = std::string(text(an));
                a.span = an.span;
                f->args.push_back(std::move(a));
            } while (accept(Tok::Comma));
        }
        if (at_type()) fail(after_prev(), "expected ',' between the parameters of '" + f->name + "'");
        expect(Tok::RParen, "to close the parameter list");
        if (at(Tok::Semi))
            fail(cur().span, "function declarations without a body are not needed in lobe; define '" +
                                 f->name + "' here");
        if (!at(Tok::LBrace))
            fail(cur().span, "expected '{' to open the body of '" + f->name + "', found " + describe(cur()));
        f->body = block();
        return f;
    }

    // ---- statements ----
    StmtPtr make(StmtKind k, Span s) {
        auto st = std::make_unique<Stmt>();
        st->kind = k;
        st->span = s;
        return st;
    }

    StmtPtr block() {
        Span open = expect(Tok::LBrace, "to open a block").span;
        auto b = make(StmtKind::Block, open);
        while (!at(Tok::RBrace) && !at(Tok::Eof) && !diags_.too_many()) {
            if (at_next_definition()) {
                // `float g(` or `material` cannot start a statement: this block was never closed.
                // Report once (every enclosing block stops here too) and let the caller go on.
                if (unclosed_reported_at_ != pos_) {
                    unclosed_reported_at_ = pos_;
                    Diagnostic& d = diags_.error(
                        after_prev(), std::string("expected '}' to close the block before the next ") +
                                          (at(Tok::KwMaterial) ? "material" : "function"));
                    Diagnostics::note(d, open, "the block opened here");
                }
                b->span = Span::join(open, toks_[pos_ - 1].span);
                return b;
            }
            try {
                b->body.push_back(statement());
            } catch (ParseError&) {
                sync_statement();
            }
        }
        Span close = cur().span;
        if (!accept(Tok::RBrace) && !eof_reported_) {
            // every enclosing block and material is unclosed too: one error says it all
            eof_reported_ = true;
            Diagnostic& d = diags_.error(after_prev(), "expected '}' to close the block, found end of file");
            Diagnostics::note(d, open, "the block opened here");
        }
        b->span = Span::join(open, close);
        return b;
    }

    StmtPtr statement() {
        switch (cur().kind) {
        case Tok::LBrace: return block();
        case Tok::Semi: return make(StmtKind::Empty, advance().span);
        case Tok::KwIf: return if_stmt();
        case Tok::KwFor: return for_stmt();
        case Tok::KwWhile: return while_stmt();
        case Tok::KwDo: return do_while_stmt();
        case Tok::KwBreak:
        case Tok::KwContinue: {
            Span s = advance().span;
            auto st = make(toks_[pos_ - 1].kind == Tok::KwBreak ? StmtKind::Break : StmtKind::Continue, s);
            expect(Tok::Semi,
                   std::string("after '") + (st->kind == StmtKind::Break ? "break" : "continue") + "'");
            return st;
        }
        case Tok::KwReturn: {
            auto st = make(StmtKind::Return, advance().span);
            if (!at(Tok::Semi)) st->value = expression();
            Span semi = expect(Tok::Semi, "after the return statement").span;
            st->span = Span::join(st->span, semi);
            return st;
        }
        case Tok::KwMaterial: fail(cur().span, "a material cannot be declared inside a function");
        case Tok::KwParam: fail(cur().span, "'param' is only allowed at material scope");
        default: break;
        }
        if (at_type() || at(Tok::KwConst) || at_unknown_type_decl()) {
            recovered_ = false;
            auto st = var_decl();
            if (!recovered_) expect(Tok::Semi, "after the declaration");
            return st;
        }
        auto st = simple_statement();
        expect(Tok::Semi, st->kind == StmtKind::Expr ? "after the expression" : "after the statement");
        return st;
    }

    StmtPtr var_decl() {
        Span begin = cur().span;
        bool is_const = accept(Tok::KwConst);
        Span ts;
        Type t = Type::Error;
        if (at_unknown_type_decl()) {
            // `vec5 v = ...`: declare v with an error type so that its uses stay quiet
            report_unknown_type();
            ts = advance().span;
        } else {
            if (!at_type()) fail(cur().span, "expected a type, found " + describe(cur()));
            t = parse_type(&ts);
        }
        if (t == Type::Void) fail(ts, "a variable cannot have type 'void'");
        auto st = make(StmtKind::Var, begin);
        do {
            auto v = std::make_unique<VarDecl>();
            v->type = t;
            v->type_span = ts;
            v->is_const = is_const;
            const Token& n = expect_ident("a variable name");
            v->name = std::string(text(n));
            v->name_span = n.span;
            if (at(Tok::LBracket)) {
                // report, skip the brackets, and keep the name declared (with an error type)
                diags_.error(cur().span, "arrays are not supported in lobe");
                while (!at(Tok::RBracket) && !at(Tok::Semi) && !at(Tok::Eof)) advance();
                accept(Tok::RBracket);
                v->type = Type::Error;
            }
            if (accept(Tok::Eq)) {
                try {
                    v->init = expression();
                } catch (ParseError&) {
                    // keep the variable declared so that its later uses report nothing
                    v->init = error_expr(v->name_span);
                    st->vars.push_back(std::move(v));
                    st->span = Span::join(begin, toks_[pos_ - 1].span);
                    sync_statement();
                    recovered_ = true;
                    return st;
                }
            } else if (is_const)
                fail(after_prev(), "constant '" + v->name + "' needs an initializer");
            st->vars.push_back(std::move(v));
        } while (accept(Tok::Comma));
        st->span = Span::join(begin, toks_[pos_ - 1].span);
        return st;
    }

    // Assignment, increment/decrement or expression statement (no trailing ';').
    StmtPtr simple_statement() {
        Span begin = cur().span;
        uint32_t saved_begin = stmt_begin_;
        stmt_begin_ = begin.begin;
        struct Restore {
            uint32_t& r;
            uint32_t v;
            ~Restore() { r = v; }
        } restore{stmt_begin_, saved_begin};
        if (at(Tok::PlusPlus) || at(Tok::MinusMinus)) {
            Tok op = advance().kind;
            auto st = make(StmtKind::IncDec, begin);
            st->op = op;
            st->target = expression();
            st->span = Span::join(begin, st->target->span);
            return st;
        }
        ExprPtr e = expression();
        if (is_assign_op(cur().kind)) {
            auto st = make(StmtKind::Assign, begin);
            st->op = advance().kind;
            st->target = std::move(e);
            st->value = expression();
            if (is_assign_op(cur().kind))
                fail(cur().span, "chained assignment is not supported: an assignment is a statement in lobe");
            st->span = Span::join(begin, st->value->span);
            return st;
        }
        if (at(Tok::PlusPlus) || at(Tok::MinusMinus)) {
            auto st = make(StmtKind::IncDec, begin);
            st->op = advance().kind;
            st->target = std::move(e);
            st->span = Span::join(begin, toks_[pos_ - 1].span);
            return st;
        }
        auto st = make(StmtKind::Expr, e->span);
        st->value = std::move(e);
        return st;
    }

    StmtPtr if_stmt() {
        auto st = make(StmtKind::If, advance().span);
        expect(Tok::LParen, "after 'if'");
        st->value = expression();
        expect(Tok::RParen, "after the condition");
        st->then_s = statement();
        if (accept(Tok::KwElse)) st->else_s = statement();
        return st;
    }

    StmtPtr for_stmt() {
        Span kw = advance().span;
        if (at(Tok::Ident) && peek().kind == Tok::KwIn) {
            auto st = make(StmtKind::ForLights, kw);
            const Token& v = advance();
            st->light_var = std::string(text(v));
            st->light_var_span = v.span;
            advance(); // in
            if (!at(Tok::KwLights))
                fail(cur().span, "expected 'lights' after 'in' (the only collection lobe loops over)");
            Span l = advance().span;
            st->span = Span::join(kw, l);
            st->loop_body = statement();
            return st;
        }
        auto st = make(StmtKind::For, kw);
        expect(Tok::LParen, "after 'for'");
        recovered_ = false;
        if (!at(Tok::Semi)) st->init = (at_type() || at(Tok::KwConst)) ? var_decl() : simple_statement();
        if (recovered_) throw ParseError{}; // reported; recovery already skipped past a ';'
        expect(Tok::Semi, "after the loop initializer");
        if (!at(Tok::Semi)) st->value = expression();
        expect(Tok::Semi, "after the loop condition");
        if (!at(Tok::RParen)) st->step = simple_statement();
        Span close = expect(Tok::RParen, "to close the loop header").span;
        st->span = Span::join(kw, close);
        st->loop_body = statement();
        return st;
    }

    StmtPtr while_stmt() {
        auto st = make(StmtKind::While, advance().span);
        Span open = expect(Tok::LParen, "after 'while'").span;
        st->value = expression();
        Span close = expect(Tok::RParen, "after the condition").span;
        (void)open;
        st->span = Span::join(st->span, close);
        st->loop_body = statement();
        return st;
    }

    StmtPtr do_while_stmt() {
        auto st = make(StmtKind::While, advance().span);
        st->is_do_while = true;
        st->loop_body = statement();
        expect(Tok::KwWhile, "after the body of 'do'");
        expect(Tok::LParen, "after 'while'");
        st->value = expression();
        expect(Tok::RParen, "after the condition");
        expect(Tok::Semi, "after 'do ... while (...)'");
        return st;
    }

    // ---- expressions (Pratt) ----
    ExprPtr make_expr(ExprKind k, Span s) {
        auto e = std::make_unique<Expr>();
        e->kind = k;
        e->span = s;
        return e;
    }

    ExprPtr expression(int min_prec = 0) {
        ExprPtr lhs = unary();
        for (;;) {
            Tok t = cur().kind;
            if (t == Tok::Question && min_prec <= kTernaryPrecedence) {
                advance();
                auto e = make_expr(ExprKind::Ternary, lhs->span);
                ExprPtr a = expression(0);
                expect(Tok::Colon, "in the conditional expression");
                ExprPtr b = expression(kTernaryPrecedence); // right-associative
                e->span = Span::join(lhs->span, b->span);
                e->args.push_back(std::move(lhs));
                e->args.push_back(std::move(a));
                e->args.push_back(std::move(b));
                lhs = std::move(e);
                continue;
            }
            int prec = binary_precedence(t);
            if (prec == 0 || prec < min_prec) break;
            Token op = advance();
            ExprPtr rhs = expression(prec + 1); // left-associative
            auto e = make_expr(ExprKind::Binary, Span::join(lhs->span, rhs->span));
            e->op = op.kind;
            e->name_span = op.span;
            e->args.push_back(std::move(lhs));
            e->args.push_back(std::move(rhs));
            lhs = std::move(e);
        }
        return lhs;
    }

    ExprPtr unary() {
        if (at(Tok::Minus) || at(Tok::Plus) || at(Tok::Bang)) {
            Token op = advance();
            ExprPtr operand = unary();
            auto e = make_expr(ExprKind::Unary, Span::join(op.span, operand->span));
            e->op = op.kind;
            e->args.push_back(std::move(operand));
            return e;
        }
        if (at(Tok::PlusPlus) || at(Tok::MinusMinus))
            fail(cur().span, "'" + std::string(text(cur())) + "' is a statement in lobe, not an expression");
        return postfix(primary());
    }

    ExprPtr postfix(ExprPtr e) {
        for (;;) {
            if (at(Tok::Dot)) {
                advance();
                // fields may be spelled like keywords (`light.color`)
                if (cur().kind >= Tok::KwMaterial && cur().kind != Tok::Eof) cur_as_ident();
                const Token& f = expect_ident("a field or swizzle after '.'");
                auto m = make_expr(ExprKind::Member, Span::join(e->span, f.span));
                m->name = std::string(text(f));
                m->name_span = f.span;
                m->args.push_back(std::move(e));
                e = std::move(m);
            } else if (at(Tok::LBracket)) {
                advance();
                ExprPtr idx = expression();
                Span close = expect(Tok::RBracket, "to close the index").span;
                auto ix = make_expr(ExprKind::Index, Span::join(e->span, close));
                ix->args.push_back(std::move(e));
                ix->args.push_back(std::move(idx));
                e = std::move(ix);
            } else if (at(Tok::LParen)) {
                fail(cur().span, "only named functions can be called");
            } else if (at(Tok::PlusPlus) || at(Tok::MinusMinus)) {
                // `i++;` as a whole statement (or a for step) is fine; inside an expression it is not
                Tok next = peek().kind;
                if (e->span.begin == stmt_begin_ && (next == Tok::Semi || next == Tok::RParen)) return e;
                fail(cur().span,
                     "'" + std::string(text(cur())) + "' is a statement in lobe, not an expression; write '" +
                         std::string(sm_.text(e->span)) + std::string(text(cur())) + ";' on its own");
            } else {
                return e;
            }
        }
    }

    ExprPtr primary() {
        const Token& t = cur();
        switch (t.kind) {
        case Tok::IntLit: {
            advance();
            auto e = make_expr(ExprKind::IntLit, t.span);
            std::string s(text(t));
            errno = 0;
            unsigned long long v = std::strtoull(s.c_str(), nullptr, 0);
            if (errno == ERANGE || v > 2147483647ull) {
                // GLSL allows 0xFFFFFFFF as a bit pattern; lobe ints are signed 32-bit values
                diags_.error(t.span, "integer literal '" + s + "' does not fit in a 32-bit int");
                v = 0;
            }
            e->ival = static_cast<long long>(v);
            e->type = Type::Int;
            return e;
        }
        case Tok::FloatLit: {
            advance();
            auto e = make_expr(ExprKind::FloatLit, t.span);
            std::string s(text(t));
            if (!s.empty() && (s.back() == 'f' || s.back() == 'F')) s.pop_back();
            e->fval = std::strtod(s.c_str(), nullptr);
            return e;
        }
        case Tok::KwTrue:
        case Tok::KwFalse: {
            advance();
            auto e = make_expr(ExprKind::BoolLit, t.span);
            e->bval = t.kind == Tok::KwTrue;
            return e;
        }
        case Tok::LParen: {
            Span open = advance().span;
            ExprPtr e = expression();
            Span close = cur().span;
            if (!accept(Tok::RParen)) {
                Diagnostic& d =
                    diags_.error(after_prev(), "expected ')' to close the parenthesized expression");
                Diagnostics::note(d, open, "to match this '('");
                throw ParseError{};
            }
            e->span = Span::join(open, close);
            return e;
        }
        case Tok::Ident: return name_or_call();
        case Tok::KwLights: fail(t.span, "'lights' can only be used as 'for light in lights'");
        default:
            if (is_type_keyword(t.kind)) return name_or_call(); // constructor: vec3(...), float(...)
            if (t.kind == Tok::Eof) fail(t.span, "expected an expression, found end of file");
            fail(t.span, "expected an expression, found " + describe(t));
        }
    }

    ExprPtr name_or_call() {
        const Token& t = advance();
        std::string name(text(t));
        if (!at(Tok::LParen)) {
            if (is_type_keyword(t.kind))
                fail(t.span, "type name '" + name + "' used as a value; did you mean '" + name + "(...)'?");
            auto e = make_expr(ExprKind::Name, t.span);
            e->name = std::move(name);
            e->name_span = t.span;
            return e;
        }
        advance();
        auto e = make_expr(ExprKind::Call, t.span);
        e->name = std::move(name);
        e->name_span = t.span;
        if (!at(Tok::RParen)) {
            do e->args.push_back(expression());
            while (accept(Tok::Comma));
        }
        if (starts_operand(cur().kind))
            fail(after_prev(), "expected ',' between the arguments of '" + e->name + "'");
        Span close = expect(Tok::RParen, "to close the argument list").span;
        e->span = Span::join(t.span, close);
        return e;
    }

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
};

} // namespace

Unit parse(const SourceManager& sm, uint32_t file, Diagnostics& diags, bool is_stdlib) {
    Parser p(sm, file, diags, is_stdlib);
    return p.run();
}

} // namespace lobe
