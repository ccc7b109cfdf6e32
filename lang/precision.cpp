#include "lang/precision.h"

namespace lobe {

namespace {
bool is_qualifier(std::string_view s) {
    return s == "highp" || s == "mediump" || s == "lowp";
}
} // namespace

void drop_precision_qualifiers(std::vector<Token>& toks, const SourceManager& sm) {
    auto qualifier = [&](size_t k) {
        return toks[k].kind == Tok::Ident && is_qualifier(sm.text(toks[k].span));
    };
    // a type: a type keyword, or a name (a type lobe does not know is reported by the parser)
    auto type = [&](size_t k) { return is_type_keyword(toks[k].kind) || toks[k].kind == Tok::Ident; };
    // the tokens to drop at k: 4 for `precision Q T ;`, 1 for a qualifier before a type, else 0
    auto dropped = [&](size_t k) -> size_t {
        if (toks[k].kind != Tok::Ident) return 0;
        if (sm.text(toks[k].span) == "precision" && k + 3 < toks.size() && qualifier(k + 1) && type(k + 2) &&
            toks[k + 3].kind == Tok::Semi)
            return 4;
        return k + 1 < toks.size() && qualifier(k) && type(k + 1) ? 1 : 0;
    };
    size_t first = 0; // most files have none: no copy then
    while (first < toks.size() && dropped(first) == 0) ++first;
    if (first == toks.size()) return;
    std::vector<Token> out(toks.begin(), toks.begin() + static_cast<std::ptrdiff_t>(first));
    out.reserve(toks.size());
    for (size_t k = first; k < toks.size(); ++k) {
        if (const size_t n = dropped(k)) {
            k += n - 1;
            continue;
        }
        out.push_back(toks[k]);
    }
    toks = std::move(out);
}

} // namespace lobe
