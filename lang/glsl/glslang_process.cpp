#include "lang/glsl/glslang_process.h"

#include <glslang/Public/ShaderLang.h>

#include <cstdlib>
#include <mutex>

namespace lobe::glsl {

void ensure_glslang_initialized() {
    static std::once_flag once;
    std::call_once(once, [] {
        glslang::InitializeProcess();
        std::atexit([] { glslang::FinalizeProcess(); });
    });
}

} // namespace lobe::glsl
