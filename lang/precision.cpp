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
    std::vector<Token> out;
    out.reserve(toks.size());
    for (size_t k = 0; k < toks.size(); ++k) {
        if (toks[k].kind == Tok::Ident && sm.text(toks[k].span) == "precision" && k + 3 < toks.size() &&
            qualifier(k + 1) && type(k + 2) && toks[k + 3].kind == Tok::Semi) {
            k += 3;
            continue;
        }
        if (k + 1 < toks.size() && qualifier(k) && type(k + 1)) continue;
        out.push_back(toks[k]);
    }
    if (out.size() != toks.size()) toks = std::move(out);
}

} // namespace lobe
