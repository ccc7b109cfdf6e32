// Macro expansion, with C/GLSL semantics: a function-like macro's arguments are fully expanded
// before substitution (except next to '##'); the result is rescanned with the macro disabled, and
// a token naming a disabled macro is marked never to expand. Frames of rescanned bodies live on
// stack_ (no recursion); only argument pre-expansion recurses, bounded by kMaxMacroDepth.
#include <algorithm>

#include "lang/preprocess/preprocessor_impl.h"

namespace lobe::pp {

Macro* Preprocessor::find_macro(const PPTok& t) {
    if (t.noexpand || !(t.kind == Tok::Ident || t.kind >= Tok::KwMaterial)) return nullptr;
    auto it = macros_.find(spelling(t));
    return it == macros_.end() ? nullptr : &it->second;
}

std::vector<PPTok> Preprocessor::take_buffer() {
    if (spare_.empty()) return {};
    std::vector<PPTok> v = std::move(spare_.back());
    spare_.pop_back();
    v.clear();
    return v;
}

void Preprocessor::recycle(std::vector<PPTok>&& v) {
    if (spare_.size() < 256 && v.capacity() <= 4096) spare_.push_back(std::move(v));
}

PPTok Preprocessor::generated(Tok kind, std::string text, Span at) {
    generated_.push_back(std::move(text));
    return {kind, at, static_cast<uint32_t>(generated_.size() - 1), false};
}

void Preprocessor::fail_expansion(Span at, const std::string& why) {
    if (!failed_) diags_.error(at, why);
    failed_ = true;
    stack_.clear();
}

bool Preprocessor::over_budget(long long tokens) {
    produced_ += tokens;
    if (produced_ <= kMaxMacroTokens) return false;
    fail_expansion(use_, "macro expansion produces more than " + std::to_string(kMaxMacroTokens) +
                             " tokens in this file (docs/limits.md)");
    return true;
}

bool Preprocessor::expand_at_top(const PPTok& name) {
    Macro* m = find_macro(name);
    if (!m) return false;
    if (m->function_like) { // only a use when '(' follows
        const Token& next = raw_.tokens[pos_];
        if (next.kind != Tok::LParen) return false;
    }
    use_ = name.span;
    raw_ok_ = true;
    PPTok t = name;
    std::vector<PPTok> out;
    if (try_expand(t)) drain(out, 0);
    raw_ok_ = false;
    if (failed_) out_.push_back({Tok::Error, use_}); // the parser stops the statement without an error
    if (failed_ || out.empty()) return true;
    // the expansion's text, one token per space, in a file of its own that stands for the use
    std::string text;
    std::vector<std::pair<uint32_t, uint32_t>> at;
    for (const PPTok& p : out) {
        if (!text.empty()) text += ' ';
        const uint32_t b = static_cast<uint32_t>(text.size());
        text += spelling(p);
        at.emplace_back(b, static_cast<uint32_t>(text.size()));
    }
    const uint32_t f = sm_.add_expansion(std::move(text), {use_, m->name, m->name_span});
    if (out_.capacity() < out_.size() + out.size()) // geometric: many small expansions stay linear
        out_.reserve(std::max(2 * out_.capacity(), out_.size() + out.size()));
    for (size_t k = 0; k < out.size(); ++k) out_.push_back({out[k].kind, {f, at[k].first, at[k].second}});
    return true;
}

std::vector<PPTok> Preprocessor::expand_list(std::vector<PPTok> toks) {
    if (failed_) return {};
    if (++depth_ > kMaxMacroDepth) {
        fail_expansion(use_, "macro expansion nested more than " + std::to_string(kMaxMacroDepth) +
                                 " levels deep (docs/limits.md)");
        --depth_;
        return {};
    }
    std::vector<Frame> saved = std::move(stack_);
    const bool saved_raw = raw_ok_;
    stack_.clear();
    raw_ok_ = false;
    stack_.push_back({std::move(toks), 0, nullptr});
    std::vector<PPTok> out;
    drain(out, 0);
    if (!failed_) stack_ = std::move(saved);
    raw_ok_ = saved_raw;
    --depth_;
    return out;
}

void Preprocessor::drain(std::vector<PPTok>& out, size_t base) {
    PPTok t;
    while (!failed_ && next_token(t, base, false))
        if (!try_expand(t)) out.push_back(t);
}

// The next token of the frames above `base` (popping finished ones, which enables their macros
// again), or, for a macro's arguments where they may come from the file, the file's next token.
bool Preprocessor::next_token(PPTok& t, size_t base, bool for_args) {
    while (stack_.size() > base && stack_.back().pos >= stack_.back().toks.size()) {
        if (stack_.back().macro) stack_.back().macro->disabled = false;
        recycle(std::move(stack_.back().toks));
        stack_.pop_back();
    }
    if (stack_.size() > base) {
        t = stack_.back().toks[stack_.back().pos++];
        return true;
    }
    if (!for_args || !raw_ok_ || base != 0) return false;
    const Token& r = raw_.tokens[pos_];
    if (r.kind == Tok::Eof || r.kind == Tok::Directive) return false;
    ++pos_;
    use_.end = r.span.end;
    t = {r.kind, r.span};
    return true;
}

const PPTok* Preprocessor::peek_token(size_t base) const {
    for (size_t k = stack_.size(); k > base; --k)
        if (stack_[k - 1].pos < stack_[k - 1].toks.size()) return &stack_[k - 1].toks[stack_[k - 1].pos];
    if (!raw_ok_ || base != 0) return nullptr;
    static thread_local PPTok peeked;
    peeked = {raw_.tokens[pos_].kind, raw_.tokens[pos_].span};
    return peeked.kind == Tok::Directive ? nullptr : &peeked;
}

// Expands t if it names an enabled macro (for a function-like one, followed by '('): its body goes
// on the stack. A disabled macro's name is marked never to expand. False: t stays as it is.
bool Preprocessor::try_expand(PPTok& t) {
    Macro* m = find_macro(t);
    if (!m) return false;
    if (m->disabled) {
        t.noexpand = true;
        return false;
    }
    const size_t base = 0;
    std::vector<PPTok> body; // substitute's buffer (or one token)
    if (m->builtin != Builtin::None) {
        long long v = m->builtin == Builtin::File ? source_
                      : m->builtin == Builtin::Version
                          ? version_
                          : sm_.presumed_line(use_.file, sm_.line_col(use_.file, use_.begin).line);
        body.push_back(generated(Tok::IntLit, std::to_string(v), t.span));
    } else if (m->function_like) {
        const PPTok* next = peek_token(base);
        if (!next || next->kind != Tok::LParen) return false;
        std::vector<std::vector<PPTok>> args;
        const PPTok name = t;
        if (!collect_args(*m, name, base, args)) { // reported: the parser stops at an Error token
            stack_.push_back({{PPTok{Tok::Error, name.span}}, 0, nullptr});
            return true;
        }
        body = substitute(*m, name, args);
    } else {
        body = substitute(*m, t, {});
    }
    if (failed_) return true;
    if (over_budget(static_cast<long long>(body.size()))) return true;
    if (stack_.size() >= static_cast<size_t>(kMaxMacroDepth)) {
        fail_expansion(use_, "macro expansion nested more than " + std::to_string(kMaxMacroDepth) +
                                 " levels deep (docs/limits.md)");
        return true;
    }
    if (m->builtin == Builtin::None) m->disabled = true;
    stack_.push_back({std::move(body), 0, m->builtin == Builtin::None ? m : nullptr});
    return true;
}

bool Preprocessor::collect_args(const Macro& m, const PPTok& name, size_t base,
                                std::vector<std::vector<PPTok>>& args) {
    PPTok t;
    next_token(t, base, true); // '('
    std::vector<PPTok> cur;
    int depth = 0;
    for (;;) {
        if (!next_token(t, base, true)) {
            Diagnostic& d = diags_.error(name.span, "unterminated call of macro '" + m.name +
                                                        "': its ')' is missing before the end of the " +
                                                        (raw_ok_ ? "file or a directive" : "expansion"));
            Diagnostics::note(d, m.name_span, "the macro is defined here");
            return false;
        }
        if (t.kind == Tok::LParen) ++depth;
        if (t.kind == Tok::RParen && depth-- == 0) break;
        if (t.kind == Tok::Comma && depth == 0) {
            args.push_back(std::move(cur));
            cur.clear();
            continue;
        }
        cur.push_back(t);
        if (over_budget(1)) return false; // arguments are copied too: counted, so work stays linear
    }
    args.push_back(std::move(cur));
    if (m.params.empty() && args.size() == 1 && args[0].empty()) args.clear();
    if (args.size() != m.params.size()) {
        Diagnostic& d = diags_.error(
            name.span, "macro '" + m.name + "' takes " + std::to_string(m.params.size()) + " argument" +
                           (m.params.size() == 1 ? "" : "s") + ", " + std::to_string(args.size()) + " given");
        Diagnostics::note(d, m.name_span, "the macro is defined here");
        return false;
    }
    return true;
}

std::vector<PPTok> Preprocessor::substitute(const Macro& m, const PPTok& name,
                                            const std::vector<std::vector<PPTok>>& args) {
    auto param_of = [&](const PPTok& t) -> int {
        if (t.kind != Tok::Ident) return -1;
        for (size_t k = 0; k < m.params.size(); ++k)
            if (spelling(t) == m.params[k]) return static_cast<int>(k);
        return -1;
    };
    std::vector<std::optional<std::vector<PPTok>>> expanded(args.size());
    std::vector<PPTok> out = take_buffer();
    const auto& body = m.body;
    for (size_t k = 0; k < body.size() && !failed_; ++k) {
        if (body[k].kind == Tok::HashHash) { // `a ## b`: the operands unexpanded, glued into one token
            ++k;
            const int p = param_of(body[k]);
            std::vector<PPTok> right = p >= 0 ? args[static_cast<size_t>(p)] : std::vector<PPTok>{body[k]};
            if (right.empty()) continue;
            if (out.empty()) {
                out = right;
                continue;
            }
            if (!paste(out, right[0], name)) return {};
            out.insert(out.end(), right.begin() + 1, right.end());
            continue;
        }
        const int p = param_of(body[k]);
        if (p < 0) {
            out.push_back(body[k]);
            continue;
        }
        const auto& arg = args[static_cast<size_t>(p)];
        if (k + 1 < body.size() && body[k + 1].kind == Tok::HashHash) {
            out.insert(out.end(), arg.begin(), arg.end());
            continue;
        }
        auto& e = expanded[static_cast<size_t>(p)];
        if (!e) e = expand_list(arg);
        out.insert(out.end(), e->begin(), e->end());
    }
    return out;
}

// Replaces out.back() by it glued to `right`: one token, or an error at the macro use.
bool Preprocessor::paste(std::vector<PPTok>& out, const PPTok& right, const PPTok& at) {
    const std::string text = std::string(spelling(out.back())) + std::string(spelling(right));
    Diagnostics scratch(sm_);
    generated_.push_back(text);
    const uint32_t f = sm_.add(sm_.file(file_).name, text);
    LexResult r = lex(sm_, f, scratch);
    if (scratch.has_errors() || r.tokens.size() != 2 || r.tokens[0].kind == Tok::Directive) {
        fail_expansion(at.span, "pasting '" + std::string(spelling(out.back())) + "' and '" +
                                    std::string(spelling(right)) + "' with '##' does not give one token");
        return false;
    }
    out.back() = {r.tokens[0].kind, at.span, static_cast<uint32_t>(generated_.size() - 1), false};
    return true;
}

} // namespace lobe::pp
