// The scene option `negative_radiance: "clamp"` (docs/scene.md): every value the entry function
// returns has its negative components replaced by 0. NaN is kept (it is not negative, and hiding it
// would make the render summary lie), so this is select(x < 0, 0, x) per component, not max(x, 0)
// (lobe's max returns the other operand for NaN). Applied by the material pipeline before inlining,
// so both back ends run it.
#pragma once
#include "lang/ir/ir.h"

namespace lobe {

void clamp_negative_output(Module& m);

} // namespace lobe
