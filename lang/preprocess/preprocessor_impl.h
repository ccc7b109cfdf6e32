// Internal to the preprocessor: its state, split over directives.cpp (directives, conditional
// groups), expand.cpp (macro expansion) and if_expr.cpp (#if expressions).
#pragma once
#include <functional>
#include <string_view>
#include <unordered_map>
#include <optional>
#include <string>
#include <vector>

#include "lang/preprocessor.h"

namespace lobe::pp {

struct PPTok {
    Tok kind = Tok::Eof;
    Span span;             // where it is spelled: the file, a #define, or a generated token's use
    uint32_t gen = 0;      // nonzero: spelled by generated_[gen] (__LINE__, #if's defined)
    bool noexpand = false; // named a macro while that macro was being expanded: never expands
};

enum class Builtin { None, Line, File, Version };

struct Macro {
    std::string name;
    Span name_span;
    bool function_like = false;
    std::vector<std::string> params;
    std::vector<PPTok> body;
    Builtin builtin = Builtin::None;
    bool disabled = false; // its expansion is being rescanned
};

struct Frame { // a macro's substituted body, being rescanned
    std::vector<PPTok> toks;
    size_t pos = 0;
    Macro* macro = nullptr;
};

struct CondGroup { // one #if ... #endif
    Span at;
    bool parent_active = true;
    bool active = false;
    bool taken = false; // a branch of this group was chosen
    bool seen_else = false;
    Span else_at;
};

class Preprocessor {
  public:
    Preprocessor(SourceManager& sm, uint32_t file, Diagnostics& diags);
    LexResult run();

    // ---- directives (directives.cpp) ----
    void directive(const Token& t);
    void define(Span at, const std::vector<PPTok>& toks);
    void conditional(std::string_view name, Span at, Span rest, bool active_region);
    void line_directive(Span at, std::vector<PPTok> toks);
    void version_directive(Span at, const std::vector<PPTok>& toks);
    std::vector<PPTok> lex_rest(Span rest);
    bool skipping() const { return !conds_.empty() && !conds_.back().active; }

    // ---- expansion (expand.cpp) ----
    // A macro named by a token of the file: its expansion goes to out_ (false: not a macro use).
    bool expand_at_top(const PPTok& name);
    // Every macro in `toks` expanded (an argument, a #if or #line expression).
    std::vector<PPTok> expand_list(std::vector<PPTok> toks);
    bool try_expand(PPTok& t);
    void drain(std::vector<PPTok>& out, size_t base);
    bool next_token(PPTok& t, size_t base, bool for_args);
    const PPTok* peek_token(size_t base) const;
    bool collect_args(const Macro& m, const PPTok& name, size_t base, std::vector<std::vector<PPTok>>& args);
    std::vector<PPTok> substitute(const Macro& m, const PPTok& name,
                                  const std::vector<std::vector<PPTok>>& args);
    bool paste(std::vector<PPTok>& out, const PPTok& right, const PPTok& at);
    PPTok generated(Tok kind, std::string text, Span at);
    void fail_expansion(Span at, const std::string& why);
    bool over_budget(long long tokens); // counts tokens into produced_; true (reported) past the limit
    Macro* find_macro(const PPTok& t);
    // Token buffers of finished frames, kept for the next bodies: a chain of small macros otherwise
    // costs an allocation and a free per expansion, most of the expander's time.
    std::vector<PPTok> take_buffer();
    void recycle(std::vector<PPTok>&& v);
    std::string_view spelling(const PPTok& t) const {
        return t.gen ? std::string_view(generated_[t.gen]) : sm_.text(t.span);
    }

    // ---- #if expressions (if_expr.cpp) ----
    std::optional<long long> eval_if(std::vector<PPTok> toks, Span at);

    SourceManager& sm_;
    uint32_t file_;
    Diagnostics& diags_;
    LexResult raw_;
    size_t pos_ = 0; // in raw_.tokens
    std::vector<Token> out_;
    // by name; looked up for every identifier the expander sees (a hash, not a chain of compares)
    struct NameHash {
        using is_transparent = void;
        size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
    };
    std::unordered_map<std::string, Macro, NameHash, std::equal_to<>> macros_;
    std::vector<CondGroup> conds_;
    std::vector<Frame> stack_;
    std::vector<std::vector<PPTok>> spare_; // recycled token buffers (take_buffer)
    std::vector<std::string> generated_{std::string()};
    bool raw_ok_ = false;     // arguments may be read from the file's tokens (a top-level expansion)
    Span use_;                // the top-level macro use being expanded (its end grows with arguments)
    long long produced_ = 0;  // tokens expansion produced in this file (kMaxMacroTokens)
    int depth_ = 0;           // nested expand_list calls
    bool failed_ = false;     // a limit was hit: the rest of the file is not expanded
    bool seen_token_ = false; // a token or directive came before (for #version)
    long long version_ = 450;
    long long source_ = 0; // #line's source number, __FILE__
};

} // namespace lobe::pp
