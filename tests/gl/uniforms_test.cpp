// Uniforms by name: default block, std140 blocks, arrays, matrices; errors for mistakes.
#include "runtime/gl/draw.h"
#include "tests/gl/gl_test_util.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace lobe::gl {
namespace {

using test::pixel;

// Pixel i of a 1-row image shows the vec3 values[i]; the shader selects by gl_FragCoord.x.
constexpr const char* kFragment = R"(#version 450 core
uniform float f;
uniform vec2 v2;
uniform int i;
uniform bool flag;
uniform ivec3 iv;
uniform float farr[3];
uniform mat4 m;
layout(std140, binding = 2) uniform Material {
    vec3 albedo;
    float rough;
    vec3 lights[2];
    mat3 basis;
    int count;
    bool on;
};
layout(binding = 5) uniform Extra { vec4 tint; } extra;
layout(location = 0) out vec4 frag_color;
void main() {
    int px = int(gl_FragCoord.x);
    vec3 c = vec3(0.0);
    if (px == 0) c = vec3(f, v2);
    if (px == 1) c = vec3(float(i), flag ? 1.0 : 0.0, float(iv.z));
    if (px == 2) c = vec3(farr[0], farr[1], farr[2]);
    if (px == 3) c = (m * vec4(1.0, 2.0, 3.0, 1.0)).xyz;
    if (px == 4) c = albedo * rough;
    if (px == 5) c = lights[0] + 10.0 * lights[1];
    if (px == 6) c = basis * vec3(1.0, 2.0, 3.0);
    if (px == 7) c = vec3(float(count), on ? 1.0 : 0.0, extra.tint.w);
    frag_color = vec4(c, 1.0);
}
)";

const ShaderProgram& program() {
    static ShaderProgram p = ShaderProgram::from_source(test::kPassThroughVertex, kFragment);
    return p;
}

DrawResult run(std::span<const Uniform> uniforms) {
    const Mesh mesh = test::fullscreen_triangle();
    DrawOptions o;
    o.width = 8;
    o.height = 1;
    return draw(program(), {&mesh, 1}, uniforms, o);
}

TEST(GlUniforms, AllKindsReachTheShader) {
    ASSERT_TRUE(test::require_context());
    ASSERT_TRUE(program().ok()) << program().log();
    const glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(10, 20, 30)) *
                        glm::scale(glm::mat4(1.0f), glm::vec3(2, 4, 8));
    const glm::mat3 basis(glm::vec3(0, 1, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 0, 2)); // columns
    const float farr[] = {0.25f, 0.5f, 0.75f};
    const float lights[] = {1, 2, 3, 0.5f, 0.25f, 0.125f};
    const std::vector<Uniform> uniforms = {
        Uniform::of("f", 0.125f),
        Uniform::of("v2", glm::vec2(-1.5f, 2.5f)),
        Uniform::of("i", int32_t(7)),
        Uniform::of("flag", true),
        Uniform::of("iv", glm::ivec3(4, 5, -6)),
        Uniform::array("farr", UniformType::Float, farr),
        Uniform::of("m", m),
        Uniform::of("albedo", glm::vec3(0.5f, 0.25f, 1.0f)),
        Uniform::of("rough", 2.0f),
        Uniform::array("lights", UniformType::Vec3, lights),
        Uniform::of("basis", basis),
        Uniform::of("count", int32_t(3)),
        Uniform::of("on", true),
        Uniform::of("Extra.tint", glm::vec4(0, 0, 0, 9.0f)), // an instanced block: "BlockName.member"
    };
    DrawResult result = run(uniforms);
    ASSERT_TRUE(result.ok) << result.error;
    EXPECT_TRUE(result.inactive_uniforms.empty());
    EXPECT_EQ(pixel(result, 8, 0, 0), glm::vec3(0.125f, -1.5f, 2.5f));
    EXPECT_EQ(pixel(result, 8, 1, 0), glm::vec3(7, 1, -6));
    EXPECT_EQ(pixel(result, 8, 2, 0), glm::vec3(0.25f, 0.5f, 0.75f));
    EXPECT_EQ(pixel(result, 8, 3, 0), glm::vec3(12, 28, 54));
    EXPECT_EQ(pixel(result, 8, 4, 0), glm::vec3(1.0f, 0.5f, 2.0f));
    EXPECT_EQ(pixel(result, 8, 5, 0), glm::vec3(6.0f, 4.5f, 4.25f));
    EXPECT_EQ(pixel(result, 8, 6, 0), basis * glm::vec3(1, 2, 3));
    EXPECT_EQ(pixel(result, 8, 7, 0), glm::vec3(3, 1, 9));
}

TEST(GlUniforms, UnsetBlockMembersAreZero) {
    ASSERT_TRUE(test::require_context());
    DrawResult result = run({});
    ASSERT_TRUE(result.ok) << result.error;
    EXPECT_EQ(pixel(result, 8, 4, 0), glm::vec3(0.0f));
}

TEST(GlUniforms, UnknownNamesAreReportedNotFatal) {
    ASSERT_TRUE(test::require_context());
    const Uniform uniforms[] = {Uniform::of("nope", 1.0f), Uniform::of("f", 2.0f)};
    DrawResult result = run(uniforms);
    ASSERT_TRUE(result.ok) << result.error;
    ASSERT_EQ(result.inactive_uniforms.size(), 1u);
    EXPECT_EQ(result.inactive_uniforms[0], "nope");
    EXPECT_EQ(pixel(result, 8, 0, 0).x, 2.0f);
}

TEST(GlUniforms, MistakesAreErrors) {
    ASSERT_TRUE(test::require_context());
    struct Bad {
        Uniform uniform;
        const char* message;
    };
    const float four[] = {1, 2, 3, 4};
    Uniform short_values = Uniform::of("albedo", glm::vec3(1));
    short_values.floats.pop_back();
    const Bad cases[] = {
        {Uniform::of("f", glm::vec3(1)), "is float in the shader, vec3 given"},
        {Uniform::of("albedo", 1.0f), "is vec3 in the shader, float given"},
        {Uniform::of("i", 1.0f), "is int in the shader"},
        {Uniform::array("farr", UniformType::Float, four), "has 3 element(s), 4 given"},
        {short_values, "2 values given, 3 expected"},
    };
    for (const Bad& bad : cases) {
        SCOPED_TRACE(bad.uniform.name);
        DrawResult result = run({&bad.uniform, 1});
        EXPECT_FALSE(result.ok);
        EXPECT_NE(result.error.find(bad.message), std::string::npos) << result.error;
    }
}

// llvmpipe reports an array read only at element 0 as 1 element long (the declared length is 4): giving
// 4 is an error unless DrawOptions::allow_trimmed_arrays, which drops the 3 the program never reads.
TEST(GlUniforms, TrimmedArraysAreDroppedOnlyWhenAllowed) {
    ASSERT_TRUE(test::require_context());
    static ShaderProgram p = ShaderProgram::from_source(test::kPassThroughVertex, R"(#version 450 core
uniform float tarr[4];
layout(location = 0) out vec4 frag_color;
void main() { frag_color = vec4(tarr[0], 0.0, 0.0, 1.0); }
)");
    ASSERT_TRUE(p.ok()) << p.log();
    const float four[] = {5, 6, 7, 8};
    const Uniform u = Uniform::array("tarr", UniformType::Float, four);
    const Mesh mesh = test::fullscreen_triangle();
    DrawOptions o;
    o.width = 1;
    o.height = 1;
    DrawResult strict = draw(p, {&mesh, 1}, {&u, 1}, o);
    EXPECT_FALSE(strict.ok);
    EXPECT_NE(strict.error.find("has 1 element(s), 4 given"), std::string::npos) << strict.error;
    o.allow_trimmed_arrays = true;
    DrawResult trimmed = draw(p, {&mesh, 1}, {&u, 1}, o);
    ASSERT_TRUE(trimmed.ok) << trimmed.error;
    EXPECT_EQ(pixel(trimmed, 0, 0, 0).x, 5.0f);
}

TEST(GlUniforms, RawBufferAndNameForTheSameBlockConflict) {
    ASSERT_TRUE(test::require_context());
    const Uniform named[] = {Uniform::of("albedo", glm::vec3(1))};
    const UniformBuffer raw[] = {{2, std::vector<std::byte>(256)}};
    const Mesh mesh = test::fullscreen_triangle();
    DrawOptions o;
    o.width = 8;
    o.height = 1;
    DrawResult result = draw(program(), {&mesh, 1}, named, o, raw);
    EXPECT_FALSE(result.ok);
    EXPECT_NE(result.error.find("binding 2"), std::string::npos) << result.error;
}

} // namespace
} // namespace lobe::gl
