// Sema's words for bvecN and ivecN where GLSL wants something else: a bvecN condition is not a truth
// value (GLSL has no implicit any/all), so the note names the two reductions; a bvec of the wrong width
// (mix(vec3, vec3, bvec2)) gets the overload of the right one.
#include <algorithm>

#include "lang/builtins.h"
#include "lang/sema_impl.h"

namespace lobe {

void Sema::note_vector_condition(Diagnostic& d, const Expr& cond) {
    if (!is_bool_based(cond.type) || width(cond.type) < 2) return;
    const std::string text(sm_.text(cond.span));
    Diagnostics::note(d, cond.span,
                      "a '" + std::string(type_name(cond.type)) + "' holds one bool per component: use any(" +
                          text + ") or all(" + text + ")");
}

void Sema::note_vector_overload(Diagnostic& d, Span at, const std::string& name, const std::vector<Type>& got,
                                const std::vector<std::pair<Type, std::vector<Type>>>& candidates) {
    if (got.empty() ||
        std::none_of(got.begin(), got.end(), [](Type t) { return is_any_vector(t) && !is_float_based(t); }))
        return;
    for (const auto& [ret, args] : candidates) {
        bool kinds = args.size() == got.size() && width(args[0]) == width(got[0]);
        for (size_t k = 0; kinds && k < got.size(); ++k) kinds = scalar_of(args[k]) == scalar_of(got[k]);
        if (!kinds) continue;
        Diagnostics::note(d, at,
                          "the vector arguments need one width: did you mean '" +
                              signature_text(name, ret, args) + "'?");
        return;
    }
}

} // namespace lobe
