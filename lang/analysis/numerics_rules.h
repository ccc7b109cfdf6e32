// Relational facts of the numerics analysis that intervals alone lose, recognized by value identity
// in the IR (the same ValueIds): mirror images keep the length of what they mirror, a hand-written
// interpolation P + (Q - P) * T stays between P and Q. Each bound holds in the working precision.
#pragma once
#include <vector>

#include "lang/analysis/range.h"
#include "lang/ir/ir.h"

namespace lobe::numerics {

// What the rules see of the analysis: each value's defining instruction and current abstract value.
struct Dataflow {
    const Function& fn;
    const std::vector<const Inst*>& def;
    const std::vector<range::AbsVal>& val;
};

// The length bound of `i` (a vector add or sub) when it is a mirror image X - 2 (X·Y) Y or its
// negation, however it is written (-L + 2 dot(L, N) N, 2 dot(N, L) N - L, ...); infinity otherwise.
double mirror_bound(const range::Math& m, const Dataflow& d, const Inst& i);

// Narrows `r`, the result of an add `i`, when it is P + (Q - P) * T with 0 <= P <= Q and T in [0, 1]
// (Schlick's f0 + (1 - f0) x, any lerp written by hand): the result lies in [P, Q].
void lerp_bound(const range::Math& m, const Dataflow& d, const Inst& i, range::AbsVal& r);

} // namespace lobe::numerics
