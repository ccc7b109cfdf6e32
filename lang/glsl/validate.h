// In-process checking of emitted GLSL with glslang (the Khronos reference front end), and SPIR-V output.
// The settings used per target, and why, are in docs/gl.md.
#pragma once

#include "lang/glsl/target.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace lobe::glsl {

struct Validation {
    bool ok = false;
    std::string log; // glslang's info log (+ debug log); trailing spaces and blank lines trimmed
};

// Compiles and links one stage. The source must begin with the target's #version line (see
// version_directive); a shader for another version or profile fails with a message saying so.
// `file_name` appears in messages: "ERROR: mat.frag:4: 'y' : undeclared identifier".
Validation validate(std::string_view source, Stage, Target, std::string_view file_name);

struct SpirvResult {
    bool ok = false;
    std::string log;
    std::vector<uint32_t> words; // empty unless ok
};

// SPIR-V 1.0 for OpenGL 4.5 (ARB_gl_spirv), from a glsl450 shader only. It needs what ARB_gl_spirv needs:
// explicit locations on every in/out and on non-opaque default-block uniforms, or uniforms in blocks with a
// binding. The output is checked with the SPIR-V validator before it is returned.
SpirvResult to_spirv(std::string_view source, Stage, Target, std::string_view file_name);

} // namespace lobe::glsl
