// What an image file name asks for: the encoding its extension selects (no image library here, so
// `lobe render` can refuse a bad -o before loading the image module or rendering).
#pragma once

#include <filesystem>
#include <string>

namespace lobe {

enum class Encoding { Srgb8, Float };

// The extension in lower case, with its dot ("" if none).
std::string lower_extension(const std::filesystem::path& p);

// .png .jpg .jpeg .tif .tiff: 8-bit sRGB; .exr .hdr: linear float. Throws ImageError otherwise.
Encoding encoding_for(const std::filesystem::path& path);

// Whether writing `path` needs the image module (OpenImageIO): false for .png, which write_image
// encodes in-process with libpng (png_write.h), true for the other formats. Throws as encoding_for.
bool needs_image_module(const std::filesystem::path& path);

} // namespace lobe
