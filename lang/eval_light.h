// A light at one shading point as the reference evaluator takes it (EvalLight), computed by
// sample_light_batch in the arithmetic of the policy, as the batched interpreter's light loop does:
// so an evaluator run of a generic module sees the lights the interpreter saw.
#pragma once
#include "lang/ir/eval.h"
#include "lang/ir/policy.h"
#include "lang/light_model.h"

namespace lobe {

inline EvalLight eval_light_at(const LightDesc& l, const float* p, MathPolicy m) {
    return with_policy(m, [&](auto policy) {
        using T = typename decltype(policy)::T;
        T P[3] = {T(p[0]), T(p[1]), T(p[2])}, L[3], col[3], dist;
        T* Lp[3] = {&L[0], &L[1], &L[2]};
        T* cp[3] = {&col[0], &col[1], &col[2]};
        sample_light_batch<T>(l, 1, &P[0], &P[1], &P[2], Lp, cp, &dist);
        return EvalLight{{Type::Vec3, {double(L[0]), double(L[1]), double(L[2]), 0}},
                         {Type::Vec3, {double(col[0]), double(col[1]), double(col[2]), 0}},
                         Constant::f(double(dist))};
    });
}

} // namespace lobe
