// Uniform values for draw(), set by name. A name may denote a default-block uniform or a member of a
// uniform block (std140 or not): draw() asks the driver for the location or block offset, array stride and
// matrix stride of each, so the caller never computes a layout.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lobe::gl {

enum class UniformType { Float, Vec2, Vec3, Vec4, Int, IVec2, IVec3, IVec4, Bool, Mat3, Mat4 };

int component_count(UniformType); // 1..4, 9, 16
bool is_integer(UniformType);     // Int, IVecN, Bool: the values live in Uniform::ints

struct Uniform {
    std::string name; // as in GLSL: "albedo", "lights" (an array), "Block.member" for an instanced block
    UniformType type = UniformType::Float;
    int count = 1;             // array elements written, starting at element 0
    std::vector<float> floats; // float types: component_count × count, matrices column-major
    std::vector<int32_t> ints; // integer and bool types

    static Uniform of(std::string name, float v);
    static Uniform of(std::string name, glm::vec2 v);
    static Uniform of(std::string name, glm::vec3 v);
    static Uniform of(std::string name, glm::vec4 v);
    static Uniform of(std::string name, int32_t v);
    static Uniform of(std::string name, glm::ivec2 v);
    static Uniform of(std::string name, glm::ivec3 v);
    static Uniform of(std::string name, glm::ivec4 v);
    static Uniform of(std::string name, bool v);
    static Uniform of(std::string name, const glm::mat3& v);
    static Uniform of(std::string name, const glm::mat4& v);
    // An array of `type` elements; values.size() must be component_count(type) × element count.
    static Uniform array(std::string name, UniformType type, std::span<const float> values);
    static Uniform array(std::string name, UniformType type, std::span<const int32_t> values);
};

// Raw bytes for the uniform block bound at `binding`, for programs whose names the driver does not know
// (SPIR-V). Laid out by the caller (std140).
struct UniformBuffer {
    int binding = 0;
    std::vector<std::byte> bytes;
};

} // namespace lobe::gl
