// SPIRV-Tools' validator and disassembler, linked in-process (the same checks as the `spirv-val` tool).
#pragma once

#include "lang/glsl/validate.h"

#include <cstdint>
#include <span>
#include <string>

namespace lobe::glsl {

// Validates a module for the OpenGL 4.5 environment (what to_spirv produces).
Validation validate_spirv(std::span<const uint32_t> words);

// Human-readable assembly (for golden files and debugging); empty string if the module cannot be parsed.
std::string disassemble_spirv(std::span<const uint32_t> words);

} // namespace lobe::glsl
