// The preprocessor's driver and its directives: the file's tokens in order, each Directive token
// read here, conditional groups kept on a stack, every other token expanded (expand.cpp) or passed on.
#include <cctype>

#include "lang/preprocess/preprocessor_impl.h"

namespace lobe {
namespace pp {

namespace {
bool is_name(const PPTok& t) {
    return t.kind == Tok::Ident || t.kind >= Tok::KwMaterial;
}
// The GLSL versions #version accepts (GLSL ES 1.00-3.20, GLSL 1.10-4.60).
bool known_version(long long v) {
    for (long long k : {100, 110, 120, 130, 140, 150, 300, 310, 320, 330, 400, 410, 420, 430, 440, 450, 460})
        if (v == k) return true;
    return false;
}
} // namespace

Preprocessor::Preprocessor(SourceManager& sm, uint32_t file, Diagnostics& diags)
    : sm_(sm), file_(file), diags_(diags), raw_(lex(sm, file, diags)) {
    static_assert(std::size(kPredefinedMacros) == 3, "one Builtin per predefined macro");
    const Builtin kinds[] = {Builtin::Line, Builtin::File, Builtin::Version}; // kPredefinedMacros' order
    for (size_t k = 0; k < std::size(kPredefinedMacros); ++k) {
        const std::string name(kPredefinedMacros[k]);
        macros_[name] = Macro{name, {}, false, {}, {}, kinds[k], false};
    }
}

LexResult Preprocessor::run() {
    const auto& toks = raw_.tokens;
    for (pos_ = 0; pos_ < toks.size() && toks[pos_].kind != Tok::Eof;) {
        const Token t = toks[pos_++];
        if (t.kind == Tok::Directive) {
            directive(t);
            seen_token_ = true;
            continue;
        }
        seen_token_ = true;
        if (skipping()) continue;
        PPTok p{t.kind, t.span};
        if (failed_) { // a limit was hit (reported): a later macro use stops its statement silently
            out_.push_back(find_macro(p) ? Token{Tok::Error, t.span} : t);
            continue;
        }
        if (!expand_at_top(p)) out_.push_back(t);
    }
    for (const CondGroup& g : conds_)
        diags_.error(g.at, "unterminated conditional: this '#if' has no '#endif'");
    out_.push_back(toks.back());
    LexResult r;
    r.tokens = std::move(out_);
    r.comments = std::move(raw_.comments);
    return r;
}

std::vector<PPTok> Preprocessor::lex_rest(Span rest) {
    LexResult r = lex_range(sm_, file_, rest.begin, rest.end, diags_);
    std::vector<PPTok> out;
    for (const Token& t : r.tokens)
        if (t.kind != Tok::Eof) out.push_back({t.kind, t.span});
    return out;
}

void Preprocessor::directive(const Token& t) {
    const std::string_view text = sm_.text(t.span);
    // the name: '#', white space, then letters (read by hand: a skipped group's directives need not lex)
    size_t b = 1;
    while (b < text.size() && (text[b] == ' ' || text[b] == '\t')) ++b;
    size_t e = b;
    while (e < text.size() && (std::isalnum(static_cast<unsigned char>(text[e])) || text[e] == '_')) ++e;
    const std::string name(text.substr(b, e - b));
    const Span at{t.span.file, t.span.begin, t.span.begin + static_cast<uint32_t>(e)};
    const Span rest{t.span.file, t.span.begin + static_cast<uint32_t>(e), t.span.end};
    if (name == "if" || name == "ifdef" || name == "ifndef" || name == "elif" || name == "else" ||
        name == "endif")
        return conditional(name, at, rest, !skipping());
    if (skipping()) return;
    if (name.empty()) {
        if (e < text.size() && !std::isspace(static_cast<unsigned char>(text[e])))
            diags_.error(at, "expected a directive name after '#'");
        return; // `#` alone: the null directive
    }
    if (name == "version") return version_directive(at, lex_rest(rest));
    if (name == "define") return define(at, lex_rest(rest));
    if (name == "undef") {
        auto toks = lex_rest(rest);
        if (toks.empty() || !is_name(toks[0])) return void(diags_.error(at, "'#undef' needs a macro name"));
        if (toks.size() > 1)
            diags_.error(toks[1].span, "extra tokens after '#undef " + std::string(spelling(toks[0])) + "'");
        auto it = macros_.find(spelling(toks[0]));
        if (it != macros_.end() && it->second.builtin != Builtin::None)
            return void(
                diags_.error(toks[0].span, "'" + it->first + "' is predefined and cannot be undefined"));
        if (it != macros_.end()) macros_.erase(it);
        return;
    }
    if (name == "line") return line_directive(at, lex_rest(rest));
    if (name == "error") {
        std::string msg(sm_.text(rest));
        size_t s = msg.find_first_not_of(" \t"), z = msg.find_last_not_of(" \t");
        msg = s == std::string::npos ? "" : msg.substr(s, z - s + 1);
        diags_.error(t.span, "#error" + (msg.empty() ? std::string() : " " + msg));
        return;
    }
    if (name == "pragma" || name == "extension") return; // accepted and ignored (docs/language.md)
    // every name of kDirectives is handled above; a near miss gets a suggestion
    std::vector<std::string> names(std::begin(kDirectives), std::end(kDirectives));
    const std::string best = closest_match(name, names);
    Diagnostic& d = diags_.error(at, "unknown preprocessor directive '#" + name + "'");
    if (!best.empty()) Diagnostics::note(d, at, "did you mean '#" + best + "'?");
}

void Preprocessor::version_directive(Span at, const std::vector<PPTok>& toks) {
    if (seen_token_) {
        diags_.error(at,
                     "'#version' must come first in the file (only comments and white space may precede it)");
        return;
    }
    long long v = -1;
    if (!toks.empty() && toks[0].kind == Tok::IntLit) v = std::atoll(std::string(spelling(toks[0])).c_str());
    if (v < 0) return void(diags_.error(at, "'#version' needs a version number"));
    if (!known_version(v))
        return void(diags_.error(toks[0].span, "unknown GLSL version " + std::to_string(v)));
    size_t n = 1;
    if (toks.size() > 1 &&
        (spelling(toks[1]) == "es" || spelling(toks[1]) == "core" || spelling(toks[1]) == "compatibility"))
        n = 2;
    if (toks.size() > n) diags_.error(toks[n].span, "extra tokens after '#version'");
    version_ = v;
}

void Preprocessor::define(Span at, const std::vector<PPTok>& toks) {
    if (toks.empty() || !is_name(toks[0])) return void(diags_.error(at, "'#define' needs a macro name"));
    const PPTok& n = toks[0];
    const std::string name(spelling(n));
    if (name == "defined") return void(diags_.error(n.span, "'defined' cannot be used as a macro name"));
    if (name.rfind("GL_", 0) == 0)
        return void(diags_.error(n.span, "macro names beginning with 'GL_' are reserved (GLSL)"));
    Macro m;
    m.name = name;
    m.name_span = n.span;
    size_t k = 1;
    // function-like: '(' right after the name, with no space between
    if (toks.size() > 1 && toks[1].kind == Tok::LParen && toks[1].span.begin == n.span.end) {
        m.function_like = true;
        k = 2;
        if (k < toks.size() && toks[k].kind == Tok::RParen) {
            ++k;
        } else {
            for (;;) {
                if (k >= toks.size() || toks[k].kind != Tok::Ident)
                    return void(
                        diags_.error(k < toks.size() ? toks[k].span : n.span,
                                     "expected a parameter name in the definition of macro '" + name + "'"));
                std::string p(spelling(toks[k]));
                for (const auto& q : m.params)
                    if (q == p)
                        return void(diags_.error(toks[k].span,
                                                 "duplicate parameter '" + p + "' of macro '" + name + "'"));
                m.params.push_back(p);
                ++k;
                if (k < toks.size() && toks[k].kind == Tok::Comma) {
                    ++k;
                    continue;
                }
                if (k < toks.size() && toks[k].kind == Tok::RParen) {
                    ++k;
                    break;
                }
                return void(diags_.error(k < toks.size() ? toks[k].span : n.span,
                                         "expected ',' or ')' in the parameters of macro '" + name + "'"));
            }
        }
    }
    m.body.assign(toks.begin() + static_cast<long>(k), toks.end());
    for (size_t j = 0; j < m.body.size(); ++j) {
        if (m.body[j].kind == Tok::Hash)
            return void(diags_.error(m.body[j].span, "'#' (stringizing) is not part of GLSL"));
        if (m.body[j].kind == Tok::HashHash && (j == 0 || j + 1 == m.body.size()))
            return void(diags_.error(m.body[j].span, "'##' cannot be at either end of a macro body"));
    }
    auto it = macros_.find(name);
    if (it != macros_.end()) {
        const Macro& old = it->second;
        if (old.builtin != Builtin::None)
            return void(diags_.error(n.span, "'" + name + "' is predefined and cannot be redefined"));
        bool same = old.function_like == m.function_like && old.params == m.params &&
                    old.body.size() == m.body.size();
        for (size_t j = 0; same && j < m.body.size(); ++j)
            same = spelling(old.body[j]) == spelling(m.body[j]);
        if (!same) {
            Diagnostic& d = diags_.error(n.span, "macro '" + name + "' redefined with a different body");
            Diagnostics::note(d, old.name_span, "the previous definition is here");
        }
        return;
    }
    macros_[name] = std::move(m);
}

void Preprocessor::conditional(std::string_view name, Span at, Span rest, bool active_region) {
    auto no_extra = [&](const std::vector<PPTok>& toks, size_t n) {
        if (toks.size() > n) diags_.error(toks[n].span, "extra tokens after '#" + std::string(name) + "'");
    };
    auto evaluate = [&]() -> bool {
        auto v = eval_if(lex_rest(rest), at);
        return v && *v != 0;
    };
    if (name == "if" || name == "ifdef" || name == "ifndef") {
        CondGroup g;
        g.at = at;
        g.parent_active = active_region;
        if (!active_region) {
            g.taken = true; // no branch of a skipped group is taken
        } else if (name == "if") {
            g.active = g.taken = evaluate();
        } else {
            auto toks = lex_rest(rest);
            if (toks.empty() || !is_name(toks[0])) {
                diags_.error(at, "'#" + std::string(name) + "' needs a macro name");
            } else {
                no_extra(toks, 1);
                bool defined = macros_.count(spelling(toks[0])) > 0;
                g.active = g.taken = (name == "ifdef") == defined;
            }
        }
        conds_.push_back(g);
        return;
    }
    if (conds_.empty()) return void(diags_.error(at, "'#" + std::string(name) + "' without '#if'"));
    CondGroup& g = conds_.back();
    if (name == "endif") {
        if (g.parent_active) no_extra(lex_rest(rest), 0);
        conds_.pop_back();
        return;
    }
    if (g.seen_else) {
        Diagnostic& d = diags_.error(at, "'#" + std::string(name) + "' after '#else'");
        Diagnostics::note(d, g.else_at, "the '#else' is here");
        g.active = false;
        return;
    }
    if (name == "else") {
        if (g.parent_active) no_extra(lex_rest(rest), 0);
        g.seen_else = true;
        g.else_at = at;
        g.active = g.parent_active && !g.taken;
        g.taken = true;
        return;
    }
    // #elif: its expression is read only when no earlier branch was taken
    g.active = false;
    if (g.parent_active && !g.taken) {
        const bool v = evaluate();
        conds_.back().active = conds_.back().taken = v;
    }
}

void Preprocessor::line_directive(Span at, std::vector<PPTok> toks) {
    use_ = at;
    toks = expand_list(std::move(toks));
    auto number = [&](const PPTok& t, long long& v) {
        if (t.kind != Tok::IntLit) return false;
        v = std::strtoll(std::string(spelling(t)).c_str(), nullptr, 0);
        return v >= 0 && v <= 0x7fffffff;
    };
    long long line = 0, source = source_;
    if (toks.empty() || !number(toks[0], line) || (toks.size() > 1 && !number(toks[1], source)) ||
        toks.size() > 2)
        return void(diags_.error(at, "'#line' needs a line number and an optional source number (integers)"));
    const uint32_t physical = sm_.line_col(file_, at.begin).line;
    sm_.set_line(file_, physical, static_cast<uint32_t>(line));
    source_ = source;
}

} // namespace pp

LexResult preprocess(SourceManager& sm, uint32_t file, Diagnostics& diags) {
    pp::Preprocessor p(sm, file, diags);
    return p.run();
}

} // namespace lobe
