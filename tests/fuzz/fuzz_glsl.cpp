// libFuzzer target: any bytes as a lobe source file; for each material the front end accepts, the
// GLSL that `lobe compile` writes (library form, and the program form's vertex and fragment shaders)
// for glsl450, glsl330 or essl300 (by the input's size), each checked by glslang in-process. An accepted
// program whose GLSL glslang rejects, or that the emitter cannot write, is a finding (issue 11): lobe
// promises GLSL that is always valid. A material beyond the loop budget is refused, as by `lobe compile`.
#include "tests/fuzz/fuzz_checks.h"

using namespace lobe;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::unique_ptr<Compilation> comp = fuzz::compile(data, size);
    if (!comp) return 0;
    for (const MaterialDecl* m : comp->user_materials()) fuzz::check_glsl(*comp, *m, size);
    return 0;
}
