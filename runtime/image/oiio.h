// The OpenImageIO implementations behind backend.h (lobe_image only). They throw ImageError.
#pragma once

#include "runtime/image/compare.h"
#include "runtime/image/image_io.h"
#include "runtime/image/text.h"

#include <filesystem>
#include <string>
#include <vector>

namespace lobe::oiio {

// write_image after its path and size checks (image_api.cpp)
void write_image(const std::filesystem::path& path, int width, int height, const float* rgb_linear);
ImageData read_image(const std::filesystem::path& path);
CompareResult compare_images(const ImageData& a, const ImageData& b, const CompareThresholds& t);
CompareResult compare_image_files(const std::filesystem::path& a, const std::filesystem::path& b,
                                  const CompareThresholds& t);
bool draw_text(int width, int height, float* rgb, const std::vector<TextLabel>& labels,
               const std::string& font, const float colour[3]);

} // namespace lobe::oiio
