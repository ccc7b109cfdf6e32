#include "lang/source.h"

#include <algorithm>

namespace lobe {

SourceManager::SourceManager() {
    files_.emplace_back();
}

uint32_t SourceManager::add(std::string name, std::string text) {
    SourceFile f{std::move(name), std::move(text), {0}};
    // lines end with \n, \r\n or a lone \r (classic Mac files): each of the three is one break
    for (uint32_t i = 0; i < f.text.size(); ++i)
        if (f.text[i] == '\n' || (f.text[i] == '\r' && (i + 1 == f.text.size() || f.text[i + 1] != '\n')))
            f.line_starts.push_back(i + 1);
    files_.push_back(std::move(f));
    return static_cast<uint32_t>(files_.size() - 1);
}

LineCol SourceManager::line_col(uint32_t file, uint32_t offset) const {
    const auto& starts = files_[file].line_starts;
    auto it = std::upper_bound(starts.begin(), starts.end(), offset);
    uint32_t line = static_cast<uint32_t>(it - starts.begin());
    return {line, offset - starts[line - 1] + 1};
}

std::string_view SourceManager::line_text(uint32_t file, uint32_t line) const {
    const auto& f = files_[file];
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
