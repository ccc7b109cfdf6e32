#include "runtime/gl/uniforms.h"

#include <glm/gtc/type_ptr.hpp>

namespace lobe::gl {

int component_count(UniformType type) {
    switch (type) {
    case UniformType::Float:
    case UniformType::Int:
    case UniformType::Bool: return 1;
    case UniformType::Vec2:
    case UniformType::IVec2: return 2;
    case UniformType::Vec3:
    case UniformType::IVec3: return 3;
    case UniformType::Vec4:
    case UniformType::IVec4: return 4;
    case UniformType::Mat3: return 9;
    case UniformType::Mat4: return 16;
    }
    return 0;
}

bool is_integer(UniformType type) {
    switch (type) {
    case UniformType::Int:
    case UniformType::IVec2:
    case UniformType::IVec3:
    case UniformType::IVec4:
    case UniformType::Bool: return true;
    default: return false;
    }
}

namespace {

Uniform make_float(std::string name, UniformType type, const float* values) {
    Uniform u{std::move(name), type, 1, {}, {}};
    u.floats.assign(values, values + component_count(type));
    return u;
}

Uniform make_int(std::string name, UniformType type, const int32_t* values) {
    Uniform u{std::move(name), type, 1, {}, {}};
    u.ints.assign(values, values + component_count(type));
    return u;
}

} // namespace

Uniform Uniform::of(std::string name, float v) {
    return make_float(std::move(name), UniformType::Float, &v);
}
Uniform Uniform::of(std::string name, glm::vec2 v) {
    return make_float(std::move(name), UniformType::Vec2, glm::value_ptr(v));
}
Uniform Uniform::of(std::string name, glm::vec3 v) {
    return make_float(std::move(name), UniformType::Vec3, glm::value_ptr(v));
}
Uniform Uniform::of(std::string name, glm::vec4 v) {
    return make_float(std::move(name), UniformType::Vec4, glm::value_ptr(v));
}
Uniform Uniform::of(std::string name, int32_t v) {
    return make_int(std::move(name), UniformType::Int, &v);
}
Uniform Uniform::of(std::string name, glm::ivec2 v) {
    return make_int(std::move(name), UniformType::IVec2, glm::value_ptr(v));
}
Uniform Uniform::of(std::string name, glm::ivec3 v) {
    return make_int(std::move(name), UniformType::IVec3, glm::value_ptr(v));
}
Uniform Uniform::of(std::string name, glm::ivec4 v) {
    return make_int(std::move(name), UniformType::IVec4, glm::value_ptr(v));
}
Uniform Uniform::of(std::string name, bool v) {
    const int32_t i = v ? 1 : 0;
    return make_int(std::move(name), UniformType::Bool, &i);
}
Uniform Uniform::of(std::string name, const glm::mat3& v) {
    return make_float(std::move(name), UniformType::Mat3, glm::value_ptr(v));
}
Uniform Uniform::of(std::string name, const glm::mat4& v) {
    return make_float(std::move(name), UniformType::Mat4, glm::value_ptr(v));
}

Uniform Uniform::array(std::string name, UniformType type, std::span<const float> values) {
    const int n = component_count(type);
    return Uniform{std::move(name), type, int(values.size()) / n, {values.begin(), values.end()}, {}};
}

Uniform Uniform::array(std::string name, UniformType type, std::span<const int32_t> values) {
    const int n = component_count(type);
    return Uniform{std::move(name), type, int(values.size()) / n, {}, {values.begin(), values.end()}};
}

} // namespace lobe::gl
