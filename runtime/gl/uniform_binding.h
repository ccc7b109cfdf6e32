// Internal: resolves Uniform names against a linked program and makes the values current for a draw.
#pragma once

#include "runtime/gl/gl_api.h"
#include "runtime/gl/uniforms.h"

#include <span>
#include <string>
#include <vector>

namespace lobe::gl::detail {

struct BoundUniforms {
    std::vector<Buffer> buffers; // one UBO per uniform block, bound to the block's binding point
    std::vector<std::string> inactive;
};

// Sets default-block uniforms with glProgramUniform*, writes block members into a staging copy of their
// block at the driver's offsets and strides, uploads and binds every block. Returns false with `error` for
// a type mismatch, too many array elements (with allow_trimmed_arrays: more than the driver reports are
// dropped instead, DrawOptions), a value count that does not match, or a binding given twice.
bool bind_uniforms(GLuint program, std::span<const Uniform> uniforms, std::span<const UniformBuffer> raw,
                   bool allow_trimmed_arrays, BoundUniforms& out, std::string& error);

} // namespace lobe::gl::detail
