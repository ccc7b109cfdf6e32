// Declarations (materials, params, consts, functions) and statements: recursive descent with
// panic-mode recovery at statement and top-level boundaries. Expressions: parser_expr.cpp.
#include "lang/parser.h"

#include "lang/parser_impl.h"

namespace lobe {
namespace parser_detail {
namespace {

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

} // namespace

bool Parser::at_interface_qualifier() const {
    const std::string_view s = text(cur());
    return (at(Tok::Ident) || at(Tok::KwIn) || cur().kind > Tok::KwMaterial) &&
           (s == "uniform" || s == "in" || s == "out" || s == "varying" || s == "attribute") &&
           !(at(Tok::KwIn) && peek().kind == Tok::LBracket);
}

void Parser::fail_interface_qualifier() {
    const std::string q(text(cur()));
    if (q == "uniform")
        fail(cur().span, "lobe has no 'uniform' variables: declare 'param TYPE NAME = DEFAULT;' inside the "
                         "material; the scene sets it, and the GLSL back end makes it a uniform");
    fail(cur().span, "'" + q +
                         "' declarations mean nothing for a material: its inputs are the shading globals "
                         "(N, P, uv, ...) and its params, its output is what 'brdf' or 'surface' returns");
}

void Parser::top_level() {
    if (at_interface_qualifier()) fail_interface_qualifier();
    if (at(Tok::KwMaterial)) {
        material();
    } else if (at(Tok::KwStruct)) {
        struct_decl(unit_.structs);
    } else if (at(Tok::KwConst)) {
        unit_.consts.push_back(const_decl());
    } else if (at_global_var()) {
        global_vars(unit_.consts);
    } else if (at_type()) {
        unit_.funcs.push_back(function(nullptr));
    } else if (at_unknown_type_decl()) {
        fail_unknown_type();
    } else if (at(Tok::KwParam)) {
        fail(cur().span, "'param' is only allowed inside a material");
    } else {
        fail(cur().span,
             "expected a material, a function, a const or a global variable, found " + describe(cur()));
    }
}

void Parser::material() {
    auto m = std::make_unique<MaterialDecl>();
    Span kw = advance().span;
    const Token& name = expect_ident("a material name");
    m->name = std::string(text(name));
    m->name_span = name.span;
    m->file = unit_.file;
    expect(Tok::LBrace, "to open the material body");
    MaterialDecl* mp = m.get();
    unit_.materials.push_back(std::move(m));
    struct_scopes_.emplace_back(); // the material's structs
    struct ScopeExit {
        std::vector<std::map<std::string, StructDecl*, std::less<>>>& s;
        ~ScopeExit() { s.pop_back(); }
    } scope_exit{struct_scopes_};
    while (!at(Tok::RBrace) && !at(Tok::Eof) && !at(Tok::KwMaterial) && !diags_.too_many()) {
        try {
            if (at_interface_qualifier())
                fail_interface_qualifier();
            else if (at(Tok::KwParam))
                mp->params.push_back(param());
            else if (at(Tok::KwStruct))
                struct_decl(mp->structs);
            else if (at(Tok::KwConst))
                mp->consts.push_back(const_decl());
            else if (at_global_var())
                global_vars(mp->consts);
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

std::unique_ptr<ParamDecl> Parser::param() {
    auto p = std::make_unique<ParamDecl>();
    Span kw = advance().span;
    if (!at_type()) {
        if (at_unknown_type_decl()) fail_unknown_type();
        fail(cur().span, "expected a type after 'param', found " + describe(cur()));
    }
    p->is_color = at(Tok::KwColor);
    p->type = parse_type(&p->type_span);
    if (p->type == Type::Void) fail(p->type_span, "a parameter cannot have type 'void'");
    if (p->type == Type::Struct) {
        Diagnostic& d = diags_.error(p->type_span, "a material parameter cannot be a struct ('" +
                                                       parsed_struct_->name + "')");
        Diagnostics::note(d, p->type_span,
                          "a param is one value the scene sets: declare one param per field and build the "
                          "struct from them inside the function");
        throw ParseError{};
    }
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
    // (a ';' from a macro expansion is spelled elsewhere: the comments are the file's)
    if (p->doc.empty() && semi.span.file == unit_.file) p->doc = trailing_comment(semi.span.end);
    return p;
}

// The `// ...` comment on the same line after `offset`, if any.
std::string Parser::trailing_comment(uint32_t offset) const {
    uint32_t line = sm_.line_col(unit_.file, offset).line;
    for (const auto& c : lexed_.comments)
        if (c.offset >= offset && sm_.line_col(unit_.file, c.offset).line == line)
            return std::string(sm_.text(c.text));
    return "";
}

std::unique_ptr<ConstDecl> Parser::const_decl() {
    auto c = std::make_unique<ConstDecl>();
    Span kw = advance().span;
    if (!at_type()) fail(cur().span, "expected a type after 'const', found " + describe(cur()));
    c->var.type = parse_type(&c->var.type_span);
    c->var.strct = parsed_struct_;
    ExprPtr type_size = at(Tok::LBracket) ? array_size() : nullptr; // `const float[2] W`
    c->var.is_const = true;
    const Token& name = expect_ident("a constant name");
    c->var.name = std::string(text(name));
    c->var.name_span = name.span;
    if (at(Tok::LBracket) || type_size)
        c->var.array_size = at(Tok::LBracket) ? array_size() : std::move(type_size);
    if (!at(Tok::Eq)) fail(after_prev(), "constant '" + c->var.name + "' needs an initializer");
    advance();
    c->var.init = expression();
    const Token& semi = expect(Tok::Semi, "after the constant declaration");
    c->span = Span::join(kw, semi.span);
    return c;
}

void Parser::global_vars(std::vector<std::unique_ptr<ConstDecl>>& out) {
    Span ts;
    const Type t = parse_type(&ts);
    const StructDecl* strct = parsed_struct_;
    if (t == Type::Void) fail(ts, "a variable cannot have type 'void'");
    ExprPtr type_size = at(Tok::LBracket) ? array_size() : nullptr; // `float[2] g`
    do {
        auto g = std::make_unique<ConstDecl>();
        g->var.type = t;
        g->var.strct = strct;
        g->var.type_span = ts;
        const Token& name = expect_ident("a variable name");
        g->var.name = std::string(text(name));
        g->var.name_span = name.span;
        if (type_size && at(Tok::LParen))
            fail(cur().span,
                 "functions cannot return arrays yet: pass the elements back through 'out' parameters");
        if (at(Tok::LBracket) || type_size) // `float g[2]`: an array (lang/sema_array.cpp)
            g->var.array_size = at(Tok::LBracket) ? array_size() : clone_size(*type_size);
        if (accept(Tok::Eq)) g->var.init = expression();
        g->span = Span::join(ts, toks_[pos_ - 1].span);
        out.push_back(std::move(g));
    } while (accept(Tok::Comma));
    expect(Tok::Semi, "after the variable declaration");
}

std::unique_ptr<FuncDecl> Parser::function(MaterialDecl* m) {
    auto f = std::make_unique<FuncDecl>();
    f->material = m;
    f->file = unit_.file;
    f->is_stdlib = unit_.is_stdlib;
    f->ret = parse_type(&f->ret_span);
    f->ret_strct = parsed_struct_;
    const Token& name = expect_ident("a function name");
    f->name = std::string(text(name));
    f->name_span = name.span;
    expect(Tok::LParen, "after the function name");
    if (at(Tok::KwVoid) && peek().kind == Tok::RParen) advance();
    if (!at(Tok::RParen)) {
        do {
            // GLSL's qualifiers: `const` and one of `in` (the default), `out`, `inout`, in either order
            Span const_span, qual_span;
            bool is_const = false;
            ParamQual qual = ParamQual::In;
            while (at(Tok::KwConst) || at(Tok::KwIn) ||
                   (at(Tok::Ident) && (text(cur()) == "out" || text(cur()) == "inout"))) {
                const std::string word(text(cur()));
                if (at(Tok::KwConst)) {
                    if (is_const) diags_.error(cur().span, "'const' is repeated");
                    is_const = true;
                    const_span = cur().span;
                } else {
                    const ParamQual q = word == "in"    ? ParamQual::In
                                        : word == "out" ? ParamQual::Out
                                                        : ParamQual::InOut;
                    if (qual_span.valid())
                        diags_.error(cur().span, q == qual ? "'" + word + "' is repeated"
                                                           : "'" + word + "' cannot be combined with '" +
                                                                 std::string(param_qual_name(qual)) + "'");
                    qual = q;
                    qual_span = cur().span;
                }
                advance();
            }
            if (is_const && copies_out(qual)) {
                const std::string q(param_qual_name(qual));
                diags_.error(const_span, "a 'const' parameter cannot be '" + q +
                                             "': the function writes an " + q + " parameter");
                is_const = false; // reported once: the body's writes are not errors too
            }
            if (!at_type()) {
                if (at_unknown_type_decl()) fail_unknown_type();
                fail(cur().span, "expected a parameter type, found " + describe(cur()));
            }
            FuncArg a;
            a.is_const = is_const;
            a.const_span = const_span;
            a.qual = qual;
            a.qual_span = qual_span;
            Span ts;
            a.type = parse_type(&ts);
            a.strct = parsed_struct_;
            if (a.type == Type::Void) fail(ts, "a function parameter cannot have type 'void'");
            const Token& an = expect_ident("a parameter name");
            a.name = std::string(text(an));
            a.span = an.span;
            if (at(Tok::LBracket))
                fail(cur().span, "array parameters are not supported yet: pass the elements, or declare the "
                                 "array in the function");
            f->args.push_back(std::move(a));
        } while (accept(Tok::Comma));
    }
    if (at_type()) fail(after_prev(), "expected ',' between the parameters of '" + f->name + "'");
    expect(Tok::RParen, "to close the parameter list");
    if (at(Tok::Semi))
        fail(cur().span,
             "function declarations without a body are not needed in lobe; define '" + f->name + "' here");
    if (!at(Tok::LBrace))
        fail(cur().span, "expected '{' to open the body of '" + f->name + "', found " + describe(cur()));
    f->body = block();
    return f;
}

// ---- statements ----
StmtPtr Parser::make(StmtKind k, Span s) {
    auto st = std::make_unique<Stmt>();
    st->kind = k;
    st->span = s;
    return st;
}

StmtPtr Parser::block() {
    Nesting guard(*this, cur().span);
    Span open = expect(Tok::LBrace, "to open a block").span;
    auto b = make(StmtKind::Block, open);
    while (!at(Tok::RBrace) && !at(Tok::Eof) && !diags_.too_many()) {
        if (at_next_definition()) {
            // `float g(` or `material` cannot start a statement: this block was never closed.
            // Report once (every enclosing block stops here too) and let the caller go on.
            if (unclosed_reported_at_ != pos_) {
                unclosed_reported_at_ = pos_;
                Diagnostic& d = diags_.error(after_prev(),
                                             std::string("expected '}' to close the block before the next ") +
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

StmtPtr Parser::statement() {
    Nesting guard(*this, cur().span); // if/for/while bodies nest statements without blocks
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
    case Tok::KwStruct: fail(cur().span, "declare structs at file or material scope, not inside a function");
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

StmtPtr Parser::var_decl() {
    Span begin = cur().span;
    bool is_const = accept(Tok::KwConst);
    Span ts;
    Type t = Type::Error;
    if (!at_type() && at_unknown_type_decl()) {
        // `vec5 v = ...`: declare v with an error type so that its uses stay quiet
        report_unknown_type();
        ts = advance().span;
    } else {
        if (!at_type()) fail(cur().span, "expected a type, found " + describe(cur()));
        t = parse_type(&ts);
    }
    const StructDecl* strct = t == Type::Struct ? parsed_struct_ : nullptr;
    if (t == Type::Void) fail(ts, "a variable cannot have type 'void'");
    ExprPtr type_size = at(Tok::LBracket) ? array_size() : nullptr; // `float[4] w`
    auto st = make(StmtKind::Var, begin);
    do {
        auto v = std::make_unique<VarDecl>();
        v->type = t;
        v->strct = strct;
        v->type_span = ts;
        v->is_const = is_const;
        const Token& n = expect_ident("a variable name");
        v->name = std::string(text(n));
        v->name_span = n.span;
        if (at(Tok::LBracket) || type_size)
            v->array_size = at(Tok::LBracket) ? array_size() : clone_size(*type_size);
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
StmtPtr Parser::simple_statement() {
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

StmtPtr Parser::if_stmt() {
    auto st = make(StmtKind::If, advance().span);
    expect(Tok::LParen, "after 'if'");
    st->value = expression();
    expect(Tok::RParen, "after the condition");
    st->then_s = statement();
    if (accept(Tok::KwElse)) st->else_s = statement();
    return st;
}

StmtPtr Parser::for_stmt() {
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

StmtPtr Parser::while_stmt() {
    auto st = make(StmtKind::While, advance().span);
    Span open = expect(Tok::LParen, "after 'while'").span;
    st->value = expression();
    Span close = expect(Tok::RParen, "after the condition").span;
    (void)open;
    st->span = Span::join(st->span, close);
    st->loop_body = statement();
    return st;
}

StmtPtr Parser::do_while_stmt() {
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

} // namespace parser_detail

Unit parse(SourceManager& sm, uint32_t file, Diagnostics& diags, bool is_stdlib) {
    parser_detail::Parser p(sm, file, diags, is_stdlib);
    return p.run();
}

} // namespace lobe
