// Expressions: precedence climbing (Pratt) over the binary operators, unary and postfix operators,
// literals, names, calls and constructors.
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "lang/parser_impl.h"

namespace lobe::parser_detail {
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

} // namespace

ExprPtr Parser::make_expr(ExprKind k, Span s) {
    auto e = std::make_unique<Expr>();
    e->kind = k;
    e->span = s;
    return e;
}

ExprPtr Parser::expression(int min_prec) {
    Nesting guard(*this, cur().span);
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
            finish(*e);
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
        finish(*e);
        lhs = std::move(e);
    }
    return lhs;
}

ExprPtr Parser::unary() {
    if (at(Tok::Minus) || at(Tok::Plus) || at(Tok::Bang)) {
        Nesting guard(*this, cur().span);
        Token op = advance();
        ExprPtr operand = unary();
        auto e = make_expr(ExprKind::Unary, Span::join(op.span, operand->span));
        e->op = op.kind;
        e->args.push_back(std::move(operand));
        finish(*e);
        return e;
    }
    if (at(Tok::PlusPlus) || at(Tok::MinusMinus))
        fail(cur().span, "'" + std::string(text(cur())) + "' is a statement in lobe, not an expression");
    return postfix(primary());
}

ExprPtr Parser::postfix(ExprPtr e) {
    for (;;) {
        if (at(Tok::Dot)) {
            advance();
            // fields may be spelled like keywords (`light.color`)
            if (cur().kind >= Tok::KwMaterial && cur().kind != Tok::Eof) cur_as_ident();
            const Token& f = expect_ident("a field or swizzle after '.'");
            auto m = make_expr(ExprKind::Member, Span::join(e->span, f.span));
            m->name = std::string(text(f));
            m->name_span = f.span;
            if (m->name == "length" && at(Tok::LParen) && peek().kind == Tok::RParen) { // `w.length()`
                advance();
                m->name = "length()";
                m->span = Span::join(m->span, advance().span);
            }
            m->args.push_back(std::move(e));
            finish(*m);
            e = std::move(m);
        } else if (at(Tok::LBracket)) {
            advance();
            ExprPtr idx = expression();
            Span close = expect(Tok::RBracket, "to close the index").span;
            auto ix = make_expr(ExprKind::Index, Span::join(e->span, close));
            ix->args.push_back(std::move(e));
            ix->args.push_back(std::move(idx));
            finish(*ix);
            e = std::move(ix);
        } else if (at(Tok::LParen)) {
            fail(cur().span, "only named functions can be called");
        } else if (at(Tok::PlusPlus) || at(Tok::MinusMinus)) {
            // `i++;` as a whole statement (or a for step) is fine; inside an expression it is not
            Tok next = peek().kind;
            if (e->span.begin == stmt_begin_ && (next == Tok::Semi || next == Tok::RParen)) return e;
            fail(cur().span, "'" + std::string(text(cur())) +
                                 "' is a statement in lobe, not an expression; write '" +
                                 std::string(sm_.text(e->span)) + std::string(text(cur())) + ";' on its own");
        } else {
            return e;
        }
    }
}

ExprPtr Parser::primary() {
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
        // lobe floats are 32-bit: a literal beyond their range would silently be inf in the float
        // policies (and finite in the double one)
        if (!std::isfinite(static_cast<float>(e->fval))) {
            diags_.error(t.span, "float literal '" + std::string(text(t)) +
                                     "' does not fit in a 32-bit float (the largest is 3.40282347e38)");
            e->fval = 0;
        }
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
            Diagnostic& d = diags_.error(after_prev(), "expected ')' to close the parenthesized expression");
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

ExprPtr Parser::name_or_call() {
    const Token& t = advance();
    std::string name(text(t));
    ExprPtr size;
    const bool array_ctor = is_type_keyword(t.kind) && at(Tok::LBracket); // `float[4](...)`
    if (array_ctor) size = array_size(true);
    if (array_ctor && !at(Tok::LParen))
        fail(cur().span, "expected '(' after the array type '" + name + "[]'");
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
    if (t.kind == Tok::Ident) e->strct = find_struct(name); // `S(...)`: a struct's constructor
    e->name = std::move(name);
    e->name_span = t.span;
    e->array_ctor = array_ctor;
    e->array_size = std::move(size);
    if (!at(Tok::RParen)) {
        do e->args.push_back(expression());
        while (accept(Tok::Comma));
    }
    if (starts_operand(cur().kind))
        fail(after_prev(), "expected ',' between the arguments of '" + e->name + "'");
    Span close = expect(Tok::RParen, "to close the argument list").span;
    e->span = Span::join(t.span, close);
    finish(*e);
    return e;
}

// `[N]` of an array declaration or constructor. Returns N's expression (sema checks it is a
// constant); `[]` gives null for a constructor (it counts its arguments) and, in a declaration, the
// int literal -1 (the size is the initializer's: kSizeFromInit).
ExprPtr Parser::array_size(bool ctor) {
    const Span open = expect(Tok::LBracket, "to open the array size").span;
    ExprPtr n;
    if (!at(Tok::RBracket)) n = expression();
    Span close = expect(Tok::RBracket, "to close the array size").span;
    if (!n && ctor) return nullptr;
    if (!n) {
        n = make_expr(ExprKind::IntLit, Span::join(open, close));
        n->ival = kSizeFromInit;
    }
    n->span = Span::join(open, close);
    return n;
}

// `float[4] a, b;`: each declarator gets its own copy of the size (a literal or a name).
ExprPtr Parser::clone_size(const Expr& n) {
    auto c = std::make_unique<Expr>();
    c->kind = n.kind == ExprKind::IntLit || n.kind == ExprKind::Name ? n.kind : ExprKind::IntLit;
    c->span = n.span;
    c->name = n.name;
    c->name_span = n.name_span;
    c->ival = n.kind == ExprKind::IntLit ? n.ival : 0;
    if (n.kind != ExprKind::IntLit && n.kind != ExprKind::Name)
        diags_.error(n.span,
                     "write the size of each array of this declaration as a literal or a constant's name");
    return c;
}

} // namespace lobe::parser_detail
