// PNG files written in-process with libpng, so that `lobe render -o X.png` (the default, and every
// example) never loads the OpenImageIO module (docs/architecture.md, "Run-time modules"). The other
// formats stay with OIIO. Compiled into both lobe_image and lobe_image_dl: write_image sends every
// .png here, whichever image_backend() the binary has.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace lobe {

// The PNG file of an 8-bit RGB image (rows top to bottom, 3 bytes a pixel), in memory, with the
// chunks OIIO 2.4's writer puts in (gAMA, sRGB, cHRM, oFFs, tEXt oiio:ColorSpace=sRGB) and its
// zlib settings (level 6, default strategy, libpng's adaptive filters): the file is the same, byte
// for byte, as the one OIIO wrote before (tests/runtime/png_write_test.cpp). Returns false with
// libpng's message in `error`; never throws, never longjmps out.
bool encode_png_srgb8(int width, int height, const uint8_t* rgb, std::vector<unsigned char>& out,
                      std::string& error);

// write_image for .png after its checks: linear_to_srgb8 per channel, encode_png_srgb8, then
// write_bytes_atomic (complete file or none). Throws ImageError "PATH: cannot write: why".
void write_png(const std::filesystem::path& path, int width, int height, const float* rgb_linear);
// The same from bytes already converted (write_png_srgb8 in image_io.h, after its checks).
void write_png_bytes(const std::filesystem::path& path, int width, int height, const uint8_t* srgb);

} // namespace lobe
