#include "lang/glsl/names.h"

#include "lang/glsl/reserved.h"

namespace lobe::glsl {

std::string sanitize_identifier(std::string_view name) {
    std::string out;
    for (char c : name) {
        const bool word = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
        const char ch = word ? c : '_';
        if (ch == '_' && !out.empty() && out.back() == '_') continue;
        out.push_back(ch);
    }
    if (out.empty() || out == "_") out = "x";
    if (out[0] >= '0' && out[0] <= '9') out.insert(0, "n");
    return out;
}

bool NameTable::usable(const std::string& name) const {
    return !used_.count(name) && !is_reserved_identifier(name, target_);
}

bool NameTable::claim(const std::string& name) {
    if (!usable(name)) return false;
    used_.insert(name);
    return true;
}

std::string NameTable::unique(std::string_view base) {
    std::string name = sanitize_identifier(base);
    if (name.starts_with("gl_")) name.insert(0, "x");
    // A digit suffix never creates "__"; a name ending in '_' just gets the digit after it.
    std::string candidate = name;
    for (int k = 1; !usable(candidate); ++k) candidate = name + std::to_string(k);
    used_.insert(candidate);
    return candidate;
}

} // namespace lobe::glsl
