// Helpers shared by the rasterizer tests.
#pragma once

#include "runtime/raster/raster.h"

#include <glm/glm.hpp>
#include <vector>

namespace lobe::test {

// Clip position (w = 1) of image position (x right, y down, in pixels) of a width x height image.
inline glm::vec4 clip_at(float x, float y, int width, int height, float z = 0.0f) {
    return {2.0f * x / float(width) - 1.0f, 1.0f - 2.0f * y / float(height), z, 1.0f};
}

// Owns the arrays a DrawCall points into.
struct Geometry {
    std::vector<glm::vec4> clip;
    std::vector<float> vary;
    int nvary = 0;
    std::vector<uint32_t> indices;

    raster::DrawCall draw(raster::ShadeFn shade, raster::Cull cull = raster::Cull::None,
                          raster::Interpolation interp = raster::Interpolation::Perspective) const {
        raster::DrawCall d;
        d.clip = clip;
        d.varyings = vary;
        d.nvary = nvary;
        d.indices = indices;
        d.cull = cull;
        d.interpolation = interp;
        d.shade = std::move(shade);
        return d;
    }
};

// A shader writing one constant colour.
inline raster::ShadeFn constant(glm::vec3 c) {
    return [c](const raster::FragmentBatch& b) {
        for (int i = 0; i < b.count; ++i) b.rgb[0][i] = c.r, b.rgb[1][i] = c.g, b.rgb[2][i] = c.b;
    };
}

// A shader writing varyings 0..2 (missing ones as 0).
inline raster::ShadeFn varyings_as_rgb(int nvary) {
    return [nvary](const raster::FragmentBatch& b) {
        for (int c = 0; c < 3; ++c)
            for (int i = 0; i < b.count; ++i) b.rgb[c][i] = c < nvary ? b.vary[c][i] : 0.0f;
    };
}

inline raster::RasterOptions options(int width, int height, int samples = 1, int threads = 1) {
    raster::RasterOptions o;
    o.width = width;
    o.height = height;
    o.samples = samples;
    o.threads = threads;
    return o;
}

// Renders each triangle of `g` on its own and counts, per pixel (at y * width + x), how many of them
// shaded it.
inline std::vector<int> coverage_counts(const Geometry& g, int width, int height) {
    std::vector<int> count(size_t(width * height), 0);
    for (size_t t = 0; t < g.indices.size(); t += 3) {
        Geometry one = g;
        one.indices = {g.indices[t], g.indices[t + 1], g.indices[t + 2]};
        raster::Framebuffer fb;
        raster::render(fb, std::vector{one.draw([&](const raster::FragmentBatch& b) {
                           for (int i = 0; i < b.count; ++i) {
                               ++count[size_t(int(b.y[i]) * width + int(b.x[i]))];
                               b.rgb[0][i] = b.rgb[1][i] = b.rgb[2][i] = 1.0f;
                           }
                       })},
                       options(width, height));
    }
    return count;
}

} // namespace lobe::test
