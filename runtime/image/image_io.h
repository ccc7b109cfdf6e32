// Image files: .png written in-process by libpng (png_write.h), everything else through OpenImageIO
// (backend.h). Pixels in memory are linear float RGB, rows top to bottom.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace lobe {

class ImageError : public std::runtime_error {
  public:
    explicit ImageError(const std::string& message) : std::runtime_error(message) {}
};

struct ImageData {
    int width = 0;
    int height = 0;
    std::vector<float> rgb; // width * height * 3
};

// Format from the extension (case-insensitive): .png .jpg .jpeg .tif .tiff are written as 8-bit sRGB
// (see linear_to_srgb8), .exr as 32-bit float and .hdr as RGBE, both linear. The file is written under a
// temporary name in the same folder and renamed into place, so a failed write never leaves a partial file
// (nor replaces an existing one). Throws ImageError with the path and the reason.
void write_image(const std::filesystem::path& path, int width, int height, const float* rgb_linear);
void write_image(const std::filesystem::path& path, const ImageData& image);
// A .png file from its 8-bit sRGB bytes (rows top to bottom, 3 a pixel), as write_image writes a .png
// of the linear pixels those bytes are linear_to_srgb8 of: the same file.
void write_png_srgb8(const std::filesystem::path& path, int width, int height, const uint8_t* srgb);

// Throws the ImageError write_image would for an unknown extension or a missing folder, so a caller
// can refuse before spending time on a render.
void check_output_path(const std::filesystem::path& path);

// Reads any format OIIO reads: integer pixel formats are taken as sRGB-encoded and decoded to linear, float
// formats as linear. Grey images are expanded to RGB; channels past the third (alpha) are dropped.
ImageData read_image(const std::filesystem::path& path);

} // namespace lobe
