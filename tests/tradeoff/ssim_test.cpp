// SSIM against an independent implementation (scikit-image) and its trivial oracles.
#include "runtime/tradeoff/metrics.h"
#include "synthetic_images.h"

#include <cmath>
#include <gtest/gtest.h>

namespace lobe::tradeoff {
namespace {

using namespace test;

// From `/usr/bin/python3 tests/tradeoff/ssim_reference.py` (scikit-image 0.19.3, Debian 12 python3-skimage):
// structural_similarity(Y(a), Y(b), gaussian_weights=True, sigma=1.5, use_sample_covariance=False,
// data_range=1.0) with Y = 0.2126 R + 0.7152 G + 0.0722 B of the values clamped to [0, 1]; skimage crops
// (11 - 1) / 2 = 5 pixels per border before the mean, as ssim() does.
//   noisy    ssim 0.8543386166 rmse 0.0565721575 max_abs 0.0800000131 mean_abs 0.0509319172
//   psnr 24.9479451573 blurred  ssim 0.7481798638 rmse 0.0484860542 max_abs 0.1119434834 mean_abs
//   0.0327136676 psnr 26.2876631464 contrast ssim 0.8819233807 rmse 0.1238346732 max_abs 0.2500000000
//   mean_abs 0.1034773285 psnr 18.1431547502
struct Reference {
    const char* name;
    ImageData (*distort)(const ImageData&);
    double ssim, rmse, max_abs, mean_abs, psnr;
};

const Reference references[] = {
    {"noisy", synth_noisy, 0.8543386166, 0.0565721575, 0.0800000131, 0.0509319172, 24.9479451573},
    {"blurred", synth_blurred, 0.7481798638, 0.0484860542, 0.1119434834, 0.0327136676, 26.2876631464},
    {"contrast", synth_contrast, 0.8819233807, 0.1238346732, 0.2500000000, 0.1034773285, 18.1431547502},
};

TEST(Ssim, MatchesScikitImage) {
    ImageData a = synth_reference();
    for (const Reference& r : references) {
        ImageData b = r.distort(a);
        EXPECT_NEAR(ssim(a, b), r.ssim, 1e-6) << r.name;
        ErrorMetrics m = measure_error(b, a);
        EXPECT_NEAR(m.ssim, r.ssim, 1e-6) << r.name;
        EXPECT_NEAR(m.rmse, r.rmse, 1e-8) << r.name;
        EXPECT_NEAR(m.max_abs, r.max_abs, 1e-8) << r.name;
        EXPECT_NEAR(m.mean_abs, r.mean_abs, 1e-8) << r.name;
        EXPECT_NEAR(m.psnr, r.psnr, 1e-6) << r.name;
    }
}

TEST(Ssim, IdenticalImagesGiveOne) {
    ImageData a = synth_reference();
    EXPECT_DOUBLE_EQ(ssim(a, a), 1.0);
    ImageData flat{20, 15, std::vector<float>(20 * 15 * 3, 0.25f)};
    EXPECT_DOUBLE_EQ(ssim(flat, flat), 1.0); // zero variance: C1, C2 keep it defined
}

TEST(Ssim, SymmetricAndBelowOne) {
    ImageData a = synth_reference(), b = synth_noisy(a);
    EXPECT_DOUBLE_EQ(ssim(a, b), ssim(b, a));
    EXPECT_LT(ssim(a, b), 1.0);
}

TEST(Ssim, ValuesAboveOneAreClamped) {
    // Red past 1 is clamped: raising it further changes nothing.
    ImageData a = synth_reference(), b = a;
    for (size_t i = 0; i < b.rgb.size(); i += 3)
        if (b.rgb[i] >= 1.0f) b.rgb[i] += 5.0f;
    EXPECT_DOUBLE_EQ(ssim(a, b), 1.0);
}

TEST(Ssim, OnlyWholeWindowsCount) {
    // Pixel (0, 0) lies in exactly one whole window (centred at (5, 5)), at its smallest weight g(5)^2: a
    // change there still lowers SSIM (borders are not ignored), but less than one at the centre, which
    // lies in 121 windows.
    ImageData a = synth_reference(), corner = a, centre = a;
    at(corner, 0, 0, 1) += 0.5f;
    at(centre, 24, 20, 1) += 0.5f;
    double sc = ssim(a, corner), sm = ssim(a, centre);
    EXPECT_LT(sc, 1.0);
    EXPECT_GT(sc, sm);
}

TEST(Ssim, SmallerThanTheWindowIsNaN) {
    ImageData a{10, 40, std::vector<float>(10 * 40 * 3, 0.5f)};
    EXPECT_TRUE(std::isnan(ssim(a, a)));
    ImageData b{11, 11, std::vector<float>(11 * 11 * 3, 0.5f)};
    EXPECT_DOUBLE_EQ(ssim(b, b), 1.0); // exactly one window
}

TEST(Ssim, SizeMismatchThrows) {
    ImageData a{12, 12, std::vector<float>(12 * 12 * 3)}, b{12, 13, std::vector<float>(12 * 13 * 3)};
    EXPECT_THROW(ssim(a, b), ImageError);
    ImageData bad{12, 12, std::vector<float>(5)};
    EXPECT_THROW(ssim(a, bad), ImageError);
}

} // namespace
} // namespace lobe::tradeoff
