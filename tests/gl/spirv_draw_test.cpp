// The glsl450 -> SPIR-V path end to end: lobe::glsl::to_spirv output loaded into llvmpipe through
// ARB_gl_spirv renders the same image as the GLSL text compiled by Mesa.
#include "lang/glsl/validate.h"
#include "runtime/gl/draw.h"
#include "tests/gl/gl_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace lobe::gl {
namespace {

constexpr const char* kVertex = R"(#version 450 core
layout(location = 0) in vec3 position;
layout(location = 0) out vec2 v_uv;
void main() { v_uv = position.xy; gl_Position = vec4(position, 1.0); }
)";

constexpr const char* kFragment = R"(#version 450 core
layout(std140, binding = 0) uniform Material {
    vec3 albedo;     // offset 0
    float shininess; // offset 12
    vec3 light;      // offset 16
};
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 frag_color;
void main() {
    vec3 n = normalize(vec3(v_uv, sqrt(max(1.0 - dot(v_uv, v_uv), 0.0))));
    vec3 h = normalize(light + vec3(0.0, 0.0, 1.0));
    vec3 c = albedo * max(dot(n, light), 0.0) + vec3(pow(max(dot(n, h), 0.0), shininess));
    frag_color = vec4(c, 1.0);
}
)";

TEST(GlSpirvDraw, SpirvAndGlslRenderTheSameImage) {
    ASSERT_TRUE(test::require_context());
    glsl::SpirvResult vs = glsl::to_spirv(kVertex, glsl::Stage::Vertex, glsl::Target::Glsl450, "s.vert");
    glsl::SpirvResult fs = glsl::to_spirv(kFragment, glsl::Stage::Fragment, glsl::Target::Glsl450, "s.frag");
    ASSERT_TRUE(vs.ok) << vs.log;
    ASSERT_TRUE(fs.ok) << fs.log;
    ShaderProgram from_spirv = ShaderProgram::from_spirv(vs.words, fs.words);
    ASSERT_TRUE(from_spirv.ok()) << from_spirv.log();
    EXPECT_TRUE(from_spirv.is_spirv());
    ShaderProgram from_glsl = ShaderProgram::from_source(kVertex, kFragment);
    ASSERT_TRUE(from_glsl.ok()) << from_glsl.log();

    const glm::vec3 albedo(0.7f, 0.35f, 0.1f), light = glm::normalize(glm::vec3(1, 2, 3));
    const float shininess = 24.0f;
    UniformBuffer material{0, std::vector<std::byte>(32)};
    std::memcpy(&material.bytes[0], &albedo, 12);
    std::memcpy(&material.bytes[12], &shininess, 4);
    std::memcpy(&material.bytes[16], &light, 12);
    const Uniform named[] = {Uniform::of("albedo", albedo), Uniform::of("shininess", shininess),
                             Uniform::of("light", light)};

    const Mesh mesh = test::fullscreen_triangle();
    DrawOptions o;
    o.width = 64;
    o.height = 64;
    DrawResult a = draw(from_spirv, {&mesh, 1}, {}, o, {&material, 1});
    DrawResult b = draw(from_glsl, {&mesh, 1}, named, o);
    ASSERT_TRUE(a.ok && b.ok) << a.error << b.error;
    // Not necessarily bit-identical: the two front ends hand NIR different (equivalent) code.
    float max_diff = 0.0f, max_value = 0.0f;
    for (size_t i = 0; i < a.rgb.size(); ++i) {
        max_diff = std::max(max_diff, std::abs(a.rgb[i] - b.rgb[i]));
        max_value = std::max(max_value, b.rgb[i]);
    }
    EXPECT_GT(max_value, 0.5f); // the image is not blank
    EXPECT_LE(max_diff, 1e-5f);
    std::printf("[ info ] SPIR-V vs GLSL: max |difference| %g\n", double(max_diff));
}

TEST(GlSpirvDraw, InvalidModuleFailsWithLog) {
    ASSERT_TRUE(test::require_context());
    glsl::SpirvResult vs = glsl::to_spirv(kVertex, glsl::Stage::Vertex, glsl::Target::Glsl450, "s.vert");
    ASSERT_TRUE(vs.ok) << vs.log;
    const uint32_t garbage[] = {0x07230203u, 0x00010000u, 0, 1, 0, 0xdeadbeefu};
    ShaderProgram p = ShaderProgram::from_spirv(vs.words, garbage);
    EXPECT_FALSE(p.ok());
    EXPECT_FALSE(p.log().empty());
}

} // namespace
} // namespace lobe::gl
