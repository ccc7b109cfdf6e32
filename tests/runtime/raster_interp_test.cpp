// Interpolation: perspective-correct vs linear, analytic values at pixel centres, supersampling.
#include "raster_test_util.h"

#include "runtime/raster/sample_resolve.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <random>

namespace lobe {
namespace {

using raster::Interpolation;

constexpr int N = 64;
const glm::vec3 kNone(-100.0f);

// The quad x, y in [-2, 2] on the plane z = -3 - 1.5 (y + 2) (receding upward), with uv = (x + 2, y + 2) / 4
// at its corners. uv is affine on the plane, so the exact value at any visible point is known.
test::Geometry slanted_quad(const glm::mat4& proj) {
    test::Geometry g;
    for (auto [x, y] : {std::pair{-2.0f, -2.0f}, {2.0f, -2.0f}, {2.0f, 2.0f}, {-2.0f, 2.0f}}) {
        glm::vec3 p(x, y, -3.0f - 1.5f * (y + 2.0f));
        g.clip.push_back(proj * glm::vec4(p, 1.0f));
        g.vary.insert(g.vary.end(), {(x + 2.0f) / 4.0f, (y + 2.0f) / 4.0f});
    }
    g.nvary = 2;
    g.indices = {0, 1, 2, 0, 2, 3};
    return g;
}

raster::Framebuffer render_uv(const test::Geometry& g, Interpolation interp) {
    raster::RasterOptions o = test::options(N, N);
    o.background = kNone;
    raster::Framebuffer fb;
    raster::render(fb, std::vector{g.draw(test::varyings_as_rgb(2), raster::Cull::None, interp)}, o);
    return fb;
}

TEST(RasterInterp, PerspectiveCorrectMatchesRayCast) {
    const float fov = glm::radians(60.0f);
    test::Geometry g = slanted_quad(glm::perspective(fov, 1.0f, 0.5f, 50.0f));
    raster::Framebuffer persp = render_uv(g, Interpolation::Perspective);
    raster::Framebuffer linear = render_uv(g, Interpolation::Linear);
    const float t = std::tan(0.5f * fov);
    int compared = 0;
    float max_linear_error = 0.0f;
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) {
            glm::vec3 dir((2.0f * (float(x) + 0.5f) / N - 1.0f) * t,
                          (1.0f - 2.0f * (float(y) + 0.5f) / N) * t, -1.0f);
            // Plane: z = -6 - 1.5 y  ->  s * dir.z = -6 - 1.5 s * dir.y.
            float s = -6.0f / (dir.z + 1.5f * dir.y);
            glm::vec3 p = s * dir;
            glm::vec2 uv((p.x + 2.0f) / 4.0f, (p.y + 2.0f) / 4.0f);
            bool margin = uv.x > 0.01f && uv.x < 0.99f && uv.y > 0.01f && uv.y < 0.99f;
            if (!margin) continue;
            ++compared;
            glm::vec3 got = persp.at(x, y);
            ASSERT_NEAR(got.r, uv.x, 2e-4f) << x << ", " << y;
            ASSERT_NEAR(got.g, uv.y, 2e-4f) << x << ", " << y;
            max_linear_error = std::max(max_linear_error, std::abs(linear.at(x, y).g - uv.y));
        }
    EXPECT_GT(compared, 500);
    EXPECT_GT(max_linear_error, 0.02f); // the test can tell perspective-correct from screen-linear
}

TEST(RasterInterp, OrthographicPerspectiveEqualsLinear) {
    // With w = 1 everywhere the two interpolation modes are the same arithmetic: bit-identical images,
    // and both equal the affine (screen-space) value.
    test::Geometry g = slanted_quad(glm::ortho(-2.5f, 2.5f, -2.5f, 2.5f, 0.5f, 50.0f));
    raster::Framebuffer persp = render_uv(g, Interpolation::Perspective);
    raster::Framebuffer linear = render_uv(g, Interpolation::Linear);
    ASSERT_EQ(persp.rgb, linear.rgb);
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) {
            glm::vec2 world((2.0f * (float(x) + 0.5f) / N - 1.0f) * 2.5f,
                            (1.0f - 2.0f * (float(y) + 0.5f) / N) * 2.5f);
            glm::vec2 uv = (world + 2.0f) / 4.0f;
            if (uv.x < 0.01f || uv.x > 0.99f || uv.y < 0.01f || uv.y > 0.99f) continue;
            // Tolerance: snapping moves the vertices by up to 1/512 px, uv changes by 0.02 per pixel.
            ASSERT_NEAR(persp.at(x, y).r, uv.x, 1e-4f);
            ASSERT_NEAR(persp.at(x, y).g, uv.y, 1e-4f);
        }
}

test::Geometry rect(float x0, float x1, float y0, float y1, int width, int height) {
    test::Geometry g;
    g.clip = {test::clip_at(x0, y0, width, height), test::clip_at(x1, y0, width, height),
              test::clip_at(x1, y1, width, height), test::clip_at(x0, y1, width, height)};
    g.indices = {0, 1, 2, 0, 2, 3};
    return g;
}

TEST(RasterSupersample, HalfCoveredPixel) {
    // Rectangle over x in [-1, 0.5) px: with 2x2 samples (centres at 0.25, 0.75) it covers one column of
    // samples of pixel 0; with 3x3 (centres 1/6, 1/2, 5/6) an edge at 0.6 covers two columns.
    struct Case {
        int samples;
        float edge;
        float want;
    } cases[] = {{1, 0.6f, 1.0f}, {4, 0.5f, 0.5f}, {9, 0.6f, 6.0f * (1.0f / 9.0f)}, {16, 0.5f, 0.5f}};
    for (const Case& c : cases) {
        test::Geometry g = rect(-1.0f, c.edge, -1.0f, 5.0f, 4, 4);
        raster::Framebuffer fb;
        raster::FrameStats s = raster::render(fb, std::vector{g.draw(test::constant({1, 1, 1}))},
                                              test::options(4, 4, c.samples));
        for (int y = 0; y < 4; ++y) {
            EXPECT_EQ(fb.at(0, y).r, c.want) << "samples " << c.samples;
            EXPECT_EQ(fb.at(1, y).r, 0.0f) << "samples " << c.samples;
        }
        EXPECT_EQ(s.samples_shaded, uint64_t(std::lround(c.want * c.samples)) * 4u);
    }
}

TEST(RasterSupersample, EqualsRenderingLargerAndBoxFiltering) {
    // samples = k*k at w x h is, bit for bit, rendering at (k w) x (k h) and resolving with resolve_box.
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1.2f, 1.2f), zd(-0.9f, 0.9f), c(0.0f, 1.0f);
    test::Geometry g;
    g.nvary = 3;
    for (uint32_t i = 0; i < 60; ++i) {
        float w = 0.5f + c(rng);
        g.clip.push_back({u(rng) * w, u(rng) * w, zd(rng) * w, w});
        g.vary.insert(g.vary.end(), {c(rng), c(rng), c(rng)});
        g.indices.push_back(i);
    }
    const int w = 37, h = 23;
    for (int k : {2, 3}) {
        raster::Framebuffer small, big;
        raster::render(small, std::vector{g.draw(test::varyings_as_rgb(3))}, test::options(w, h, k * k, 2));
        raster::render(big, std::vector{g.draw(test::varyings_as_rgb(3))}, test::options(w * k, h * k, 1, 2));
        std::vector<float> resolved(size_t(w * h * 3));
        raster::resolve_box(big.rgb.data(), w, h, k, true, resolved.data());
        EXPECT_EQ(std::vector<float>(small.rgb.begin(), small.rgb.end()), resolved) << "k = " << k;
    }
}

TEST(RasterSupersample, ResolveBottomUpInput) {
    // resolve_box on rows stored bottom-up (as glReadPixels returns them) equals the top-down result.
    const int w = 3, h = 2, k = 2;
    std::vector<float> top_down(size_t(w * k * h * k * 3));
    for (size_t i = 0; i < top_down.size(); ++i) top_down[i] = float(i % 97) / 7.0f;
    std::vector<float> bottom_up(top_down.size());
    const size_t row = size_t(w * k * 3);
    for (int r = 0; r < h * k; ++r)
        std::copy_n(&top_down[size_t(r) * row], row, &bottom_up[size_t(h * k - 1 - r) * row]);
    std::vector<float> a(size_t(w * h * 3)), b(a.size());
    raster::resolve_box(top_down.data(), w, h, k, true, a.data());
    raster::resolve_box(bottom_up.data(), w, h, k, false, b.data());
    EXPECT_EQ(a, b);
    EXPECT_EQ(a[0], (top_down[0] + top_down[3] + top_down[row] + top_down[row + 3]) * 0.25f);
}

} // namespace
} // namespace lobe
