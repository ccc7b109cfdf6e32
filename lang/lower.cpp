#include "lang/lower.h"

#include "lang/lower_impl.h"

namespace lobe {

Module lower_material(const MaterialDecl& m, MathPolicy literals) {
    return lowering::Lowerer(m, literals).run();
}

} // namespace lobe
