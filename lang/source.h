// Source files and locations. Every location is (file, byte offset range); line and column are
// computed on demand from a per-file line table, so tokens and AST nodes stay small.
#pragma once
#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

namespace lobe {

struct Span {
    uint32_t file = 0;  // index into SourceManager; 0 = no location
    uint32_t begin = 0; // byte offsets [begin, end)
    uint32_t end = 0;
    bool valid() const { return file != 0; }
    static Span join(Span a, Span b) {
        if (a.valid() && b.file != a.file) return a; // a macro expansion's tokens live in their own file
        return a.valid() ? Span{a.file, a.begin, b.end > a.end ? b.end : a.end} : b;
    }
};

struct LineCol {
    uint32_t line = 0; // 1-based
    uint32_t col = 0;  // 1-based, in bytes
};

// A piece of generated text and where it came from: [begin, end) of the generated file shows as
// the original file's text from `orig` on, byte for byte when `verbatim`, else as the point `orig`.
struct SourceSegment {
    uint32_t begin = 0, end = 0;
    uint32_t orig = 0;
    bool verbatim = false;
};

// Where the tokens of a macro expansion come from (lang/preprocessor.h): they are spelled in a file
// of their own, which diagnostics show at `use` in the user's file.
struct ExpansionOrigin {
    Span use;          // the macro's name through its closing ')' in the file that uses it
    std::string macro; // the macro expanded there
    Span definition;   // its name in its #define
};

struct SourceFile {
    std::string name; // as shown in diagnostics
    std::string text;
    std::vector<uint32_t> line_starts;
    // A generated file (the lobe text of an imported .brdf) shows its locations in another file:
    // line, column and source line are those of `shown_in` at the position `map` gives.
    uint32_t shown_in = 0;
    std::vector<SourceSegment> map; // sorted by begin; an offset before the first maps to 0
    ExpansionOrigin origin; // origin.use is valid for a macro expansion's text
    // `#line N`: from physical line `from` on, line numbers shown are shifted by `delta`
    struct LineShift {
        uint32_t from;
        int64_t delta;
    };
    std::vector<LineShift> line_shifts; // in increasing `from`
};

class SourceManager {
  public:
    SourceManager();
    uint32_t add(std::string name, std::string text); // returns the file id (>= 1)
    // A generated file whose locations show in file `shown_in` through `map` (SourceFile).
    uint32_t add_generated(std::string name, std::string text, uint32_t shown_in,
                           std::vector<SourceSegment> map);
    // The text of a macro expansion (named like the file that uses it).
    uint32_t add_expansion(std::string text, ExpansionOrigin origin);
    // `#line N`: the physical line after `physical_line` is shown as N.
    void set_line(uint32_t file, uint32_t physical_line, uint32_t n);
    const SourceFile& file(uint32_t id) const { return files_[id]; }
    size_t count() const { return files_.size() - 1; }
    // A location in an expansion's text stands for its use in the user's file: line_col and
    // line_text of an expansion file answer for that use; resolve maps the span itself. A generated
    // file (add_generated) answers for the file it shows in.
    LineCol line_col(uint32_t file, uint32_t offset) const;
    std::string_view line_text(uint32_t file, uint32_t line) const; // without the newline
    Span resolve(Span s) const;
    // The line number diagnostics show for a physical line (after `#line`).
    int64_t presumed_line(uint32_t file, uint32_t line) const;
    std::string_view text(Span s) const;

  private:
    std::deque<SourceFile> files_; // [0] is a placeholder for "no file"; a deque keeps texts in place
};

} // namespace lobe
