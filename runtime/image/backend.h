// The image library behind image_io.h, compare.h and text.h, as a table of functions that throw
// nothing: each returns false with the message (what ImageError would say) in `error`.
//
// Two definitions of image_backend(), one per library (runtime/image/CMakeLists.txt):
// lobe_image calls OpenImageIO directly (the tests, and the module itself); lobe_image_dl loads
// liblobe_image_io.so on first use (the lobe executable, which so never links OpenImageIO).
#pragma once

#include "runtime/image/compare.h"
#include "runtime/image/image_io.h"
#include "runtime/image/text.h"

#include <string>
#include <vector>

namespace lobe {

struct ImageBackend {
    static constexpr int kAbi = 1; // bump when the table or a type it passes changes
    int abi = kAbi;
    int size = sizeof(ImageBackend);
    // write_image's checks on the path and size are done by the caller
    bool (*write)(const std::string& path, int width, int height, const float* rgb, std::string& error);
    bool (*read)(const std::string& path, ImageData& out, std::string& error);
    bool (*compare)(const ImageData& a, const ImageData& b, const CompareThresholds& t, CompareResult& out,
                    std::string& error);
    bool (*compare_files)(const std::string& a, const std::string& b, const CompareThresholds& t,
                          CompareResult& out, std::string& error);
    // false with an empty error: a label could not be drawn (draw_text's false)
    bool (*draw_text)(int width, int height, float* rgb, const std::vector<TextLabel>& labels,
                      const std::string& font, const float* colour, std::string& error);
};

// The table; lobe_image_dl's loads the module the first time (thread-safe) and throws ImageError
// naming the module when it cannot be loaded (each call again, with the same message).
const ImageBackend& image_backend();

// lobe_image_dl: throws the ImageError image_backend() would for a missing module file (a stat; the
// module is not loaded), so that a command can refuse before rendering rather than after it.
// lobe_image: nothing to check.
void check_image_backend();

} // namespace lobe
