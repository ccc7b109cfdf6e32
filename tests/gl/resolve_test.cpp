// resolve_rgba: flip + k×k box filter, without GL.
#include "runtime/gl/resolve.h"

#include <gtest/gtest.h>

namespace lobe::gl {
namespace {

// An RGBA image of w × h whose value at GL row r (bottom-up), column c, channel ch is f(r, c, ch).
template <class F> std::vector<float> make(int w, int h, F f) {
    std::vector<float> rgba(size_t(w * h * 4));
    for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c)
            for (int ch = 0; ch < 4; ++ch) rgba[size_t((r * w + c) * 4 + ch)] = f(r, c, ch);
    return rgba;
}

TEST(GlResolve, FlipsRowsAndDropsAlpha) {
    const auto rgba = make(3, 2, [](int r, int c, int ch) { return float(r * 100 + c * 10 + ch); });
    const std::vector<float> rgb = resolve_rgba(rgba, 3, 2, 1);
    ASSERT_EQ(rgb.size(), 3u * 2u * 3u);
    // Output row 0 is GL row 1.
    EXPECT_EQ(rgb[0], 100.0f);
    EXPECT_EQ(rgb[1], 101.0f);
    EXPECT_EQ(rgb[2], 102.0f);
    EXPECT_EQ(rgb[3 * 3 + 0], 0.0f); // output row 1, column 0 = GL row 0
    EXPECT_EQ(rgb[3 * 3 + 2 * 3 + 2], 22.0f);
}

TEST(GlResolve, AveragesEachBlock) {
    // 4 × 2 samples -> 2 × 1 pixels with k = 2.
    const auto rgba = make(4, 2, [](int r, int c, int ch) { return ch == 0 ? float(r * 4 + c) : 1.0f; });
    const std::vector<float> rgb = resolve_rgba(rgba, 2, 1, 2);
    ASSERT_EQ(rgb.size(), 6u);
    EXPECT_EQ(rgb[0], (0.0f + 1.0f + 4.0f + 5.0f) / 4.0f);
    EXPECT_EQ(rgb[3], (2.0f + 3.0f + 6.0f + 7.0f) / 4.0f);
    EXPECT_EQ(rgb[1], 1.0f);
}

TEST(GlResolve, SumsTopRowFirst) {
    // The order matters for rounding: 1e8 + 1 - 1e8 differs from 1 + (1e8 - 1e8). Top sample row first.
    // k = 2, one pixel: GL rows 1 (top) and 0 (bottom).
    const auto rgba = make(2, 2, [](int r, int c, int ch) {
        if (ch != 0) return 0.0f;
        if (r == 1) return c == 0 ? 1e8f : 1.0f; // top row: 1e8, 1
        return c == 0 ? -1e8f : 0.0f;            // bottom row: -1e8, 0
    });
    const std::vector<float> rgb = resolve_rgba(rgba, 1, 1, 2);
    EXPECT_EQ(rgb[0], (((1e8f + 1.0f) + -1e8f) + 0.0f) * 0.25f);
}

TEST(GlResolve, TooFewSamplesGivesEmpty) {
    EXPECT_TRUE(resolve_rgba(std::vector<float>(4 * 4, 0.0f), 2, 2, 2).empty());
}

} // namespace
} // namespace lobe::gl
