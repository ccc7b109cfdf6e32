// draw(): the conventions the CPU rasterizer must share with llvmpipe (see docs/gl.md).
#include "runtime/gl/draw.h"
#include "tests/gl/gl_test_util.h"
#include "tests/runtime/snap_cases.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace lobe::gl {
namespace {

using test::fullscreen_triangle;
using test::kPassThroughVertex;
using test::pixel;
using test::rectangle;

const ShaderProgram& white_program() {
    static ShaderProgram program =
        ShaderProgram::from_source(kPassThroughVertex, test::fragment_writing("", "vec3(1.0)"));
    return program;
}

const ShaderProgram& colour_program() {
    static ShaderProgram program = ShaderProgram::from_source(
        kPassThroughVertex, test::fragment_writing("uniform vec3 colour;", "colour"));
    return program;
}

DrawOptions options(int width, int height) {
    DrawOptions o;
    o.width = width;
    o.height = height;
    return o;
}

TEST(GlDraw, ConstantColourIsExactInFloat) {
    ASSERT_TRUE(test::require_context());
    ASSERT_TRUE(colour_program().ok()) << colour_program().log();
    // Not representable in 8 bits, outside [0, 1], tiny: a float target stores them unchanged.
    const glm::vec3 colour(0.123456789f, -0.75f, 3.5e-6f);
    const Uniform uniforms[] = {Uniform::of("colour", colour)};
    const Mesh mesh = fullscreen_triangle();
    DrawResult result = draw(colour_program(), {&mesh, 1}, uniforms, options(7, 5));
    ASSERT_TRUE(result.ok) << result.error;
    ASSERT_EQ(result.rgb.size(), 7u * 5u * 3u);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 7; ++x) ASSERT_EQ(pixel(result, 7, x, y), colour) << x << "," << y;
}

TEST(GlDraw, BackgroundIsExact) {
    ASSERT_TRUE(test::require_context());
    DrawOptions o = options(3, 2);
    o.background = glm::vec3(0.1f, 0.7f, 2.0f);
    DrawResult result = draw(white_program(), {}, {}, o);
    ASSERT_TRUE(result.ok) << result.error;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) EXPECT_EQ(pixel(result, 3, x, y), o.background);
}

TEST(GlDraw, FragCoordIsAtPixelCentresAndRowZeroIsTop) {
    ASSERT_TRUE(test::require_context());
    constexpr int W = 16, H = 8; // powers of two: the divisions below are exact
    ShaderProgram program = ShaderProgram::from_source(
        kPassThroughVertex,
        test::fragment_writing("uniform vec2 size;", "vec3(gl_FragCoord.xy / size, gl_FragCoord.z)"));
    ASSERT_TRUE(program.ok()) << program.log();
    const Uniform uniforms[] = {Uniform::of("size", glm::vec2(W, H))};
    const Mesh mesh = fullscreen_triangle(0.25f);
    DrawResult result = draw(program, {&mesh, 1}, uniforms, options(W, H));
    ASSERT_TRUE(result.ok) << result.error;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            // gl_FragCoord counts from the bottom-left corner; the returned image is top-down.
            const glm::vec3 expected((float(x) + 0.5f) / W, (float(H - 1 - y) + 0.5f) / H, 0.625f);
            ASSERT_EQ(pixel(result, W, x, y), expected) << x << "," << y;
        }
}

TEST(GlDraw, NdcTopIsImageTopAndLeftIsLeft) {
    ASSERT_TRUE(test::require_context());
    // NDC y in [0, 1] and x in [-1, 0]: the top-left quadrant.
    const Mesh mesh = test::positions_only({-1, 0, 0, 0, 0, 0, 0, 1, 0, -1, 0, 0, 0, 1, 0, -1, 1, 0});
    DrawResult result = draw(white_program(), {&mesh, 1}, {}, options(4, 4));
    ASSERT_TRUE(result.ok) << result.error;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            EXPECT_EQ(pixel(result, 4, x, y).x, (x < 2 && y < 2) ? 1.0f : 0.0f) << x << "," << y;
}

// Coverage count per pixel with additive blending: each fragment adds 1.
std::vector<int> coverage(const std::vector<Mesh>& meshes, int width, int height) {
    DrawOptions o = options(width, height);
    o.blend = Blend::Add;
    o.depth_test = false;
    DrawResult result = draw(white_program(), meshes, {}, o);
    EXPECT_TRUE(result.ok) << result.error;
    std::vector<int> counts;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) counts.push_back(int(pixel(result, width, x, y).x));
    return counts;
}

TEST(GlDraw, SharedDiagonalCoversEachPixelOnce) {
    ASSERT_TRUE(test::require_context());
    constexpr int W = 12, H = 12;
    // The diagonal from (2, 2) to (10, 10) passes through the pixel centres (i + 0.5, i + 0.5).
    const std::vector<int> counts = coverage({rectangle(2, 2, 10, 10, W, H)}, W, H);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const bool inside = x >= 2 && x < 10 && y >= 2 && y < 10;
            EXPECT_EQ(counts[size_t(y * W + x)], inside ? 1 : 0) << x << "," << y;
        }
    // A fan of 8 triangles around a centre on a pixel centre: still exactly once.
    std::vector<float> fan;
    const float cx = 6.5f, cy = 6.5f;
    const float ring[9][2] = {{1.5f, 1.5f},  {6.5f, 0.5f},  {11.5f, 1.5f}, {11.5f, 6.5f}, {11.5f, 11.5f},
                              {6.5f, 11.5f}, {1.5f, 11.5f}, {0.5f, 6.5f},  {1.5f, 1.5f}};
    for (int i = 0; i < 8; ++i) {
        // Clockwise in the picture = counter-clockwise in NDC: centre, ring[i + 1], ring[i].
        for (const float* p : {&cx, ring[i + 1], ring[i]}) {
            const float px = p == &cx ? cx : p[0], py = p == &cx ? cy : p[1];
            fan.insert(fan.end(), {test::ndc_x(px, W), test::ndc_y(py, H), 0.0f});
        }
    }
    const std::vector<int> fan_counts = coverage({test::positions_only(fan)}, W, H);
    for (int count : fan_counts) EXPECT_LE(count, 1);
    EXPECT_EQ(fan_counts[size_t(6 * W + 6)], 1); // the shared vertex (6.5, 6.5): exactly one of 8 triangles
    for (int x = 2; x <= 10; ++x) EXPECT_EQ(fan_counts[size_t(6 * W + x)], 1) << x; // a row through it
}

TEST(GlDraw, FillRuleOwnsLeftAndBottomEdges) {
    ASSERT_TRUE(test::require_context());
    constexpr int W = 10, H = 10;
    // Every edge of [2.5, 6.5]² passes through pixel centres. In the (top-down) image the pixels on the left
    // (x = 2.5) and bottom (y = 6.5) edges are covered; those on the right and top edges are not. This is
    // the top-left rule stated in GL window coordinates, whose y axis points up.
    const std::vector<int> counts = coverage({rectangle(2.5f, 2.5f, 6.5f, 6.5f, W, H)}, W, H);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const bool covered = x >= 2 && x <= 5 && y >= 3 && y <= 6;
            EXPECT_EQ(counts[size_t(y * W + x)], covered ? 1 : 0) << x << "," << y;
        }
    // A triangle whose slanted edge is a right edge through centres (x + y = 10): excluded.
    const Mesh triangle =
        test::positions_only({test::ndc_x(1.5f, W), test::ndc_y(1.5f, H), 0, test::ndc_x(1.5f, W),
                              test::ndc_y(8.5f, H), 0, test::ndc_x(8.5f, W), test::ndc_y(1.5f, H), 0});
    const std::vector<int> t = coverage({triangle}, W, H);
    EXPECT_EQ(t[size_t(2 * W + 1)], 1); // (1.5, 2.5): on the left edge
    EXPECT_EQ(t[size_t(1 * W + 3)], 0); // (3.5, 1.5): on the top edge
    EXPECT_EQ(t[size_t(2 * W + 7)], 0); // (7.5, 2.5): on the slanted right edge
    EXPECT_EQ(t[size_t(2 * W + 6)], 1);
    EXPECT_EQ(t[size_t(8 * W + 1)], 0); // (1.5, 8.5): the bottom vertex, on the left and slanted edges
}

// The window position of a vertex the vertex shader wrote is rounded once (an FMA), that of a vertex the
// clipper made twice; the CPU rasterizer covers the same pixels (tests/runtime/snap_cases.h). llvmpipe
// fuses only where the CPU has FMA.
TEST(GlDraw, SnapsShaderVerticesAfterOneFmaAndClipperVerticesAfterTwoRoundings) {
    ASSERT_TRUE(test::require_context());
    if (!__builtin_cpu_supports("fma")) GTEST_SKIP() << "no FMA on this CPU: llvmpipe rounds twice";
    using namespace lobe::test::snap;
    for (const Case& c : {shader_vertex_case(), clipper_vertex_case()}) {
        SCOPED_TRACE(c.name);
        const std::vector<int> gl =
            coverage({test::positions_only({c.ndc.begin(), c.ndc.end()})}, kSize, kSize);
        for (int y = 0; y < kSize; ++y) {
            const bool want = y >= c.first_row && y <= c.last_row;
            EXPECT_EQ(gl[size_t(y * kSize + kColumn)], want ? 1 : 0) << "row " << y;
        }
        EXPECT_EQ(gl, cpu_coverage(c));
    }
}

// Random triangles in clip space, drawn at once with additive blending, cover each pixel as many times
// as the CPU rasterizer's triangles one by one: perspective (w in [0.3, 3]), many cut by the x and y clip
// planes, on a viewport whose size is no power of two, so that the rounding of the viewport transform
// matters (rounded twice for every vertex, 6 of these 698,897 pixels differed; the clipper's vertices
// fused too, none: that rule needs the constructed case above). z stays inside the depth range: with
// the depth test off, GL draws fragments at depth 1.0, which the CPU rasterizer never shows.
TEST(GlDraw, RandomClippedTrianglesCoverWhatTheCpuRasterizerCovers) {
    ASSERT_TRUE(test::require_context());
    if (!__builtin_cpu_supports("fma")) GTEST_SKIP() << "no FMA on this CPU: llvmpipe rounds twice";
    static ShaderProgram program = ShaderProgram::from_source(R"(#version 450 core
layout(location = 0) in vec4 position;
void main() { gl_Position = position; }
)",
                                                              test::fragment_writing("", "vec3(1.0)"));
    ASSERT_TRUE(program.ok()) << program.log();
    constexpr int W = 997, H = 701, kTriangles = 600;
    std::mt19937 rng(1); // fully specified by the standard, unlike the distributions
    auto uniform = [&](float lo, float hi) { return lo + (hi - lo) * float(rng() >> 8) * 0x1p-24f; };
    lobe::test::Geometry g;
    Mesh mesh;
    mesh.stride_floats = 4;
    mesh.layout = {{0, 4, 0}};
    for (int v = 0; v < 3 * kTriangles; ++v) {
        const float w = uniform(0.3f, 3.0f);
        const glm::vec4 p(uniform(-1.3f, 1.3f) * w, uniform(-1.3f, 1.3f) * w, uniform(-0.9f, 0.9f) * w, w);
        g.clip.push_back(p);
        g.indices.push_back(uint32_t(v));
        mesh.attributes.insert(mesh.attributes.end(), {p.x, p.y, p.z, p.w});
    }
    DrawOptions o = options(W, H);
    o.blend = Blend::Add;
    o.depth_test = false;
    DrawResult result = draw(program, {&mesh, 1}, {}, o);
    ASSERT_TRUE(result.ok) << result.error;
    const std::vector<int> cpu = lobe::test::coverage_counts(g, W, H);
    int differ = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            if (int(pixel(result, W, x, y).x) != cpu[size_t(y * W + x)] && ++differ <= 10)
                ADD_FAILURE() << "pixel " << x << ", " << y << ": llvmpipe " << pixel(result, W, x, y).x
                              << ", CPU " << cpu[size_t(y * W + x)];
    EXPECT_EQ(differ, 0);
}

TEST(GlDraw, SupersamplingBoxFiltersCoverage) {
    ASSERT_TRUE(test::require_context());
    constexpr int W = 4, H = 2;
    for (int k : {2, 4}) {
        SCOPED_TRACE("k = " + std::to_string(k));
        DrawOptions o = options(W, H);
        o.samples_per_axis = k;
        // Right edge at x = 1.5 (k = 2) covers one of the two sample columns of pixel 1; x = 1.25 (k = 4)
        // covers one of four.
        const float edge = k == 2 ? 1.5f : 1.25f;
        const Mesh mesh = rectangle(0, 0, edge, H, W, H);
        DrawResult result = draw(white_program(), {&mesh, 1}, {}, o);
        ASSERT_TRUE(result.ok) << result.error;
        const float partial = 1.0f / float(k);
        for (int y = 0; y < H; ++y) {
            EXPECT_EQ(pixel(result, W, 0, y).x, 1.0f);
            EXPECT_EQ(pixel(result, W, 1, y), glm::vec3(partial));
            EXPECT_EQ(pixel(result, W, 2, y).x, 0.0f);
        }
    }
}

TEST(GlDraw, DepthTestIsLess) {
    ASSERT_TRUE(test::require_context());
    const Mesh far_quad = rectangle(0, 0, 2, 2, 2, 2, 0.5f);
    const Mesh near_quad = rectangle(0, 0, 2, 2, 2, 2, -0.5f);
    const glm::vec3 red(1, 0, 0), green(0, 1, 0);
    // One mesh per draw() call would clear in between: draw both meshes in one call, with the colour
    // coming from the vertex depth instead.
    ShaderProgram by_depth = ShaderProgram::from_source(
        kPassThroughVertex,
        test::fragment_writing("", "gl_FragCoord.z < 0.5 ? vec3(0, 1, 0) : vec3(1, 0, 0)"));
    ASSERT_TRUE(by_depth.ok()) << by_depth.log();
    for (bool near_first : {false, true}) {
        const Mesh meshes[2] = {near_first ? near_quad : far_quad, near_first ? far_quad : near_quad};
        DrawResult result = draw(by_depth, meshes, {}, options(2, 2));
        ASSERT_TRUE(result.ok) << result.error;
        EXPECT_EQ(pixel(result, 2, 0, 0), green) << "near first: " << near_first;
        EXPECT_EQ(pixel(result, 2, 1, 1), green);
    }
    // Equal depth: LESS keeps the first. Tell the two apart by a colour attribute.
    ShaderProgram by_attribute =
        ShaderProgram::from_source(R"(#version 450 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 colour;
out vec3 v_colour;
void main() { v_colour = colour; gl_Position = vec4(position, 1.0); }
)",
                                   test::fragment_writing("in vec3 v_colour;", "v_colour"));
    ASSERT_TRUE(by_attribute.ok()) << by_attribute.log();
    auto coloured = [](const Mesh& m, glm::vec3 c) {
        Mesh out;
        out.stride_floats = 6;
        out.layout = {{0, 3, 0}, {1, 3, 3}};
        for (size_t i = 0; i < m.attributes.size(); i += 3)
            out.attributes.insert(out.attributes.end(),
                                  {m.attributes[i], m.attributes[i + 1], m.attributes[i + 2], c.r, c.g, c.b});
        return out;
    };
    const Mesh same_depth[2] = {coloured(far_quad, red), coloured(far_quad, green)};
    DrawResult less = draw(by_attribute, same_depth, {}, options(2, 2));
    ASSERT_TRUE(less.ok) << less.error;
    EXPECT_EQ(pixel(less, 2, 0, 0), red);
    DrawOptions no_depth = options(2, 2);
    no_depth.depth_test = false;
    DrawResult last = draw(by_attribute, same_depth, {}, no_depth);
    ASSERT_TRUE(last.ok) << last.error;
    EXPECT_EQ(pixel(last, 2, 0, 0), green);
}

TEST(GlDraw, BackFaceCullingDropsClockwiseTriangles) {
    ASSERT_TRUE(test::require_context());
    const Mesh ccw = test::positions_only({-1, -1, 0, 1, -1, 0, -1, 1, 0}); // counter-clockwise in NDC
    const Mesh cw = test::positions_only({-1, -1, 0, -1, 1, 0, 1, -1, 0});
    for (bool cull : {false, true}) {
        DrawOptions o = options(4, 4);
        o.cull_back = cull;
        DrawResult front = draw(white_program(), {&ccw, 1}, {}, o);
        DrawResult back = draw(white_program(), {&cw, 1}, {}, o);
        ASSERT_TRUE(front.ok && back.ok) << front.error << back.error;
        EXPECT_EQ(pixel(front, 4, 0, 3).x, 1.0f); // bottom-left pixel is inside both
        EXPECT_EQ(pixel(back, 4, 0, 3).x, cull ? 0.0f : 1.0f);
    }
}

TEST(GlDraw, AttributesInterpolateAtPixelCentres) {
    ASSERT_TRUE(test::require_context());
    ShaderProgram program =
        ShaderProgram::from_source(R"(#version 450 core
layout(location = 0) in vec2 position;
layout(location = 3) in float value;
out float v_value;
void main() { v_value = value; gl_Position = vec4(position, 0.0, 1.0); }
)",
                                   test::fragment_writing("in float v_value;", "vec3(v_value)"));
    ASSERT_TRUE(program.ok()) << program.log();
    // value = x_ndc at each vertex (stride 4, value at offset 3): at pixel centre x it is (2x + 1) / W - 1.
    Mesh mesh;
    mesh.stride_floats = 4;
    mesh.layout = {{0, 2, 0}, {3, 1, 3}};
    mesh.attributes = {-1, -1, 9, -1, 3, -1, 9, 3, -1, 3, 9, -1};
    Mesh indexed = mesh;
    indexed.attributes.insert(indexed.attributes.end(), {0, 0, 0, 0}); // unused vertex
    indexed.indices = {1, 2, 0};
    constexpr int W = 8, H = 4;
    DrawResult a = draw(program, {&mesh, 1}, {}, options(W, H));
    DrawResult b = draw(program, {&indexed, 1}, {}, options(W, H));
    ASSERT_TRUE(a.ok && b.ok) << a.error << b.error;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) EXPECT_NEAR(pixel(a, W, x, y).x, (2.0f * x + 1.0f) / W - 1.0f, 1e-6f);
    EXPECT_EQ(std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(float)), 0);
}

TEST(GlDraw, CompileAndLinkErrorsCarryTheDriverLog) {
    ASSERT_TRUE(test::require_context());
    ShaderProgram bad = ShaderProgram::from_source(
        kPassThroughVertex, "#version 450 core\nout vec4 c;\nvoid main() { c = vec4(missing); }\n");
    EXPECT_FALSE(bad.ok());
    EXPECT_NE(bad.log().find("fragment shader:"), std::string::npos) << bad.log();
    EXPECT_NE(bad.log().find("0:3("), std::string::npos) << bad.log(); // Mesa: "0:LINE(COLUMN): error: ..."
    EXPECT_NE(bad.log().find("missing"), std::string::npos) << bad.log();

    ShaderProgram mismatch = ShaderProgram::from_source(
        "#version 450 core\nlayout(location = 0) in vec3 p;\nout vec3 v;\nvoid main() { "
        "v = p; gl_Position = vec4(p, 1); }\n",
        "#version 450 core\nin vec4 v;\nout vec4 c;\nvoid main() { c = v; }\n");
    EXPECT_FALSE(mismatch.ok());
    EXPECT_NE(mismatch.log().find("link:"), std::string::npos) << mismatch.log();

    const Mesh mesh = fullscreen_triangle();
    DrawResult result = draw(bad, {&mesh, 1}, {}, options(2, 2));
    EXPECT_FALSE(result.ok);
    EXPECT_NE(result.error.find("missing"), std::string::npos) << result.error;

    std::string log;
    EXPECT_FALSE(
        ShaderProgram::compiles(ShaderStage::Fragment, "#version 450 core\nvoid main() { x; }\n", &log));
    EXPECT_NE(log.find("0:2("), std::string::npos) << log;
    EXPECT_TRUE(ShaderProgram::compiles(ShaderStage::Vertex, kPassThroughVertex, &log)) << log;
}

TEST(GlDraw, BadMeshesAreRejectedBeforeGl) {
    ASSERT_TRUE(test::require_context());
    Mesh mesh = fullscreen_triangle();
    mesh.indices = {0, 1, 3};
    DrawResult result = draw(white_program(), {&mesh, 1}, {}, options(2, 2));
    EXPECT_FALSE(result.ok);
    EXPECT_NE(result.error.find("index 3"), std::string::npos) << result.error;
    mesh = fullscreen_triangle();
    mesh.layout = {{0, 3, 1}}; // leaves the 3-float vertex
    EXPECT_FALSE(draw(white_program(), {&mesh, 1}, {}, options(2, 2)).ok);
    DrawOptions huge = options(100000, 1);
    EXPECT_FALSE(draw(white_program(), {}, {}, huge).ok);
}

TEST(GlDraw, IsDeterministic) {
    ASSERT_TRUE(test::require_context());
    ShaderProgram program = ShaderProgram::from_source(
        kPassThroughVertex, test::fragment_writing(R"(
uniform vec3 light;
vec3 shade(vec2 p) {
    vec3 n = normalize(vec3(p, sqrt(max(1.0 - dot(p, p), 0.0))));
    vec3 h = normalize(light + vec3(0, 0, 1));
    return vec3(0.8, 0.4, 0.2) * max(dot(n, light), 0.0) + vec3(pow(max(dot(n, h), 0.0), 40.0));
})",
                                                   "shade(gl_FragCoord.xy / 64.0 - 1.0)"));
    ASSERT_TRUE(program.ok()) << program.log();
    const Uniform uniforms[] = {Uniform::of("light", glm::normalize(glm::vec3(1, 1, 1)))};
    const Mesh mesh = fullscreen_triangle();
    DrawOptions o = options(128, 128);
    o.samples_per_axis = 2;
    DrawResult a = draw(program, {&mesh, 1}, uniforms, o);
    DrawResult b = draw(program, {&mesh, 1}, uniforms, o);
    ASSERT_TRUE(a.ok && b.ok) << a.error << b.error;
    ASSERT_EQ(a.rgb.size(), b.rgb.size());
    EXPECT_EQ(std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(float)), 0);
}

} // namespace
} // namespace lobe::gl
