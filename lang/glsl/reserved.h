// Identifiers that GLSL reserves, per target, for the emitter's name mangling. The word lists were measured
// with glslang 12 and Mesa 22.3 (every keyword, reserved word and extension type name glslang knows, tried
// as a local variable name; a word is listed if either compiler rejects it) and are re-checked by
// tests/gl/reserved_test.cpp (glslang) and tests/gl/mesa_glsl_test.cpp (both). Table: docs/gl.md.
#pragma once

#include "lang/glsl/target.h"

#include <string_view>
#include <vector>

namespace lobe::glsl {

// True if `name` is a keyword or reserved word of `target`, starts with "gl_" (an error), or contains "__"
// (reserved for the implementation: glslang and Mesa warn, other drivers may reject). Built-in function names
// (dot, texture, ...) are not covered: they are legal local variable names in every target, but essl300
// rejects a global or a function with such a name, so emit user globals and functions with a prefix.
bool is_reserved_identifier(std::string_view name, Target target);

// The keywords and reserved words `target` rejects as identifiers, sorted.
std::vector<std::string_view> reserved_words(Target target);

} // namespace lobe::glsl
