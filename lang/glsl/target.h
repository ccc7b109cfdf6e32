// GLSL dialects the emitter targets and the shader stages it writes. No glslang here, so the emitter can
// include this without pulling in the validator.
#pragma once

#include <optional>
#include <string_view>

namespace lobe::glsl {

enum class Target { Glsl450, Glsl330, Essl300 };
enum class Stage { Vertex, Fragment };

// "glsl450", "glsl330", "essl300": the spelling used on the command line and in golden files.
std::string_view target_name(Target);
std::optional<Target> parse_target(std::string_view);

// The first line every shader for `target` must start with, e.g. "#version 300 es".
std::string_view version_directive(Target);

std::string_view stage_name(Stage); // "vertex", "fragment"

} // namespace lobe::glsl
