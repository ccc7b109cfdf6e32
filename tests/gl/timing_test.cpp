// Prints the cost of each phase (context, compile+link, first draw with JIT, steady draw) and checks the
// bookkeeping. The numbers go into docs/gl.md; nothing here asserts a speed.
#include "runtime/gl/draw.h"
#include "tests/gl/gl_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace lobe::gl {
namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

void report(const char* title, const char* fragment_decl, const char* expression, int width, int height) {
    ShaderProgram program = ShaderProgram::from_source(test::kPassThroughVertex,
                                                       test::fragment_writing(fragment_decl, expression));
    ASSERT_TRUE(program.ok()) << program.log();
    EXPECT_EQ(program.draw_count(), 0);
    const Mesh mesh = test::fullscreen_triangle();
    DrawOptions o;
    o.width = width;
    o.height = height;
    const Uniform uniforms[] = {Uniform::of("light", glm::normalize(glm::vec3(1, 1, 1)))};
    DrawResult first = draw(program, {&mesh, 1}, uniforms, o);
    ASSERT_TRUE(first.ok) << first.error;
    EXPECT_TRUE(first.times.first_draw);
    std::vector<double> upload, render, readback, resolve, total;
    for (int i = 0; i < 5; ++i) {
        DrawResult again = draw(program, {&mesh, 1}, uniforms, o);
        ASSERT_TRUE(again.ok) << again.error;
        EXPECT_FALSE(again.times.first_draw);
        upload.push_back(again.times.upload_ms);
        render.push_back(again.times.render_ms);
        readback.push_back(again.times.readback_ms);
        resolve.push_back(again.times.resolve_ms);
        total.push_back(again.times.total_ms);
    }
    EXPECT_EQ(program.draw_count(), 6);
    EXPECT_GT(first.times.total_ms, 0.0);
    std::printf(
        "[ info ] %s %dx%d: compile+link %.1f ms; first draw %.1f ms (render %.1f); steady draw %.2f ms "
        "= upload %.2f + render %.2f + readback %.2f + resolve %.2f (medians of 5)\n",
        title, width, height, program.compile_link_ms(), first.times.total_ms, first.times.render_ms,
        median(total), median(upload), median(render), median(readback), median(resolve));
}

TEST(GlTiming, PhasesAreReportedSeparately) {
    ASSERT_TRUE(test::require_context());
    std::printf("[ info ] context creation %.1f ms\n", Context::get()->creation_ms());
    report("constant colour", "", "vec3(0.5)", 256, 256);
    report("constant colour", "", "vec3(0.5)", 1920, 1080);
    report("Blinn-Phong hemisphere", R"(
uniform vec3 light;
vec3 shade(vec2 p) {
    vec3 n = normalize(vec3(p, sqrt(max(1.0 - dot(p, p), 0.0))));
    vec3 h = normalize(light + vec3(0, 0, 1));
    return vec3(0.8, 0.4, 0.2) * max(dot(n, light), 0.0) + vec3(pow(max(dot(n, h), 0.0), 40.0));
})",
           "shade(gl_FragCoord.xy / vec2(960.0, 540.0) - 1.0)", 1920, 1080);
}

} // namespace
} // namespace lobe::gl
