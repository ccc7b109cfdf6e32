// Diagnostics: collected while compiling, rendered as
//   file:line:col: error: message
//      3 |     vec3 H = nromalize(L + V);
//        |              ^~~~~~~~~
// followed by notes. Errors are capped so a broken file cannot flood the terminal.
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

#include "lang/source.h"

namespace lobe {

enum class Severity { Error, Warning, Note };

struct Diagnostic {
    Severity severity = Severity::Error;
    Span span;
    std::string message;
    std::vector<Diagnostic> notes;
};

class Diagnostics {
  public:
    explicit Diagnostics(const SourceManager& sm) : sm_(sm) {}
    Diagnostic& error(Span s, std::string msg);
    Diagnostic& warning(Span s, std::string msg);
    static void note(Diagnostic& d, Span s, std::string msg);

    bool has_errors() const { return errors_ > 0; }
    int error_count() const { return errors_; }
    int warning_count() const { return warnings_; }
    bool too_many() const { return errors_ >= kMaxErrors; }
    const std::vector<Diagnostic>& all() const { return diags_; }

    void render(std::ostream& out, bool color = false) const;
    std::string render_to_string() const;
    void clear() { diags_.clear(), errors_ = warnings_ = 0; }

    static constexpr int kMaxErrors = 50;

  private:
    void render_one(std::ostream& out, const Diagnostic& d, bool color) const;
    // "in expansion of macro 'X' defined at file:line:col", at the use: after a diagnostic whose
    // location is a token from a macro expansion
    Diagnostic expansion_note(Span s) const;
    const SourceManager& sm_;
    std::vector<Diagnostic> diags_;
    Diagnostic sink_; // receives diagnostics past the cap
    int errors_ = 0, warnings_ = 0;
};

// "did you mean" support: the closest candidate within a small edit distance, or "".
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

} // namespace lobe
