// Validation of emitted shaders before they are written: glslang's verdict, and on a rejection a report
// for the internal-compiler-error message (glslang's log, then the shader with line numbers).
#pragma once

#include "lang/glsl/target.h"

#include <string>
#include <string_view>

namespace lobe::glsl {

struct ShaderCheck {
    bool ok = false;
    std::string report; // empty when ok
};

ShaderCheck check_shader(std::string_view source, Stage stage, Target target, std::string_view file_name);

// The text with each line prefixed by its number ("  12 | ...").
std::string with_line_numbers(std::string_view source);

} // namespace lobe::glsl
