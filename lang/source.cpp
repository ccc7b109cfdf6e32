#include "lang/source.h"

#include <algorithm>

namespace lobe {

SourceManager::SourceManager() {
    files_.emplace_back();
}

uint32_t SourceManager::add(std::string name, std::string text) {
    SourceFile f{std::move(name), std::move(text), {0}, 0, {}};
    // lines end with \n, \r\n or a lone \r (classic Mac files): each of the three is one break
    for (uint32_t i = 0; i < f.text.size(); ++i)
        if (f.text[i] == '\n' || (f.text[i] == '\r' && (i + 1 == f.text.size() || f.text[i + 1] != '\n')))
            f.line_starts.push_back(i + 1);
    files_.push_back(std::move(f));
    return static_cast<uint32_t>(files_.size() - 1);
}

uint32_t SourceManager::add_generated(std::string name, std::string text, uint32_t shown_in,
                                      std::vector<SourceSegment> map) {
    uint32_t id = add(std::move(name), std::move(text));
    files_[id].shown_in = shown_in;
    files_[id].map = std::move(map);
    return id;
}

namespace {
uint32_t shown_offset(const SourceFile& f, uint32_t offset) {
    auto it = std::upper_bound(f.map.begin(), f.map.end(), offset,
                               [](uint32_t o, const SourceSegment& s) { return o < s.begin; });
    if (it == f.map.begin()) return 0;
    const SourceSegment& s = *(it - 1);
    if (!s.verbatim) return s.orig;
    return s.orig + (std::min(offset, s.end) - s.begin);
}
} // namespace

LineCol SourceManager::line_col(uint32_t file, uint32_t offset) const {
    if (files_[file].shown_in) return line_col(files_[file].shown_in, shown_offset(files_[file], offset));
    const auto& starts = files_[file].line_starts;
    auto it = std::upper_bound(starts.begin(), starts.end(), offset);
    uint32_t line = static_cast<uint32_t>(it - starts.begin());
    return {line, offset - starts[line - 1] + 1};
}

std::string_view SourceManager::line_text(uint32_t file, uint32_t line) const {
    const auto& f = files_[file];
    if (f.shown_in) return line_text(f.shown_in, line);
    if (line == 0 || line > f.line_starts.size()) return {};
    uint32_t b = f.line_starts[line - 1];
    uint32_t e = line < f.line_starts.size() ? f.line_starts[line] - 1 : static_cast<uint32_t>(f.text.size());
    if (e > b && f.text[e - 1] == '\r') --e;
    return std::string_view(f.text).substr(b, e - b);
}

std::string_view SourceManager::text(Span s) const {
    if (!s.valid()) return {};
    return std::string_view(files_[s.file].text).substr(s.begin, s.end - s.begin);
}

} // namespace lobe
