// How a vertex's window position is rounded before snapping: one FMA for a vertex the vertex shader
// wrote, two roundings for one the clipper made, as llvmpipe does (tests/runtime/snap_cases.h).
#include "snap_cases.h"

#include <gtest/gtest.h>

namespace lobe {
namespace {

using namespace test::snap;

// The cases exercise the rule only if the two roundings snap kEdgeX to different 1/256 steps.
TEST(RasterSnap, TheCasesSitOnASnappingBoundary) {
    EXPECT_EQ(snapped_fused(kEdgeX), kColumn * 256 + 1);
    EXPECT_EQ(snapped_two_roundings(kEdgeX), kColumn * 256);
    EXPECT_EQ(snapped_fused(kColumnX), kColumn * 256);
    EXPECT_EQ(snapped_two_roundings(kColumnX), kColumn * 256);
    // The clipper's vertex of the second case: x = kOutsideX + 1/4 (kColumnX - kOutsideX), in float.
    const float t = 0.25f, clipped = kOutsideX + t * (kColumnX - kOutsideX);
    EXPECT_EQ(clipped, kEdgeX);
}

void expect_column(const Case& c) {
    const std::vector<int> covered = cpu_coverage(c);
    for (int y = 0; y < kSize; ++y) {
        const bool want = y >= c.first_row && y <= c.last_row;
        EXPECT_EQ(covered[size_t(y * kSize + kColumn)], want ? 1 : 0) << "row " << y;
        EXPECT_EQ(covered[size_t(y * kSize + kColumn + 1)], 0) << "row " << y;
    }
}

TEST(RasterSnap, ShaderVerticesAreMappedWithOneFma) {
    expect_column(shader_vertex_case());
}

TEST(RasterSnap, ClipperVerticesAreMappedWithTwoRoundings) {
    expect_column(clipper_vertex_case());
}

} // namespace
} // namespace lobe
