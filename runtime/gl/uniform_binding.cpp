#include "runtime/gl/uniform_binding.h"

#include <cstring>
#include <map>

namespace lobe::gl::detail {
namespace {

GLenum gl_type(UniformType type) {
    switch (type) {
    case UniformType::Float: return GL_FLOAT;
    case UniformType::Vec2: return GL_FLOAT_VEC2;
    case UniformType::Vec3: return GL_FLOAT_VEC3;
    case UniformType::Vec4: return GL_FLOAT_VEC4;
    case UniformType::Int: return GL_INT;
    case UniformType::IVec2: return GL_INT_VEC2;
    case UniformType::IVec3: return GL_INT_VEC3;
    case UniformType::IVec4: return GL_INT_VEC4;
    case UniformType::Bool: return GL_BOOL;
    case UniformType::Mat3: return GL_FLOAT_MAT3;
    case UniformType::Mat4: return GL_FLOAT_MAT4;
    }
    return 0;
}

const char* type_name(GLenum type) {
    switch (type) {
    case GL_FLOAT: return "float";
    case GL_FLOAT_VEC2: return "vec2";
    case GL_FLOAT_VEC3: return "vec3";
    case GL_FLOAT_VEC4: return "vec4";
    case GL_INT: return "int";
    case GL_INT_VEC2: return "ivec2";
    case GL_INT_VEC3: return "ivec3";
    case GL_INT_VEC4: return "ivec4";
    case GL_BOOL: return "bool";
    case GL_FLOAT_MAT3: return "mat3";
    case GL_FLOAT_MAT4: return "mat4";
    default: return "another type";
    }
}

struct Member {
    GLint type, array_size, block, offset, array_stride, matrix_stride, location, row_major;
};

Member query_member(GLuint program, GLuint index) {
    const GLenum props[] = {GL_TYPE,         GL_ARRAY_SIZE,    GL_BLOCK_INDEX, GL_OFFSET,
                            GL_ARRAY_STRIDE, GL_MATRIX_STRIDE, GL_LOCATION,    GL_IS_ROW_MAJOR};
    GLint values[8] = {};
    glGetProgramResourceiv(program, GL_UNIFORM, index, 8, props, 8, nullptr, values);
    return {values[0], values[1], values[2], values[3], values[4], values[5], values[6], values[7]};
}

void set_default_block(GLuint program, const Member& m, const Uniform& u) {
    const GLint loc = m.location;
    const float* f = u.floats.data();
    const GLint* i = u.ints.data();
    switch (u.type) {
    case UniformType::Float: glProgramUniform1fv(program, loc, u.count, f); break;
    case UniformType::Vec2: glProgramUniform2fv(program, loc, u.count, f); break;
    case UniformType::Vec3: glProgramUniform3fv(program, loc, u.count, f); break;
    case UniformType::Vec4: glProgramUniform4fv(program, loc, u.count, f); break;
    case UniformType::Int:
    case UniformType::Bool: glProgramUniform1iv(program, loc, u.count, i); break;
    case UniformType::IVec2: glProgramUniform2iv(program, loc, u.count, i); break;
    case UniformType::IVec3: glProgramUniform3iv(program, loc, u.count, i); break;
    case UniformType::IVec4: glProgramUniform4iv(program, loc, u.count, i); break;
    case UniformType::Mat3: glProgramUniformMatrix3fv(program, loc, u.count, GL_FALSE, f); break;
    case UniformType::Mat4: glProgramUniformMatrix4fv(program, loc, u.count, GL_FALSE, f); break;
    }
}

// Writes `u` into `block` (a staging copy of a uniform block) at the member's offsets. A bool is stored as
// a 32-bit 0/1, as in std140. Returns false if a write would leave the block.
bool write_block_member(std::vector<std::byte>& block, const Member& m, const Uniform& u) {
    const int n = component_count(u.type);
    const int columns = u.type == UniformType::Mat3 ? 3 : u.type == UniformType::Mat4 ? 4 : 1;
    const int rows = n / columns;
    for (int e = 0; e < u.count; ++e) {
        const size_t base = size_t(m.offset) + size_t(e) * size_t(m.array_stride);
        for (int c = 0; c < columns; ++c)
            for (int r = 0; r < rows; ++r) {
                size_t at = base + size_t(r) * 4;
                if (columns > 1)
                    at = m.row_major ? base + size_t(r) * size_t(m.matrix_stride) + size_t(c) * 4
                                     : base + size_t(c) * size_t(m.matrix_stride) + size_t(r) * 4;
                if (at + 4 > block.size()) return false;
                const size_t k = size_t(e) * size_t(n) + size_t(c) * size_t(rows) + size_t(r);
                if (is_integer(u.type))
                    std::memcpy(&block[at], &u.ints[k], 4);
                else
                    std::memcpy(&block[at], &u.floats[k], 4);
            }
    }
    return true;
}

struct Block {
    GLint binding = 0;
    std::vector<std::byte> bytes;
    bool written = false;
};

} // namespace

bool bind_uniforms(GLuint program, std::span<const Uniform> uniforms, std::span<const UniformBuffer> raw,
                   bool allow_trimmed_arrays, BoundUniforms& out, std::string& error) {
    GLint block_count = 0;
    glGetProgramInterfaceiv(program, GL_UNIFORM_BLOCK, GL_ACTIVE_RESOURCES, &block_count);
    std::vector<Block> blocks(size_t(block_count > 0 ? block_count : 0));
    for (GLint b = 0; b < block_count; ++b) {
        const GLenum props[] = {GL_BUFFER_BINDING, GL_BUFFER_DATA_SIZE};
        GLint values[2] = {};
        glGetProgramResourceiv(program, GL_UNIFORM_BLOCK, GLuint(b), 2, props, 2, nullptr, values);
        blocks[size_t(b)].binding = values[0];
        blocks[size_t(b)].bytes.assign(size_t(values[1]), std::byte{0});
    }

    for (const Uniform& u : uniforms) {
        const size_t expected = size_t(component_count(u.type)) * size_t(u.count);
        const size_t given = is_integer(u.type) ? u.ints.size() : u.floats.size();
        if (u.count < 1 || given != expected) {
            error = "uniform '" + u.name + "': " + std::to_string(given) + " values given, " +
                    std::to_string(expected) + " expected";
            return false;
        }
        GLuint index = glGetProgramResourceIndex(program, GL_UNIFORM, u.name.c_str());
        if (index == GL_INVALID_INDEX)
            index = glGetProgramResourceIndex(program, GL_UNIFORM, (u.name + "[0]").c_str());
        if (index == GL_INVALID_INDEX) {
            out.inactive.push_back(u.name);
            continue;
        }
        const Member m = query_member(program, index);
        if (GLenum(m.type) != gl_type(u.type)) {
            error = "uniform '" + u.name + "' is " + type_name(GLenum(m.type)) + " in the shader, " +
                    type_name(gl_type(u.type)) + " given";
            return false;
        }
        if (u.count > m.array_size && allow_trimmed_arrays && m.array_size >= 1) {
            Uniform head = u; // the elements past the size the driver reports are unused
            head.count = m.array_size;
            const size_t n = size_t(component_count(u.type)) * size_t(m.array_size);
            if (is_integer(u.type))
                head.ints.resize(n);
            else
                head.floats.resize(n);
            if (m.block < 0) {
                set_default_block(program, m, head);
                continue;
            }
            Block& block = blocks[size_t(m.block)];
            if (!write_block_member(block.bytes, m, head)) {
                error = "uniform '" + u.name + "' does not fit its block";
                return false;
            }
            block.written = true;
            continue;
        }
        if (u.count > m.array_size) {
            error = "uniform '" + u.name + "' has " + std::to_string(m.array_size) + " element(s), " +
                    std::to_string(u.count) + " given";
            return false;
        }
        if (m.block < 0) {
            set_default_block(program, m, u);
            continue;
        }
        Block& block = blocks[size_t(m.block)];
        if (!write_block_member(block.bytes, m, u)) {
            error = "uniform '" + u.name + "' does not fit its block";
            return false;
        }
        block.written = true;
    }

    std::map<int, const std::vector<std::byte>*> by_binding;
    for (const UniformBuffer& buffer : raw) {
        if (!by_binding.emplace(buffer.binding, &buffer.bytes).second) {
            error = "uniform buffer binding " + std::to_string(buffer.binding) + " given twice";
            return false;
        }
    }
    for (const Block& block : blocks) {
        if (by_binding.count(block.binding)) {
            if (block.written) {
                error = "uniform block at binding " + std::to_string(block.binding) +
                        " is given both by name and as raw bytes";
                return false;
            }
            continue; // the raw bytes win
        }
        by_binding.emplace(block.binding, &block.bytes);
    }
    for (const auto& [binding, bytes] : by_binding) {
        GLuint name = 0;
        glCreateBuffers(1, &name);
        out.buffers.emplace_back(name);
        // A zero-sized store cannot be bound; give empty blocks one vec4 of zeros.
        const std::vector<std::byte> zeros(16, std::byte{0});
        const std::vector<std::byte>& data = bytes->empty() ? zeros : *bytes;
        glNamedBufferData(name, GLsizeiptr(data.size()), data.data(), GL_STREAM_DRAW);
        glBindBufferBase(GL_UNIFORM_BUFFER, GLuint(binding), name);
    }
    return true;
}

} // namespace lobe::gl::detail
