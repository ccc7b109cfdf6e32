// Text drawn into an image (the tradeoff plot's labels), by the image library's TrueType renderer.
#pragma once

#include <string>
#include <vector>

namespace lobe {

enum class TextAlign { Left, Center, Right }; // of the text about x

struct TextLabel {
    int x = 0, y = 0; // baseline position in pixels, y from the top
    std::string text;
    TextAlign align = TextAlign::Left;
    int size = 12; // font height in pixels
};

// Draws every label, in `colour`, into the float RGB pixels (width * height * 3, rows top to bottom,
// changed in place) with the TrueType font file `font`. Returns false, leaving the rest unlabelled,
// at the first label the library cannot draw (a font it cannot open). Throws ImageError only when the
// image library itself cannot be loaded (modules/loader.h).
bool draw_text(int width, int height, float* rgb, const std::vector<TextLabel>& labels,
               const std::string& font, const float colour[3]);

} // namespace lobe
