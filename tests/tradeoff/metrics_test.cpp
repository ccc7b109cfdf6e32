// RMSE, max / mean abs error, PSNR (oracles and OIIO's compare), the false-colour error image.
#include "runtime/image/compare.h"
#include "runtime/image/srgb.h"
#include "runtime/tradeoff/colormap.h"
#include "runtime/tradeoff/metrics.h"
#include "synthetic_images.h"

#include <cmath>
#include <gtest/gtest.h>

namespace lobe::tradeoff {
namespace {

using namespace test;

ImageData constant(int w, int h, float v) {
    return {w, h, std::vector<float>(size_t(w * h * 3), v)};
}

TEST(Metrics, ConstantOffset) {
    ImageData a = synth_reference(), b = a;
    for (float& v : b.rgb) v += 0.125f; // rounded to float: within 1e-7 of 0.125 for values up to 1.2
    ErrorMetrics m = measure_error(b, a);
    EXPECT_NEAR(m.rmse, 0.125, 1e-7);
    EXPECT_NEAR(m.max_abs, 0.125, 1e-7);
    EXPECT_NEAR(m.mean_abs, 0.125, 1e-7);
    EXPECT_NEAR(m.psnr, 20 * std::log10(1 / 0.125), 1e-5);
}

TEST(Metrics, KnownValuesOnConstants) {
    // 23 of the 24 values off by 0.25, one by 0.5 (all exact in binary).
    ImageData a = constant(4, 2, 0.5f), b = a;
    for (size_t i = 0; i < b.rgb.size(); ++i) b.rgb[i] = i % 2 ? 0.75f : 0.25f; // |d| = 0.25 everywhere
    b.rgb[0] = 0.0f;                                                            // one value off by 0.5
    ErrorMetrics m = measure_error(b, a);
    double n = 24;
    EXPECT_DOUBLE_EQ(m.rmse, std::sqrt((23 * 0.0625 + 0.25) / n));
    EXPECT_DOUBLE_EQ(m.max_abs, 0.5);
    EXPECT_DOUBLE_EQ(m.mean_abs, (23 * 0.25 + 0.5) / n);
    EXPECT_DOUBLE_EQ(m.psnr, 20 * std::log10(1 / m.rmse));
}

TEST(Metrics, IdenticalImages) {
    ImageData a = synth_reference();
    ErrorMetrics m = measure_error(a, a);
    EXPECT_EQ(m.rmse, 0);
    EXPECT_EQ(m.max_abs, 0);
    EXPECT_EQ(m.mean_abs, 0);
    EXPECT_TRUE(std::isinf(m.psnr) && m.psnr > 0);
    EXPECT_EQ(m.ssim, 1);
}

TEST(Metrics, PsnrFromRmse) {
    EXPECT_DOUBLE_EQ(psnr_from_rmse(0.1), 20);
    EXPECT_DOUBLE_EQ(psnr_from_rmse(1), 0);
    EXPECT_DOUBLE_EQ(psnr_from_rmse(0.001), 60);
    EXPECT_EQ(psnr_from_rmse(0), std::numeric_limits<double>::infinity());
    EXPECT_TRUE(std::isnan(psnr_from_rmse(-1)));
    EXPECT_TRUE(std::isnan(psnr_from_rmse(std::nan(""))));
}

TEST(Metrics, AgreesWithOiioCompare) {
    ImageData a = synth_reference(), b = synth_noisy(a);
    ErrorMetrics m = measure_error(b, a);
    CompareResult c = compare_images(b, a);
    EXPECT_NEAR(m.rmse, c.rms_error, 1e-6);
    EXPECT_NEAR(m.max_abs, c.max_error, 1e-6);
    EXPECT_NEAR(m.mean_abs, c.mean_error, 1e-6);
    // Not c.psnr: OIIO takes the image's own largest value as the peak (1.28 here), lobe a fixed 1.0.
    EXPECT_NEAR(m.psnr, 20 * std::log10(1 / c.rms_error), 1e-4);
}

TEST(Metrics, NaNPixelIsNotHidden) {
    ImageData a = synth_reference(), b = a;
    b.rgb[7] = std::nanf("");
    ErrorMetrics m = measure_error(b, a);
    EXPECT_TRUE(std::isnan(m.rmse));
    EXPECT_TRUE(std::isnan(m.max_abs));
    EXPECT_TRUE(std::isnan(m.mean_abs));
}

TEST(Metrics, SizeMismatchThrows) {
    EXPECT_THROW(measure_error(constant(3, 3, 0), constant(3, 4, 0)), ImageError);
}

TEST(Colormap, ViridisEndsAndMiddle) {
    auto c0 = viridis(0), c1 = viridis(1), mid = viridis(0.5);
    EXPECT_DOUBLE_EQ(c0[0], 0.267004); // _viridis_data[0]
    EXPECT_DOUBLE_EQ(c0[2], 0.329415);
    EXPECT_DOUBLE_EQ(c1[0], 0.993248); // _viridis_data[255]
    EXPECT_DOUBLE_EQ(c1[1], 0.906157);
    EXPECT_DOUBLE_EQ(mid[1], 0.566949); // _viridis_data[128]
    EXPECT_EQ(viridis(-3), c0);
    EXPECT_EQ(viridis(7), c1);
    EXPECT_EQ(viridis(std::nan("")), c0);
    auto q = viridis(1.0 / 32); // halfway between the first two points
    EXPECT_NEAR(q[1], (0.004874 + 0.094955) / 2, 1e-12);
}

TEST(Colormap, LightnessIncreases) {
    // Perceptually ordered: luma of the sRGB values rises monotonically.
    double prev = -1;
    for (int i = 0; i <= 64; ++i) {
        auto c = viridis(i / 64.0);
        double luma = 0.2126 * srgb_decode(c[0]) + 0.7152 * srgb_decode(c[1]) + 0.0722 * srgb_decode(c[2]);
        EXPECT_GT(luma, prev) << i;
        prev = luma;
    }
}

TEST(ErrorImage, MapsMaxChannelErrorThroughViridis) {
    ImageData a = constant(4, 1, 0.5f), b = a;
    // Pixel 0: no error. Pixel 1: 0.1 in green only. Pixel 2: 0.4 (above the scale). Pixel 3: NaN.
    b.rgb[4] = 0.6f;
    b.rgb[6] = 0.9f;
    b.rgb[9] = std::nanf("");
    ImageData e = error_image(b, a, {0.2});
    ASSERT_EQ(e.width, 4);
    ASSERT_EQ(e.height, 1);
    auto expect_colour = [&](int p, double t) {
        auto c = viridis(t);
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(e.rgb[size_t(3 * p + k)], srgb_decode(c[size_t(k)]), 1e-6) << p << " " << k;
            // Written as 8-bit sRGB, the colour map's own value comes back.
            EXPECT_EQ(linear_to_srgb8(e.rgb[size_t(3 * p + k)]), int(std::floor(255 * c[size_t(k)] + 0.5)));
        }
    };
    expect_colour(0, 0.0);
    expect_colour(1, (0.6f - 0.5f) / 0.2);
    expect_colour(2, 1.0);
    expect_colour(3, 1.0);
}

TEST(ErrorImage, ZeroScale) {
    ImageData a = constant(2, 1, 0.5f), b = a;
    b.rgb[3] = 0.5001f;
    ImageData e = error_image(b, a, {0});
    auto lo = viridis(0), hi = viridis(1);
    EXPECT_NEAR(e.rgb[0], srgb_decode(lo[0]), 1e-6);
    EXPECT_NEAR(e.rgb[3], srgb_decode(hi[0]), 1e-6);
}

} // namespace
} // namespace lobe::tradeoff
