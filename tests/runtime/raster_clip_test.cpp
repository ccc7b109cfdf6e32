// Homogeneous clipping: near-plane crossing triangles against an analytic ray cast, guard band, far plane.
#include "raster_test_util.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <optional>

namespace lobe {
namespace {

using raster::FragmentBatch;

constexpr int N = 64;
const glm::vec3 kNone(-100.0f); // background: "no triangle here"

// A floor triangle y = -0.5 with one vertex behind the eye, seen by a 90-degree perspective camera at the
// origin looking down -z with near = 1. The near plane cuts the floor at image row 48 (ndc y = -0.5).
struct FloorScene {
    glm::vec3 a{-3.0f, -0.5f, -6.0f}, b{3.0f, -0.5f, -6.0f}, c{0.5f, -0.5f, 4.0f};
    glm::mat4 proj = glm::perspective(glm::radians(90.0f), 1.0f, 1.0f, 100.0f);

    // World point seen at image position (x, y) if it lies on the visible part of the triangle.
    std::optional<glm::vec3> hit(float x, float y) const {
        glm::vec3 dir(2.0f * x / N - 1.0f, 1.0f - 2.0f * y / N, -1.0f); // tan(45 deg) = 1
        if (dir.y >= 0.0f) return std::nullopt;
        glm::vec3 p = dir * (-0.5f / dir.y);
        if (p.z > -1.0f || p.z < -100.0f) return std::nullopt; // outside [near, far]
        auto side = [&](glm::vec3 u, glm::vec3 v) {
            return (v.x - u.x) * (p.z - u.z) - (v.z - u.z) * (p.x - u.x);
        };
        float s0 = side(a, b), s1 = side(b, c), s2 = side(c, a);
        bool in = (s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0);
        return in ? std::optional(p) : std::nullopt;
    }
};

TEST(RasterClip, NearPlaneCrossingMatchesRayCast) {
    FloorScene s;
    test::Geometry g;
    for (glm::vec3 p : {s.a, s.b, s.c}) {
        g.clip.push_back(s.proj * glm::vec4(p, 1.0f));
        g.vary.insert(g.vary.end(), {p.x, p.y, p.z});
    }
    g.nvary = 3;
    g.indices = {0, 1, 2};
    raster::RasterOptions o = test::options(N, N);
    o.background = kNone;
    raster::Framebuffer fb;
    raster::FrameStats st = raster::render(fb, std::vector{g.draw(test::varyings_as_rgb(3))}, o);
    EXPECT_EQ(st.triangles_clipped, 1u);

    int compared = 0, near_row = 0;
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) {
            float cx = float(x) + 0.5f, cy = float(y) + 0.5f;
            // Skip pixels whose centre is within 0.02 px of an edge of the visible region.
            bool h = s.hit(cx, cy).has_value(), robust = true;
            for (auto [dx, dy] : {std::pair{0.02f, 0.0f}, {-0.02f, 0.0f}, {0.0f, 0.02f}, {0.0f, -0.02f}})
                robust = robust && s.hit(cx + dx, cy + dy).has_value() == h;
            if (!robust) continue;
            ++compared;
            glm::vec3 got = fb.at(x, y);
            if (!h) {
                EXPECT_EQ(got, kNone) << "pixel " << x << ", " << y;
                continue;
            }
            glm::vec3 want = *s.hit(cx, cy);
            // Tolerance: vertex snapping moves the triangle by up to 1/512 px where z changes ~2 units/px.
            EXPECT_LT(glm::length(got - want), 2e-3f * glm::length(want)) << "pixel " << x << ", " << y;
            near_row += y == 47;
        }
    EXPECT_GT(compared, N * N - 200);
    EXPECT_GT(near_row, 10); // the cut by the near plane is inside the image: the last covered row is 47
    for (int x = 0; x < N; ++x) EXPECT_EQ(fb.at(x, 48), kNone);
}

TEST(RasterClip, HugeTriangleClippedToTheViewport) {
    // Vertices 10^4 viewport sizes away: clipped to the view volume, the viewport is fully covered and the
    // varying (= ndc x) is still right at every pixel centre.
    test::Geometry g;
    g.clip = {{-1e4f, -1e4f, 0, 1}, {1e4f, -1e4f, 0, 1}, {0.0f, 1e4f, 0, 1}};
    g.vary = {-1e4f, 1e4f, 0.0f};
    g.nvary = 1;
    g.indices = {0, 1, 2};
    raster::RasterOptions o = test::options(N, N);
    o.background = kNone;
    raster::Framebuffer fb;
    raster::FrameStats st = raster::render(fb, std::vector{g.draw(test::varyings_as_rgb(1))}, o);
    EXPECT_EQ(st.triangles_clipped, 1u);
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x)
            ASSERT_NEAR(fb.at(x, y).r, 2.0f * (float(x) + 0.5f) / N - 1.0f, 2e-3f) << x << ", " << y;
}

TEST(RasterClip, FarPlaneAndOutsideTriangles) {
    // A quad sloping from z = -w (left) to z = 3w (right, beyond the far plane): the right half is clipped
    // away at x_ndc = 0. A triangle entirely outside one plane is rejected without clipping.
    test::Geometry g;
    g.clip = {{-1, -1, -1, 1}, {1, -1, 3, 1}, {1, 1, 3, 1}, {-1, 1, -1, 1}, // slope: z = 1 at x = 0
              {2, -1, 0, 1},   {3, -1, 0, 1}, {3, 1, 0, 1}};                // right of the viewport
    g.indices = {0, 1, 2, 0, 2, 3, 4, 5, 6};
    raster::RasterOptions o = test::options(N, N);
    raster::Framebuffer fb;
    raster::FrameStats st = raster::render(fb, std::vector{g.draw(test::constant({1, 1, 1}))}, o);
    EXPECT_EQ(st.triangles_rejected, 1u); // right of the viewport
    EXPECT_EQ(st.triangles_clipped, 2u);
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) ASSERT_EQ(fb.at(x, y).r, x < N / 2 ? 1.0f : 0.0f) << x << ", " << y;

    test::Geometry out;
    out.clip = {{-1, -1, 2, 1}, {1, -1, 2, 1}, {0, 1, 2, 1}}; // beyond far
    out.indices = {0, 1, 2};
    st = raster::render(fb, std::vector{out.draw(test::constant({1, 1, 1}))}, o);
    EXPECT_EQ(st.triangles_rejected, 1u);
    EXPECT_EQ(st.samples_covered, 0u);
}

} // namespace
} // namespace lobe
