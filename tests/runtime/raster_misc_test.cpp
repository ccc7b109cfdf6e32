// Determinism across thread counts and tile sizes, batching, stats and argument checking.
#include "raster_test_util.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <stdexcept>
#include <tuple>

namespace lobe {
namespace {

using raster::FragmentBatch;

// Overlapping random triangles at random depths (some crossing the near plane or outside the view), with
// three varyings; the shader mixes varyings, primitive, facing and position non-linearly.
test::Geometry random_scene(unsigned seed, int triangles) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.3f, 1.3f), z(-1.6f, 1.6f), c(0.0f, 1.0f);
    test::Geometry g;
    g.nvary = 3;
    for (int i = 0; i < 3 * triangles; ++i) {
        float w = 0.3f + 2.0f * c(rng);
        g.clip.push_back({u(rng) * w, u(rng) * w, z(rng) * w, w});
        g.vary.insert(g.vary.end(), {c(rng), c(rng), c(rng)});
        g.indices.push_back(uint32_t(i));
    }
    return g;
}

void busy_shader(const FragmentBatch& b) {
    for (int i = 0; i < b.count; ++i) {
        float s = std::sin(13.0f * b.vary[0][i] + 0.01f * b.x[i]) * b.vary[1][i];
        b.rgb[0][i] = s * s + (b.front_facing[i] ? 0.5f : 0.0f);
        b.rgb[1][i] = std::sqrt(b.vary[2][i]) * b.depth[i] + 0.001f * float(b.prim[i] % 7);
        b.rgb[2][i] = b.bary[0][i] * b.vary[1][i] + 0.003f * b.y[i];
    }
}

struct Result {
    raster::Framebuffer fb;
    raster::FrameStats stats;
};

Result render_random(int threads, int tile, int samples = 4) {
    static const test::Geometry g = random_scene(11, 400);
    raster::RasterOptions o = test::options(203, 151, samples, threads);
    o.tile_size = tile;
    o.background = {0.1f, 0.2f, 0.3f};
    Result r;
    std::vector<raster::DrawCall> draws = {g.draw(busy_shader, raster::Cull::None),
                                           g.draw(busy_shader, raster::Cull::Back)};
    r.stats = raster::render(r.fb, draws, o);
    return r;
}

TEST(RasterThreads, BitIdenticalForAnyThreadCount) {
    Result one = render_random(1, 16);
    EXPECT_GT(one.stats.samples_shaded, 10000u);
    for (int threads : {2, 3, 7}) {
        Result r = render_random(threads, 16);
        EXPECT_EQ(r.stats.threads, threads);
        ASSERT_EQ(r.fb.rgb, one.fb.rgb) << threads << " threads";
        EXPECT_EQ(r.stats.samples_shaded, one.stats.samples_shaded);
        EXPECT_EQ(r.stats.samples_covered, one.stats.samples_covered);
        EXPECT_EQ(r.stats.batches, one.stats.batches);
    }
}

TEST(RasterThreads, TileSizeDoesNotChangeTheImage) {
    Result a = render_random(2, 16);
    for (int tile : {1, 5, 64, 1000}) EXPECT_EQ(render_random(2, tile).fb.rgb, a.fb.rgb) << "tile " << tile;
}

TEST(RasterThreads, ShaderRunsConcurrentlyWithDistinctThreadIndices) {
    test::Geometry g = random_scene(5, 50);
    std::atomic<int> bad{0};
    std::vector<std::atomic<int>> used(4);
    int nthreads = 4;
    auto shade = [&](const FragmentBatch& b) {
        if (b.thread < 0 || b.thread >= nthreads || b.count < 1 || b.count > raster::kMaxBatch || b.draw != 0)
            ++bad;
        else
            used[size_t(b.thread)]++;
        for (int i = 0; i < b.count; ++i) b.rgb[0][i] = b.rgb[1][i] = b.rgb[2][i] = 0.0f;
        // The arrays are 64-byte aligned, as documented.
        if (reinterpret_cast<uintptr_t>(b.rgb[0]) % 64 || reinterpret_cast<uintptr_t>(b.vary[0]) % 64) ++bad;
    };
    raster::RasterOptions o = test::options(256, 256, 1, nthreads);
    o.tile_size = 16;
    raster::Framebuffer fb;
    raster::FrameStats s = raster::render(fb, std::vector{g.draw(shade)}, o);
    EXPECT_EQ(bad.load(), 0);
    EXPECT_GE(s.batches, s.samples_shaded / raster::kMaxBatch);
}

TEST(RasterThreads, ReusedRasterizerMatchesFreshRenders) {
    // Buffers kept between frames of different sizes, sample counts, tile sizes and thread counts must not
    // leak anything from one frame into the next.
    raster::Rasterizer rasterizer;
    test::Geometry small = random_scene(21, 30);
    for (int round = 0; round < 2; ++round)
        for (auto [tile, threads, samples] : {std::tuple{16, 3, 4}, {5, 2, 1}, {64, 1, 9}}) {
            Result fresh = render_random(threads, tile, samples);
            raster::RasterOptions o = test::options(203, 151, samples, threads);
            o.tile_size = tile;
            o.background = {0.1f, 0.2f, 0.3f};
            static const test::Geometry g = random_scene(11, 400);
            raster::Framebuffer fb;
            rasterizer.render(
                fb,
                std::vector{g.draw(busy_shader, raster::Cull::None), g.draw(busy_shader, raster::Cull::Back)},
                o);
            EXPECT_EQ(fb.rgb, fresh.fb.rgb);
            raster::Framebuffer other; // a different frame in between
            rasterizer.render(other, std::vector{small.draw(busy_shader)}, test::options(40, 30, 1, 2));
        }
}

TEST(RasterTilePixels, SamePixelsAsTheFramebufferEachOnce) {
    // RasterOptions::tile_pixels hands each finished tile over instead of writing the framebuffer: the
    // tiles put together are the framebuffer's floats, bit for bit, every pixel given exactly once
    // (1 sample per pixel writes straight into the tile; 4 and 9 resolve into it), the framebuffer
    // gets none, and a reused rasterizer goes back to the framebuffer when the option is unset.
    static const test::Geometry g = random_scene(11, 400);
    raster::Rasterizer rasterizer;
    for (auto [tile_, threads_, samples_] : {std::tuple{16, 3, 4}, {5, 2, 1}, {64, 1, 9}, {7, 2, 1}}) {
        const int tile = tile_, threads = threads_,
                  samples = samples_; // clang 14: lambdas capture no bindings
        const Result want = render_random(threads, tile, samples);
        raster::RasterOptions o = test::options(203, 151, samples, threads);
        o.tile_size = tile;
        o.background = {0.1f, 0.2f, 0.3f};
        std::vector<float> got(want.fb.rgb.size(), -1.0f);
        std::vector<std::atomic<int>> given(got.size() / 3);
        std::atomic<int> bad{0};
        o.tile_pixels = [&](const raster::TilePixels& t) {
            if (t.thread < 0 || t.thread >= threads || t.x0 < 0 || t.y0 < 0 || t.x0 + t.w > 203 ||
                t.y0 + t.h > 151)
                return void(++bad);
            for (int y = 0; y < t.h; ++y)
                for (int x = 0; x < t.w; ++x) {
                    const size_t p = size_t(t.y0 + y) * 203 + size_t(t.x0 + x);
                    ++given[p];
                    for (int c = 0; c < 3; ++c)
                        got[3 * p + size_t(c)] = t.rgb[3 * (size_t(y) * size_t(t.w) + x) + c];
                }
        };
        raster::Framebuffer fb;
        const std::vector<raster::DrawCall> draws = {g.draw(busy_shader, raster::Cull::None),
                                                     g.draw(busy_shader, raster::Cull::Back)};
        rasterizer.render(fb, draws, o);
        EXPECT_EQ(bad.load(), 0);
        EXPECT_TRUE(fb.rgb.empty());
        EXPECT_EQ(fb.width, 203);
        EXPECT_EQ(fb.height, 151);
        EXPECT_TRUE(
            std::all_of(given.begin(), given.end(), [](const std::atomic<int>& n) { return n == 1; }));
        EXPECT_TRUE(std::equal(got.begin(), got.end(), want.fb.rgb.begin(), want.fb.rgb.end()))
            << tile << " " << threads << " " << samples;
        o.tile_pixels = nullptr;
        rasterizer.render(fb, draws, o);
        EXPECT_TRUE(std::equal(fb.rgb.begin(), fb.rgb.end(), want.fb.rgb.begin(), want.fb.rgb.end()));
    }
}

TEST(RasterStats, CountsAddUp) {
    Result r = render_random(2, 16, 1);
    const raster::FrameStats& s = r.stats;
    EXPECT_EQ(s.triangles_in, 800u);
    EXPECT_GT(s.triangles_culled, 0u);  // the second draw culls back faces
    EXPECT_GT(s.triangles_clipped, 0u); // random depths cross the near and far planes
    EXPECT_GT(s.triangles_rejected, 0u);
    EXPECT_LE(s.samples_shaded, uint64_t(203 * 151));
    EXPECT_LE(s.samples_shaded, s.samples_covered);
    EXPECT_GT(s.total_ms, 0.0);
}

TEST(RasterErrors, BadArguments) {
    test::Geometry g = random_scene(1, 2);
    raster::Framebuffer fb;
    auto draws = std::vector{g.draw(busy_shader)};
    EXPECT_THROW(raster::render(fb, draws, test::options(16, 16, 2)), std::invalid_argument);
    EXPECT_THROW(raster::render(fb, draws, test::options(0, 16)), std::invalid_argument);
    EXPECT_THROW(raster::render(fb, draws, test::options(8193, 16, 4)), std::invalid_argument);
    test::Geometry bad = g;
    bad.indices.push_back(999);
    bad.indices.push_back(0);
    bad.indices.push_back(1);
    EXPECT_THROW(raster::render(fb, std::vector{bad.draw(busy_shader)}, test::options(16, 16)),
                 std::invalid_argument);
    bad = g;
    bad.vary.pop_back();
    EXPECT_THROW(raster::render(fb, std::vector{bad.draw(busy_shader)}, test::options(16, 16)),
                 std::invalid_argument);
    EXPECT_THROW(raster::render(fb, std::vector{g.draw(nullptr)}, test::options(16, 16)),
                 std::invalid_argument);
}

TEST(RasterErrors, ShaderExceptionPropagates) {
    test::Geometry g = random_scene(2, 100);
    raster::Framebuffer fb;
    auto thrower = [](const FragmentBatch&) { throw std::runtime_error("shader failed"); };
    EXPECT_THROW(raster::render(fb, std::vector{g.draw(thrower)}, test::options(64, 64, 1, 3)),
                 std::runtime_error);
}

TEST(RasterImage, RowZeroIsTheTop) {
    // A triangle in the upper half of NDC (y > 0) lands in the first image rows.
    test::Geometry g;
    g.clip = {{-1, 0.5f, 0, 1}, {1, 0.5f, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}};
    g.indices = {0, 1, 2, 0, 2, 3};
    raster::Framebuffer fb;
    raster::render(fb, std::vector{g.draw(test::constant({1, 1, 1}))}, test::options(8, 8));
    for (int y = 0; y < 8; ++y) EXPECT_EQ(fb.at(4, y).r, y < 2 ? 1.0f : 0.0f) << y;
}

} // namespace
} // namespace lobe
