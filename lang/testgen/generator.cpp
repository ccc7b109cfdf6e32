#include "lang/testgen/generator.h"

#include "lang/testgen/generator_impl.h"

namespace lobe::testgen {

Node generate(uint64_t seed, const GenOptions& options) {
    GenOptions o = options; // sizes vary with the seed: small programs reduce fast, large ones cover more
    o.max_expr_depth = std::max(2, options.max_expr_depth - 1 + int(seed % 3));
    o.max_stmts = std::max(2, options.max_stmts - 3 + int((seed / 3) % 7));
    detail::Gen g(seed, o);
    return g.material();
}

} // namespace lobe::testgen
