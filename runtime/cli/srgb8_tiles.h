// The 8-bit sRGB image of a render taken tile by tile as the rasterizer finishes them
// (raster::RasterOptions::tile_pixels), for outputs that are 8-bit anyway (PNG): no float image of
// the whole frame is kept, only the bytes the file gets, the same as to_srgb8 of that float image.
// It also counts what warn_bad_pixels counts on a float image: pixels with a NaN or Inf, and the
// others with a negative component.
#pragma once

#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>

#include "runtime/image/srgb.h"
#include "runtime/raster/raster.h"

namespace lobe {

// What `lobe render` warns about, per pixel: a NaN or Inf component (nonfinite), else a negative one.
inline void count_bad_pixel(const float* p, size_t& nonfinite, size_t& negative) {
    if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])))
        ++nonfinite;
    else if (p[0] < 0 || p[1] < 0 || p[2] < 0)
        ++negative;
}

class Srgb8Tiles {
  public:
    Srgb8Tiles(int width, int height)
        : width_(width), height_(height), bytes_(new uint8_t[size_t(width) * size_t(height) * 3]) {}
    // Called concurrently for disjoint tiles; every pixel of the image is given once per frame.
    void take(const raster::TilePixels& t) {
        size_t nonfinite = 0, negative = 0;
        for (int y = 0; y < t.h; ++y) {
            const float* row = t.rgb + 3 * size_t(y) * size_t(t.w);
            to_srgb8(row, 3 * size_t(t.w),
                     bytes_.get() + 3 * (size_t(t.y0 + y) * size_t(width_) + size_t(t.x0)));
            for (int x = 0; x < t.w; ++x) count_bad_pixel(row + 3 * x, nonfinite, negative);
        }
        nonfinite_ += nonfinite, negative_ += negative;
    }
    const uint8_t* bytes() const { return bytes_.get(); }
    int width() const { return width_; }
    int height() const { return height_; }
    size_t nonfinite() const { return nonfinite_; }
    size_t negative() const { return negative_; }

  private:
    int width_, height_;
    std::unique_ptr<uint8_t[]> bytes_; // uninitialized: every pixel is written by its tile
    std::atomic<size_t> nonfinite_{0}, negative_{0};
};

} // namespace lobe
