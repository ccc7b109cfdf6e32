// Process-wide glslang state. glslang builds its built-in symbol tables in InitializeProcess (≈ 80 ms), so
// it must run once per process, not once per shader.
#pragma once

namespace lobe::glsl {

// Calls glslang::InitializeProcess() the first time (thread-safe) and registers FinalizeProcess at exit.
void ensure_glslang_initialized();

} // namespace lobe::glsl
