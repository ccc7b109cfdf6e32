// Tile-based, multi-threaded, deterministic triangle rasterizer with OpenGL's conventions, so that an
// OpenGL back end (Mesa llvmpipe) can be compared with it pixel by pixel. docs/rasterizer.md pins down every
// convention (pixel centres, fill rule, clipping, depth, sample grid, row order).
//
// Visibility first: each tile resolves which triangle covers each sample (depth LESS, submission order
// breaks ties) into a visibility buffer, then shades every visible sample exactly once, in batches of up to
// kMaxBatch fragments of one draw call (SoA arrays), then box-filters the samples into pixels.
#pragma once

#include <cstdint>
#include <functional>
#include <glm/glm.hpp>

#include "runtime/raster/big_buffer.h"
#include <memory>
#include <span>
#include <vector>

namespace lobe::raster {

enum class Cull { None, Back, Front };            // front faces are counter-clockwise in window coordinates
enum class Interpolation { Perspective, Linear }; // Linear = GLSL `noperspective`

inline constexpr int kMaxBatch = 256;
inline constexpr int kMaxSampleGrid = 16384; // width * k and height * k must not exceed this

// A batch of visible fragments of one draw call. Arrays have `count` entries; the vary/bary arrays and rgb
// are 64-byte aligned and padded to kMaxBatch, so a shader may process whole vectors past `count`.
struct FragmentBatch {
    int count = 0;
    int draw = 0;                          // index of the draw call in the span given to render()
    int thread = 0;                        // 0 .. threads-1: the calling worker, for per-thread scratch
    const float* const* vary = nullptr;    // vary[k][i]: varying k of fragment i (nvary arrays)
    const float* bary[3] = {};             // weights of the triangle's vertices indices[3*prim + j] (sum 1);
                                           // null unless DrawCall::barycentrics
    const uint32_t* prim = nullptr;        // triangle index within the draw (into indices / 3)
    const uint8_t* front_facing = nullptr; // 1 if the triangle is front-facing (CCW)
    const float* x = nullptr;              // fragment position in image pixels: x right,
    const float* y = nullptr;              // y down (row 0 at the top), pixel centres at +0.5
    const float* depth = nullptr;          // window depth in [0, 1] (glDepthRange(0, 1))
    float* rgb[3] = {};                    // output: linear RGB per fragment, written by the shader
};

// Called concurrently from several worker threads; must write rgb for all `count` fragments.
using ShadeFn = std::function<void(const FragmentBatch&)>;

struct DrawCall {
    std::span<const glm::vec4> clip; // clip-space position per vertex (the vertex shader's gl_Position)
    std::span<const float> varyings; // nvary floats per vertex, vertex after vertex
    int nvary = 0;
    std::span<const uint32_t> indices; // 3 per triangle
    Cull cull = Cull::None;
    Interpolation interpolation = Interpolation::Perspective;
    bool barycentrics = true; // the shade callback reads FragmentBatch::bary (3 more planes per triangle)
    ShadeFn shade;
};

// A finished tile's pixels, for RasterOptions::tile_pixels: the w x h pixels at image column x0, row
// y0 (rows top to bottom), linear RGB, 3 * w floats a row, valid during the call only.
struct TilePixels {
    int x0 = 0, y0 = 0, w = 0, h = 0;
    const float* rgb = nullptr;
    int thread = 0; // the worker that finished the tile: 0 .. threads-1
};

struct RasterOptions {
    int width = 0;
    int height = 0;
    int samples = 1;            // per pixel: 1, 4, 9, 16, ... (k x k regular grid)
    int threads = 0;            // 0: std::thread::hardware_concurrency()
    int tile_size = 0;          // tile side in pixels; 0: chosen from samples (the image never depends on it)
    glm::vec3 background{0.0f}; // linear RGB of samples no triangle covers
    // Called after each tile, from the worker that finished it (so possibly concurrently).
    std::function<void(int tiles_done, int tiles_total)> progress;
    // When set, each finished tile's pixels go to it instead of to the Framebuffer, which is sized but
    // gets no pixels (its rgb is left empty): for a caller that turns them into 8-bit anyway, no float
    // image of the whole frame exists (23 MB at 1600x1200, each page of it faulted in and zero-filled
    // by the kernel first). Called from the worker that finished the tile, so possibly concurrently;
    // tiles own disjoint pixels. The pixels are the same floats as the Framebuffer's would be.
    std::function<void(const TilePixels&)> tile_pixels;
};

// resize() leaves the floats uninitialized (the rasterizer writes every pixel of a frame, and
// zero-filling a 1600x1200 frame first cost about a tenth of a whole-process render), on the
// memory of big_buffer.h.
using PixelBuffer = BigVector<float>;

// Linear float RGB image, rows top to bottom, 3 floats per pixel.
struct Framebuffer {
    int width = 0;
    int height = 0;
    PixelBuffer rgb; // width * height * 3, rows top to bottom; resize() does not clear it
    glm::vec3 at(int x, int y) const {
        const float* p = &rgb[3 * (size_t(y) * size_t(width) + size_t(x))];
        return {p[0], p[1], p[2]};
    }
};

struct FrameStats {
    uint64_t triangles_in = 0;         // submitted
    uint64_t triangles_rejected = 0;   // entirely outside the clip volume, or non-finite
    uint64_t triangles_clipped = 0;    // crossed a plane of the view volume and were clipped
    uint64_t triangles_culled = 0;     // by the cull mode (counted per piece of a clipped triangle)
    uint64_t triangles_degenerate = 0; // zero area after snapping, or no sample inside the bounding box
    uint64_t triangles_setup = 0;      // rasterized (clipped pieces counted one by one)
    uint64_t samples_covered = 0;      // coverage tests passed (before the depth test)
    uint64_t samples_shaded = 0;       // visible samples, each shaded once
    uint64_t batches = 0;              // shade calls
    int threads = 0;
    // Milliseconds. setup and bin are wall-clock; raster, shade and resolve are summed over worker threads.
    double setup_ms = 0, raster_ms = 0, shade_ms = 0, resolve_ms = 0, total_ms = 0;
};

namespace detail {
struct RasterState;
}

// Keeps its working memory (set-up triangles, bins, per-thread tile buffers) from one frame to the next,
// so rendering many frames does not pay for allocating and page-faulting it each time. One render at a
// time per object.
class Rasterizer {
  public:
    Rasterizer();
    ~Rasterizer();
    Rasterizer(const Rasterizer&) = delete;
    Rasterizer& operator=(const Rasterizer&) = delete;

    // Renders the draws in order into `out` (resized to width x height). Throws std::invalid_argument for bad
    // options or inconsistent draw data; an exception thrown by a shade callback is rethrown here.
    FrameStats render(Framebuffer& out, std::span<const DrawCall> draws, const RasterOptions& options);

  private:
    std::unique_ptr<detail::RasterState> state_;
};

// One frame with a temporary Rasterizer.
FrameStats render(Framebuffer& out, std::span<const DrawCall> draws, const RasterOptions& options);

} // namespace lobe::raster
