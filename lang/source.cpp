#include "lang/source.h"

#include <algorithm>

namespace lobe {

SourceManager::SourceManager() {
    files_.emplace_back();
}

uint32_t SourceManager::add(std::string name, std::string text) {
    SourceFile f{std::move(name), std::move(text), {0}, 0, {}, {}, {}};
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

uint32_t SourceManager::add_expansion(std::string text, ExpansionOrigin origin) {
    const std::string name = files_[origin.use.file].name;
    uint32_t id = add(name, std::move(text));
    files_[id].origin = std::move(origin);
    return id;
}

void SourceManager::set_line(uint32_t file, uint32_t physical_line, uint32_t n) {
    auto& shifts = files_[file].line_shifts;
    shifts.push_back({physical_line + 1, static_cast<int64_t>(n) - static_cast<int64_t>(physical_line + 1)});
}

int64_t SourceManager::presumed_line(uint32_t file, uint32_t line) const {
    int64_t delta = 0;
    for (const auto& s : files_[file].line_shifts)
        if (s.from <= line) delta = s.delta;
    return static_cast<int64_t>(line) + delta;
}

Span SourceManager::resolve(Span s) const {
    while (s.valid() && files_[s.file].origin.use.valid()) s = files_[s.file].origin.use;
    return s;
}

LineCol SourceManager::line_col(uint32_t file, uint32_t offset) const {
    if (files_[file].shown_in) return line_col(files_[file].shown_in, shown_offset(files_[file], offset));
    if (files_[file].origin.use.valid()) {
        Span u = resolve({file, offset, offset});
        return line_col(u.file, u.begin);
    }
    const auto& starts = files_[file].line_starts;
    auto it = std::upper_bound(starts.begin(), starts.end(), offset);
    uint32_t line = static_cast<uint32_t>(it - starts.begin());
    return {line, offset - starts[line - 1] + 1};
}

std::string_view SourceManager::line_text(uint32_t file, uint32_t line) const {
    if (files_[file].origin.use.valid()) return line_text(resolve({file, 0, 0}).file, line);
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
