// A small anti-aliased raster for the PNG plot: lines, discs and rings over an sRGB float buffer.
#pragma once

#include "runtime/image/image_io.h"

#include <array>
#include <vector>

namespace lobe::tradeoff {

using Colour = std::array<double, 3>; // sRGB-encoded, [0, 1]

// Pixel (x, y) covers [x, x+1) x [y, y+1); shapes are blended by coverage (distance to the shape's edge,
// one pixel of ramp) in sRGB space, as SVG renderers blend.
class Canvas {
  public:
    Canvas(int width, int height, Colour background);

    int width() const { return width_; }
    int height() const { return height_; }
    void line(double x0, double y0, double x1, double y1, double thickness, Colour c);
    void dashed_line(double x0, double y0, double x1, double y1, double thickness, double dash, double gap,
                     Colour c);
    void disc(double cx, double cy, double radius, Colour c);
    void ring(double cx, double cy, double radius, double thickness, Colour c);

    std::vector<float>& srgb() { return srgb_; } // w * h * 3, rows top to bottom
    // Decoded to linear, so write_image's 8-bit sRGB file holds these colours.
    ImageData to_image() const;

  private:
    void blend(int x, int y, double alpha, Colour c);
    template <class Coverage> void shade(double x0, double y0, double x1, double y1, Colour c, Coverage cov);

    int width_, height_;
    std::vector<float> srgb_;
};

} // namespace lobe::tradeoff
