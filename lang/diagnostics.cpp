#include "lang/diagnostics.h"

#include <algorithm>
#include <ostream>
#include <sstream>

namespace lobe {

Diagnostic& Diagnostics::error(Span s, std::string msg) {
    if (errors_ >= kMaxErrors) {
        sink_ = {};
        return sink_;
    }
    ++errors_;
    diags_.push_back({Severity::Error, s, std::move(msg), {}});
    return diags_.back();
}

Diagnostic& Diagnostics::warning(Span s, std::string msg) {
    ++warnings_;
    diags_.push_back({Severity::Warning, s, std::move(msg), {}});
    return diags_.back();
}

void Diagnostics::note(Diagnostic& d, Span s, std::string msg) {
    d.notes.push_back({Severity::Note, s, std::move(msg), {}});
}

static const char* severity_name(Severity s) {
    switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
    }
    return "?";
}

namespace {
// Source excerpts: lines longer than kMaxExcerpt columns are cut to that many, starting
// kExcerptLead columns before the caret.
constexpr size_t kMaxExcerpt = 160;
constexpr uint32_t kExcerptLead = 60;
} // namespace

void Diagnostics::render_one(std::ostream& out, const Diagnostic& d, bool color) const {
    const char* bold = color ? "\033[1m" : "";
    const char* reset = color ? "\033[0m" : "";
    const char* sev_color = !color                            ? ""
                            : d.severity == Severity::Error   ? "\033[1;31m"
                            : d.severity == Severity::Warning ? "\033[1;35m"
                                                              : "\033[1;36m";
    if (!d.span.valid()) {
        // A note without a location (a builtin candidate, a general hint) continues the diagnostic
        // above it; errors without a location come from the tool itself.
        if (d.severity != Severity::Note) out << bold << "lobe: " << reset;
        out << sev_color << severity_name(d.severity) << ": " << reset << d.message << "\n";
        return;
    }
    const Span span = sm_.resolve(d.span); // a macro expansion's token: its use in the user's file
    const SourceFile& f = sm_.file(span.file);
    LineCol lc = sm_.line_col(span.file, span.begin);
    const int64_t shown = sm_.presumed_line(span.file, lc.line); // after `#line`
    out << bold << f.name << ":" << shown << ":" << lc.col << ": " << reset << sev_color
        << severity_name(d.severity) << ": " << reset << bold << d.message << reset << "\n";
    std::string_view line = sm_.line_text(span.file, lc.line);
    std::string num = std::to_string(shown);
    std::string gutter(num.size(), ' ');
    uint32_t col0 = lc.col - 1;
    uint32_t len = span.end > span.begin ? span.end - span.begin : 1;
    // A very long line (generated or minified code, a hostile input) is shown as a window around
    // the caret, with "..." where it was cut, and the marks stop at the window's end.
    std::string_view before_cut, after_cut;
    if (line.size() > kMaxExcerpt) {
        const uint32_t from = col0 > kExcerptLead ? col0 - kExcerptLead : 0;
        const std::string_view window = line.substr(std::min<size_t>(from, line.size()), kMaxExcerpt);
        if (from > 0) before_cut = "...";
        if (from + window.size() < line.size()) after_cut = "...";
        col0 = col0 - from + static_cast<uint32_t>(before_cut.size());
        line = window;
    }
    out << " " << num << " | " << before_cut << line << after_cut << "\n";
    // The caret line reproduces tabs so it lines up in any terminal.
    std::string marks(before_cut.size(), ' ');
    for (uint32_t i = static_cast<uint32_t>(before_cut.size());
         i < col0 && i - before_cut.size() < line.size(); ++i)
        marks += line[i - before_cut.size()] == '\t' ? '\t' : ' ';
    const uint32_t shown_end = static_cast<uint32_t>(before_cut.size() + line.size());
    uint32_t room = shown_end > col0 ? shown_end - col0 : 1;
    len = std::max<uint32_t>(1, std::min(len, room));
    marks += '^';
    marks += std::string(len - 1, '~');
    out << " " << gutter << " | " << (color ? "\033[1;32m" : "") << marks << reset << "\n";
}

void Diagnostics::render(std::ostream& out, bool color) const {
    for (const auto& d : diags_) {
        render_one(out, d, color);
        for (const auto& n : d.notes) render_one(out, n, color);
        if (d.span.valid() && sm_.file(d.span.file).origin.use.valid())
            render_one(out, expansion_note(d.span), color);
    }
    if (errors_ >= kMaxErrors) out << "lobe: too many errors; stopping after " << kMaxErrors << "\n";
}

Diagnostic Diagnostics::expansion_note(Span s) const {
    const ExpansionOrigin& o = sm_.file(s.file).origin;
    if (!o.definition.valid())
        return {Severity::Note, {}, "in expansion of the predefined macro '" + o.macro + "'", {}};
    const Span def = sm_.resolve(o.definition);
    const LineCol lc = sm_.line_col(def.file, def.begin);
    return {Severity::Note,
            def,
            "in expansion of macro '" + o.macro + "' defined at " + sm_.file(def.file).name + ":" +
                std::to_string(sm_.presumed_line(def.file, lc.line)) + ":" + std::to_string(lc.col),
            {}};
}

std::string Diagnostics::render_to_string() const {
    std::ostringstream s;
    render(s);
    return s.str();
}

// Optimal string alignment distance: insertions, deletions, substitutions and adjacent transpositions
// ("nromalize" is one edit from "normalize"), in three rolling rows.
static size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<size_t> rows(3 * (b.size() + 1));
    size_t* prev2 = rows.data();
    size_t* prev = prev2 + b.size() + 1;
    size_t* cur = prev + b.size() + 1;
    for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                cur[j] = std::min(cur[j], prev2[j - 2] + 1);
        }
        std::swap(prev2, prev);
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

static bool same_ignoring_case(std::string_view a, std::string_view b) {
    auto low = [](char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; };
    if (a.size() != b.size()) return false;
    for (size_t k = 0; k < a.size(); ++k)
        if (low(a[k]) != low(b[k])) return false;
    return true;
}

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
    const size_t limit = std::max<size_t>(1, word.size() / 3);
    std::string best;
    size_t best_d = limit + 1;
    for (const auto& c : candidates) {
        // the distance is at least the difference in length: such a candidate cannot be chosen
        // (a case slip has the same length)
        if ((c.size() > word.size() ? c.size() - word.size() : word.size() - c.size()) > limit) continue;
        if (c == word) continue;
        if (same_ignoring_case(c, word)) return c; // a case slip ('n' for 'N') beats any typo
        size_t d = edit_distance(word, c);
        // a candidate sharing no character position with the word is no suggestion ('k' -> 'B')
        if (d >= word.size() || d >= c.size()) continue;
        if (d < best_d || (d == best_d && c < best)) best = c, best_d = d;
    }
    return best;
}

} // namespace lobe
