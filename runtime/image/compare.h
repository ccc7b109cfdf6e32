// Image comparison with OIIO's ImageBufAlgo::compare and idiff's pass/fail rule.
#pragma once

#include "runtime/image/image_io.h"

#include <cstdint>
#include <filesystem>
#include <string>

namespace lobe {

// OSL's test-suite defaults: a value differing by more than `fail` counts its pixel as failed; the images
// fail if more than `failpercent` % of the pixels failed or any value differs by more than `hardfail`.
struct CompareThresholds {
    float fail = 0.004f;
    float hardfail = 0.01f;
    float failpercent = 0.02f;
};

struct CompareResult {
    bool pass = false;
    bool size_mismatch = false;
    double max_error = 0, mean_error = 0, rms_error = 0, psnr = 0;
    int max_x = 0, max_y = 0, max_channel = 0; // where max_error occurs (y: row from the top)
    uint64_t fail_count = 0;                   // pixels with some value differing by more than `fail`
    uint64_t pixels = 0;
    std::string summary() const; // one line for test output
};

// Compares the pixel values as given (for in-memory images: linear float).
CompareResult compare_images(const ImageData& a, const ImageData& b, const CompareThresholds& t = {});
// Compares two files' stored values the way idiff does (8-bit files as value / 255, no decoding).
CompareResult compare_image_files(const std::filesystem::path& a, const std::filesystem::path& b,
                                  const CompareThresholds& t = {});

} // namespace lobe
