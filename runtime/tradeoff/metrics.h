// Error of a rendered image against a reference: RMSE, max / mean absolute error, PSNR, SSIM, and a
// false-colour picture of the per-pixel error. Images are lobe::ImageData (linear float RGB).
#pragma once

#include "runtime/image/image_io.h"

namespace lobe::tradeoff {

struct ErrorMetrics {
    double rmse = 0;     // sqrt(mean over all w*h*3 values of (a - b)^2), as OIIO's compare
    double max_abs = 0;  // max over all values of |a - b|
    double mean_abs = 0; // mean over all values of |a - b|
    double psnr = 0;     // psnr_from_rmse(rmse): +inf when the images are identical
    double ssim = 0;     // ssim(a, b): NaN when an image is smaller than the 11x11 window
};

// All of the above. Throws ImageError when the sizes differ or a pixel buffer does not match its size.
// Every value is computed in double from the float pixels as given (no clamping), except SSIM (below).
ErrorMetrics measure_error(const ImageData& image, const ImageData& reference);

// PSNR with peak 1.0 (the linear value of white): 20 log10(1 / rmse). +inf for rmse == 0 (format_number in
// report.h prints it as "inf"); NaN for a negative or NaN rmse.
double psnr_from_rmse(double rmse);

// Mean SSIM (Wang, Bovik, Sheikh, Simoncelli 2004) of the luminance of two images, the variant of
// scikit-image's structural_similarity(gaussian_weights=True, sigma=1.5, use_sample_covariance=False,
// data_range=1.0):
//   - each image is reduced to Y = 0.2126 R + 0.7152 G + 0.0722 B of its values clamped to [0, 1];
//   - window: 11x11 Gaussian, sigma 1.5 (separable, 1-D weights exp(-x^2 / (2 sigma^2)), x in -5..5,
//     normalized to sum 1); means, population (co)variances (divide by the weight sum, not N - 1);
//   - C1 = (0.01 L)^2, C2 = (0.03 L)^2 with L = 1;
//   - the result is the mean of the SSIM map over the windows lying wholly inside the image, i.e. over the
//     (w - 10) x (h - 10) centres at least 5 pixels from every border (no padding, so no border rule;
//     skimage filters with reflection and then crops those 5 pixels, which gives the same numbers).
// Returns NaN when either side is smaller than 11 pixels. Throws ImageError when the sizes differ.
double ssim(const ImageData& a, const ImageData& b);

// How error_image maps an error to the colour map's [0, 1].
struct ErrorScale {
    double max = 1.0; // this error (and above) gets the top colour; 0 the bottom one
};

// A false-colour picture of the per-pixel error e = max over channels of |a - b|: viridis(e / scale.max),
// clamped to [0, 1]; a non-finite e (a NaN in either image) gets the top colour. A scale.max <= 0 (or NaN)
// maps e == 0 to the bottom colour and any other e to the top one. For a sweep, pass one scale for all
// configurations (e.g. the largest max_abs of the sweep) so the pictures compare. The colours are stored
// linear (sRGB-decoded), so write_image's 8-bit sRGB PNG shows the colour map's own sRGB values.
// Throws ImageError when the sizes differ.
ImageData error_image(const ImageData& a, const ImageData& b, ErrorScale scale);

} // namespace lobe::tradeoff
