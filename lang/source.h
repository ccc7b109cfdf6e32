// Source files and locations. Every location is (file, byte offset range); line and column are
// computed on demand from a per-file line table, so tokens and AST nodes stay small.
#pragma once
#include <cstdint>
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

struct SourceFile {
    std::string name; // as shown in diagnostics
    std::string text;
    std::vector<uint32_t> line_starts;
    // A generated file (the lobe text of an imported .brdf) shows its locations in another file:
    // line, column and source line are those of `shown_in` at the position `map` gives.
    uint32_t shown_in = 0;
    std::vector<SourceSegment> map; // sorted by begin; an offset before the first maps to 0
};

class SourceManager {
  public:
    SourceManager();
    uint32_t add(std::string name, std::string text); // returns the file id (>= 1)
    // A generated file whose locations show in file `shown_in` through `map` (SourceFile).
    uint32_t add_generated(std::string name, std::string text, uint32_t shown_in,
                           std::vector<SourceSegment> map);
    const SourceFile& file(uint32_t id) const { return files_[id]; }
    size_t count() const { return files_.size() - 1; }
    LineCol line_col(uint32_t file, uint32_t offset) const;         // of the file the location shows in
    std::string_view line_text(uint32_t file, uint32_t line) const; // without the newline; shown file
    std::string_view text(Span s) const;

  private:
    std::vector<SourceFile> files_; // [0] is a placeholder for "no file"
};

} // namespace lobe
