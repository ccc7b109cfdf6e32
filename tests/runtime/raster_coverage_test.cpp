// Fill rule, culling, depth test and degenerate input of the rasterizer.
#include "raster_test_util.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace lobe {
namespace {

using raster::Cull;
using raster::FragmentBatch;
using test::clip_at;

constexpr int W = 32, H = 32;

std::vector<int> coverage_counts(const test::Geometry& g) {
    return test::coverage_counts(g, W, H);
}

TEST(RasterFill, SquareOwnsLeftAndGlTopEdges) {
    // Square with corners on pixel centres 2.5 .. 12.5, split along the diagonal (which also runs through
    // centres). GL's top-left rule in GL window coordinates (y up): the left edge (x = 2.5) and the edge
    // with the smaller GL y - the bottom one in image rows (y = 12.5) - own their samples.
    test::Geometry g;
    for (auto [x, y] : {std::pair{2.5f, 2.5f}, {12.5f, 2.5f}, {12.5f, 12.5f}, {2.5f, 12.5f}})
        g.clip.push_back(clip_at(x, y, W, H));
    g.indices = {0, 1, 2, 0, 2, 3};
    std::vector<int> count = coverage_counts(g);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            bool inside = x >= 2 && x <= 11 && y >= 3 && y <= 12;
            EXPECT_EQ(count[size_t(y * W + x)], inside ? 1 : 0) << "pixel " << x << ", " << y;
        }
}

TEST(RasterFill, FanAroundPixelCentreCoversOnce) {
    // Eight triangles around a vertex on a pixel centre; spokes and rim run through many sample centres.
    // Odd triangles are wound clockwise: the fill rule must not depend on the winding.
    test::Geometry g;
    g.clip.push_back(clip_at(16.5f, 16.5f, W, H));
    const int rim[8][2] = {{10, 0}, {7, 7}, {0, 10}, {-7, 7}, {-10, 0}, {-7, -7}, {0, -10}, {7, -7}};
    for (auto& r : rim) g.clip.push_back(clip_at(16.5f + float(r[0]), 16.5f + float(r[1]), W, H));
    for (uint32_t i = 0; i < 8; ++i) {
        uint32_t a = 1 + i, b = 1 + (i + 1) % 8;
        if (i % 2) std::swap(a, b);
        g.indices.insert(g.indices.end(), {0, a, b});
    }
    std::vector<int> count = coverage_counts(g);
    int covered = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            int c = count[size_t(y * W + x)];
            EXPECT_LE(c, 1) << "pixel " << x << ", " << y;
            covered += c;
            float dx = float(x) - 16.0f, dy = float(y) - 16.0f;
            if (std::abs(dx) + std::abs(dy) < 9.0f) {
                EXPECT_EQ(c, 1) << "pixel " << x << ", " << y;
            }
        }
    EXPECT_GT(covered, 250);
}

TEST(RasterFill, JitteredMeshCoversEveryPixelOnce) {
    // A mesh over more than the whole viewport with vertices on a 1/4-pixel lattice (many edges pass exactly
    // through sample centres) and random diagonals: every pixel belongs to exactly one triangle.
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> jitter(-6, 6);
    const int n = 8;
    test::Geometry g;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            float x = -4.0f + 5.0f * float(i), y = -4.0f + 5.0f * float(j);
            if (i > 0 && i < n) x += 0.25f * float(jitter(rng));
            if (j > 0 && j < n) y += 0.25f * float(jitter(rng));
            g.clip.push_back(clip_at(x, y, W, H));
        }
    for (uint32_t j = 0; j < n; ++j)
        for (uint32_t i = 0; i < n; ++i) {
            uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
            if (rng() % 2)
                g.indices.insert(g.indices.end(), {a, b, c, a, c, d});
            else
                g.indices.insert(g.indices.end(), {a, b, d, b, c, d});
        }
    std::vector<int> count = coverage_counts(g);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) EXPECT_EQ(count[size_t(y * W + x)], 1) << "pixel " << x << ", " << y;
}

test::Geometry ccw_triangle() {
    test::Geometry g;
    g.clip = {{-0.5f, -0.5f, 0, 1}, {0.5f, -0.5f, 0, 1}, {0.0f, 0.5f, 0, 1}}; // CCW with y up (NDC)
    g.indices = {0, 1, 2};
    return g;
}

TEST(RasterCull, BackFrontNone) {
    test::Geometry ccw = ccw_triangle(), cw = ccw_triangle();
    cw.indices = {0, 2, 1};
    struct Case {
        const test::Geometry* g;
        Cull cull;
        bool drawn;
        uint8_t front;
    } cases[] = {{&ccw, Cull::None, true, 1}, {&cw, Cull::None, true, 0},    {&ccw, Cull::Back, true, 1},
                 {&cw, Cull::Back, false, 0}, {&ccw, Cull::Front, false, 1}, {&cw, Cull::Front, true, 0}};
    for (const Case& c : cases) {
        int wrong_flag = 0;
        raster::Framebuffer fb;
        auto shade = [&](const FragmentBatch& b) {
            for (int i = 0; i < b.count; ++i) {
                wrong_flag += b.front_facing[i] != c.front;
                b.rgb[0][i] = b.rgb[1][i] = b.rgb[2][i] = 1.0f;
            }
        };
        raster::FrameStats s = raster::render(fb, std::vector{c.g->draw(shade, c.cull)}, test::options(W, H));
        EXPECT_EQ(s.samples_shaded > 0, c.drawn);
        EXPECT_EQ(s.triangles_culled, c.drawn ? 0u : 1u);
        EXPECT_EQ(fb.at(W / 2, H / 2).r, c.drawn ? 1.0f : 0.0f);
        EXPECT_EQ(wrong_flag, 0);
    }
}

TEST(RasterDepth, TiesGoToTheFirstDrawn) {
    test::Geometry g;
    g.clip = {{-1, -1, 0.25f, 1}, {1, -1, 0.25f, 1}, {1, 1, 0.25f, 1}, {-1, 1, 0.25f, 1}};
    g.indices = {0, 1, 2, 0, 2, 3};
    test::Geometry twice = g; // the same quad twice in one draw: triangles 2, 3 tie with 0, 1
    twice.indices.insert(twice.indices.end(), g.indices.begin(), g.indices.end());
    auto by_prim = [](const FragmentBatch& b) {
        for (int i = 0; i < b.count; ++i)
            b.rgb[0][i] = float(b.prim[i] / 2), b.rgb[1][i] = b.rgb[2][i] = 0.0f;
    };
    raster::RasterOptions o = test::options(64, 64, 1, 3);
    o.tile_size = 8;
    raster::Framebuffer fb;
    raster::render(fb, std::vector{twice.draw(by_prim)}, o);
    for (float v : fb.rgb) ASSERT_EQ(v, 0.0f);

    // Across draws the first drawn wins too: red first gives red, green first gives green.
    for (bool red_first : {true, false}) {
        std::vector<raster::DrawCall> draws = {g.draw(test::constant({1, 0, 0})),
                                               g.draw(test::constant({0, 1, 0}))};
        if (!red_first) std::swap(draws[0], draws[1]);
        raster::render(fb, draws, o);
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x)
                ASSERT_EQ(fb.at(x, y), red_first ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)) << x << ", " << y;
    }
}

TEST(RasterDepth, LessTestAndFarPlane) {
    test::Geometry near_quad, far_quad, on_far;
    for (auto [g, z] : {std::pair{&near_quad, -0.5f}, {&far_quad, 0.5f}, {&on_far, 1.0f}}) {
        g->clip = {{-1, -1, z, 1}, {1, -1, z, 1}, {1, 1, z, 1}, {-1, 1, z, 1}};
        g->indices = {0, 1, 2, 0, 2, 3};
    }
    raster::Framebuffer fb;
    raster::FrameStats s = raster::render(
        fb, std::vector{far_quad.draw(test::constant({0, 0, 1})), near_quad.draw(test::constant({1, 0, 0}))},
        test::options(16, 16));
    EXPECT_EQ(fb.at(3, 3), glm::vec3(1, 0, 0)); // nearer, drawn later: wins
    EXPECT_EQ(s.samples_shaded, 256u);          // each visible sample shaded exactly once
    EXPECT_EQ(s.samples_covered, 512u);
    // Window depth 1 equals the cleared depth: GL_LESS rejects it.
    raster::render(fb, std::vector{on_far.draw(test::constant({1, 1, 1}))}, test::options(16, 16));
    for (float v : fb.rgb) ASSERT_EQ(v, 0.0f);
}

TEST(RasterDegenerate, NothingAndNoNaN) {
    const float nan = std::nanf(""), inf = INFINITY;
    test::Geometry g;
    g.clip = {
        {-0.5f, -0.5f, 0, 1},  {0.0f, 0.0f, 0, 1},   {0.5f, 0.5f, 0, 1},  // 0-2: collinear
        {0.1f, 0.1f, 0, 1},    {0.1f, 0.1f, 0, 1},   {0.1f, 0.1f, 0, 1},  // 3-5: one point
        {nan, 0.0f, 0, 1},     {0.5f, 0.0f, 0, 1},   {0.0f, 0.5f, 0, 1},  // 6-8: NaN
        {inf, 0.0f, 0, 1},     {0.5f, 0.0f, 0, 1},   {0.0f, 0.5f, 0, 1},  // 9-11: infinity
        {-0.5f, -0.5f, 0, 0},  {0.5f, -0.5f, 0, 0},  {0.0f, 0.5f, 0, 0},  // 12-14: w = 0
        {-0.5f, -0.5f, 0, -1}, {0.5f, -0.5f, 0, -1}, {0.0f, 0.5f, 0, -1}, // 15-17: behind the eye
    };
    // 18-20: a sliver between two sample rows (y = 5.6 .. 5.9 px), no sample centre inside.
    for (auto [x, y] : {std::pair{1.0f, 5.6f}, {30.0f, 5.7f}, {15.0f, 5.9f}})
        g.clip.push_back(clip_at(x, y, W, H));
    for (uint32_t i = 0; i < g.clip.size(); ++i) g.indices.push_back(i);
    g.nvary = 1;
    g.vary.assign(g.clip.size(), 1.0f);
    raster::Framebuffer fb;
    raster::FrameStats s =
        raster::render(fb, std::vector{g.draw(test::constant({1, 1, 1}))}, test::options(W, H));
    EXPECT_EQ(s.samples_covered, 0u);
    EXPECT_EQ(s.samples_shaded, 0u);
    EXPECT_EQ(s.triangles_in, 7u);
    EXPECT_EQ(s.triangles_rejected + s.triangles_degenerate, 7u);
    for (float v : fb.rgb) ASSERT_EQ(v, 0.0f);
}

TEST(RasterDegenerate, ThinSliversGiveFiniteVaryings) {
    // Needle triangles that do cover samples: barycentrics must stay finite and within [0, 1].
    test::Geometry g;
    g.nvary = 1;
    for (int i = 0; i < 16; ++i) {
        float y = 0.5f + 2.0f * float(i); // a row of sample centres, inside the needle near x = 16
        uint32_t base = uint32_t(g.clip.size());
        g.clip.push_back(clip_at(0.3f, y, W, H));
        g.clip.push_back(clip_at(31.7f, y + float(i + 1) / 256.0f, W, H));
        g.clip.push_back(clip_at(16.0f, y - 1.0f / 256.0f, W, H));
        g.vary.insert(g.vary.end(), {0.0f, 1.0f, 2.0f});
        g.indices.insert(g.indices.end(), {base, base + 1, base + 2});
    }
    int bad = 0, shaded = 0;
    auto check = [&](const FragmentBatch& b) {
        for (int i = 0; i < b.count; ++i) {
            ++shaded;
            float s = b.bary[0][i] + b.bary[1][i] + b.bary[2][i];
            bad += !std::isfinite(b.vary[0][i]) || b.vary[0][i] < 0.0f || b.vary[0][i] > 2.0f ||
                   std::abs(s - 1.0f) > 1e-5f;
            b.rgb[0][i] = b.rgb[1][i] = b.rgb[2][i] = 1.0f;
        }
    };
    raster::Framebuffer fb;
    raster::render(fb, std::vector{g.draw(check)}, test::options(W, H));
    EXPECT_GT(shaded, 0);
    EXPECT_EQ(bad, 0);
}

TEST(RasterDegenerate, PerspectiveSliversFallBackToExactWeights) {
    // Needles thinner than the 1/256-pixel snapping, off the sub-pixel grid, with the apex 1000x nearer
    // the camera (w = 1e-3, same window position). A sample the snapped needle covers but the exact one
    // does not extrapolates the perspective-correct weights; where that puts the point behind the eye
    // (sum of lambda_j / w_j <= 0, computed here from the exact vertices), the weights must be the exact,
    // non-negative ones of the snapped triangle. Everywhere: finite, summing to 1.
    struct Needle {
        glm::dvec2 p[3];
        double inv_w[3];
    };
    std::vector<Needle> needles;
    test::Geometry g;
    g.nvary = 1;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int i = 0; i < 400; ++i) {
        float y = 0.5f + float(i % 32) + (u(rng) - 0.5f) / 128.0f; // near a row of sample centres
        float h = (u(rng) - 0.5f) / 128.0f;                        // apex within 1/256 px of the base
        glm::vec2 p[3] = {{0.3f + u(rng), y},
                          {30.7f + u(rng), y + (u(rng) - 0.5f) / 64.0f},
                          {4.0f + 24.0f * u(rng), y + h}};
        float w[3] = {1.0f, 1.0f, 1e-3f};
        uint32_t base = uint32_t(g.clip.size());
        Needle n;
        for (int j = 0; j < 3; ++j) {
            g.clip.push_back(clip_at(p[j].x, p[j].y, W, H) * w[j]);
            n.p[j] = glm::dvec2(p[j]);
            n.inv_w[j] = 1.0 / double(w[j]);
        }
        needles.push_back(n);
        g.vary.insert(g.vary.end(), {0.0f, 1.0f, 2.0f});
        g.indices.insert(g.indices.end(), {base, base + 1, base + 2});
    }
    int bad = 0, shaded = 0, behind = 0;
    auto check = [&](const FragmentBatch& b) {
        for (int i = 0; i < b.count; ++i) {
            ++shaded;
            const Needle& n = needles[b.prim[i]];
            glm::dvec2 q(b.x[i], b.y[i]), e1 = n.p[1] - n.p[0], e2 = n.p[2] - n.p[0], d = q - n.p[0];
            double area = e1.x * e2.y - e2.x * e1.y;
            double l1 = (d.x * e2.y - e2.x * d.y) / area, l2 = (e1.x * d.y - d.x * e1.y) / area;
            double den = (1.0 - l1 - l2) * n.inv_w[0] + l1 * n.inv_w[1] + l2 * n.inv_w[2];
            float w0 = b.bary[0][i], w1 = b.bary[1][i], w2 = b.bary[2][i];
            float mag = std::max(1.0f, std::abs(w0) + std::abs(w1) + std::abs(w2));
            bad += !std::isfinite(b.vary[0][i]) || std::abs(w0 + w1 + w2 - 1.0f) > 1e-5f * mag;
            if (den < -0.01) {
                ++behind;
                bad += w0 < 0.0f || w1 < 0.0f || w2 < 0.0f || b.vary[0][i] < 0.0f || b.vary[0][i] > 2.0f;
            }
            b.rgb[0][i] = b.rgb[1][i] = b.rgb[2][i] = 1.0f;
        }
    };
    raster::Framebuffer fb;
    raster::render(fb, std::vector{g.draw(check)}, test::options(W, H));
    EXPECT_GT(behind, 0); // the case this test is about does occur
    EXPECT_EQ(bad, 0) << "of " << shaded << " samples, " << behind << " behind the eye";
}

} // namespace
} // namespace lobe
