// #if and #elif expressions: GLSL's integer constant expressions over 32-bit ints (literals in
// decimal, hex and octal; `defined X` and `defined(X)`; unary + - ~ !; the binary operators of C
// without assignment and ','; parentheses). `defined` is read before macros are expanded; an
// identifier left after expansion is an error, as in glslang.
#include <cstdint>
#include <cstdlib>

#include "lang/preprocess/preprocessor_impl.h"

namespace lobe::pp {

namespace {

struct IfParser {
    Preprocessor& pp;
    const std::vector<PPTok>& toks;
    Span at; // the directive
    size_t k = 0;
    int depth = 0;
    bool ok = true;

    std::nullopt_t fail(Span s, const std::string& why) {
        if (ok) pp.diags_.error(s, why);
        ok = false;
        return std::nullopt;
    }
    const PPTok* cur() const { return k < toks.size() ? &toks[k] : nullptr; }
    Span here() const { return k < toks.size() ? toks[k].span : Span{at.file, at.end, at.end}; }

    static int precedence(Tok t) {
        switch (t) {
        case Tok::PipePipe: return 1;
        case Tok::AmpAmp: return 2;
        case Tok::Pipe: return 3;
        case Tok::Caret: return 4;
        case Tok::Amp: return 5;
        case Tok::EqEq:
        case Tok::BangEq: return 6;
        case Tok::Less:
        case Tok::Greater:
        case Tok::LessEq:
        case Tok::GreaterEq: return 7;
        case Tok::LessLess:
        case Tok::GreaterGreater: return 8;
        case Tok::Plus:
        case Tok::Minus: return 9;
        case Tok::Star:
        case Tok::Slash:
        case Tok::Percent: return 10;
        default: return 0;
        }
    }
    static int32_t wrap(int64_t v) {
        return static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>(v)));
    }

    std::optional<int32_t> literal(const PPTok& t) {
        const std::string s(pp.spelling(t));
        if (t.kind == Tok::FloatLit)
            return fail(t.span, "'#if' needs integer expressions, found '" + s + "'");
        char* end = nullptr;
        unsigned long long v = std::strtoull(s.c_str(), &end, 0);
        if (*end != '\0') return fail(t.span, "invalid integer literal '" + s + "' in '#if'");
        if (v > 0xffffffffULL) return fail(t.span, "integer literal '" + s + "' does not fit in 32 bits");
        return wrap(static_cast<int64_t>(v));
    }

    std::optional<int32_t> primary() {
        const PPTok* t = cur();
        if (!t) return fail(here(), "expected a value in the '#if' expression");
        if (++depth > kMaxMacroDepth) return fail(t->span, "'#if' expression nested too deeply");
        struct Leave {
            int& d;
            ~Leave() { --d; }
        } leave{depth};
        ++k;
        switch (t->kind) {
        case Tok::IntLit:
        case Tok::FloatLit: return literal(*t);
        case Tok::LParen: {
            auto v = expr(1);
            if (!v) return v;
            if (!cur() || cur()->kind != Tok::RParen)
                return fail(here(), "expected ')' in the '#if' expression");
            ++k;
            return v;
        }
        case Tok::Plus:
        case Tok::Minus:
        case Tok::Tilde:
        case Tok::Bang: {
            auto v = primary();
            if (!v) return v;
            if (t->kind == Tok::Minus) return wrap(-static_cast<int64_t>(*v));
            if (t->kind == Tok::Tilde) return ~*v;
            if (t->kind == Tok::Bang) return *v == 0 ? 1 : 0;
            return v;
        }
        case Tok::Ident:
            return fail(t->span, "'" + std::string(pp.spelling(*t)) +
                                     "' is not a macro: '#if' expressions use integers and macros only "
                                     "(GLSL: an undefined name is an error; test it with 'defined')");
        default:
            return fail(t->span, "unexpected '" + std::string(pp.spelling(*t)) + "' in the '#if' expression");
        }
    }

    std::optional<int32_t> expr(int min_prec) {
        auto lhs = primary();
        while (lhs && cur()) {
            const PPTok& op = *cur();
            const int p = precedence(op.kind);
            if (p == 0 || p < min_prec) break;
            ++k;
            auto rhs = expr(p + 1);
            if (!rhs) return rhs;
            const int64_t a = *lhs, b = *rhs;
            switch (op.kind) {
            case Tok::PipePipe: lhs = (a || b) ? 1 : 0; break;
            case Tok::AmpAmp: lhs = (a && b) ? 1 : 0; break;
            case Tok::Pipe: lhs = wrap(a | b); break;
            case Tok::Caret: lhs = wrap(a ^ b); break;
            case Tok::Amp: lhs = wrap(a & b); break;
            case Tok::EqEq: lhs = a == b; break;
            case Tok::BangEq: lhs = a != b; break;
            case Tok::Less: lhs = a < b; break;
            case Tok::Greater: lhs = a > b; break;
            case Tok::LessEq: lhs = a <= b; break;
            case Tok::GreaterEq: lhs = a >= b; break;
            case Tok::LessLess:
            case Tok::GreaterGreater:
                if (b < 0 || b > 31)
                    return fail(op.span, "shift by " + std::to_string(b) + " in '#if' (0 to 31)");
                lhs = op.kind == Tok::LessLess ? wrap(static_cast<int64_t>(static_cast<uint32_t>(a) << b))
                                               : wrap(a >> b);
                break;
            case Tok::Plus: lhs = wrap(a + b); break;
            case Tok::Minus: lhs = wrap(a - b); break;
            case Tok::Star: lhs = wrap(a * b); break;
            case Tok::Slash:
            case Tok::Percent:
                if (b == 0) return fail(op.span, "division by zero in '#if'");
                lhs = wrap(op.kind == Tok::Slash ? a / b : a % b);
                break;
            default: break;
            }
        }
        return lhs;
    }
};

} // namespace

std::optional<long long> Preprocessor::eval_if(std::vector<PPTok> toks, Span at) {
    // `defined X` / `defined(X)` first: their names must not expand
    std::vector<PPTok> pre;
    for (size_t k = 0; k < toks.size(); ++k) {
        if (toks[k].kind != Tok::Ident || spelling(toks[k]) != "defined") {
            pre.push_back(toks[k]);
            continue;
        }
        const Span d = toks[k].span;
        const bool paren = k + 1 < toks.size() && toks[k + 1].kind == Tok::LParen;
        const size_t n = k + (paren ? 2 : 1);
        auto is_name = [&](size_t j) {
            return j < toks.size() && (toks[j].kind == Tok::Ident || toks[j].kind >= Tok::KwMaterial);
        };
        if (!is_name(n) || (paren && (n + 1 >= toks.size() || toks[n + 1].kind != Tok::RParen))) {
            diags_.error(d, "'defined' needs a macro name: 'defined X' or 'defined(X)'");
            return std::nullopt;
        }
        pre.push_back(generated(Tok::IntLit, macros_.count(spelling(toks[n])) ? "1" : "0", d));
        k = n + (paren ? 1 : 0);
    }
    use_ = at;
    std::vector<PPTok> e = expand_list(std::move(pre));
    if (failed_) return std::nullopt;
    if (e.empty()) {
        diags_.error(at, "'" + std::string(sm_.text(at)) + "' needs an expression");
        return std::nullopt;
    }
    IfParser p{*this, e, at};
    auto v = p.expr(1);
    if (v && p.cur()) {
        diags_.error(p.cur()->span,
                     "unexpected '" + std::string(spelling(*p.cur())) + "' in the '#if' expression");
        return std::nullopt;
    }
    if (!v) return std::nullopt;
    return *v;
}

} // namespace lobe::pp
