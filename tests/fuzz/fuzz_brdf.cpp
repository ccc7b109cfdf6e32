// libFuzzer target: any bytes as a BRDF Explorer file (fuzz.brdf) -> the importer and its source map ->
// the front end -> for each material it accepts, what fuzz_source and fuzz_glsl check: -O0 and -O2
// prepared and evaluated alike, and the GLSL of one target (by the input's size) accepted by glslang.
// Findings as there: a crash or sanitizer report, an internal error, -O0 vs -O2 differing, GLSL that
// glslang rejects. The diagnostics are rendered, so every mapped location is read back.
#include "tests/fuzz/fuzz_checks.h"

using namespace lobe;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::unique_ptr<Compilation> comp = fuzz::compile(data, size, "fuzz.brdf");
    if (!comp) return 0;
    for (const MaterialDecl* m : comp->user_materials()) {
        fuzz::check_pipeline(*comp, *m, MathPolicy(size % 3), (size / 3) % 2 ? 4 : 0);
        fuzz::check_glsl(*comp, *m, size);
    }
    return 0;
}
