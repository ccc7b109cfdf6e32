// The per-tile stages: visibility (coverage + depth into a visibility buffer), shading of the visible
// samples in batches, and the box-filter resolve into the framebuffer.
#pragma once

#include "runtime/raster/big_buffer.h"
#include "runtime/raster/setup.h"

#include <array>
#include <deque>
#include <functional>
#include <memory>
#include <span>
#include <vector>

namespace lobe::raster::detail {

// The triangles set up by one chunk of the input, and for each tile the ones whose bounding box touches it.
struct Chunk {
    BigVector<SetupTri> tris;
    std::deque<std::array<glm::vec3, 3>> clip_weights; // SetupTri::bary of the clipped triangles
    std::vector<std::vector<uint32_t>> bins;           // per tile: indices into tris, in submission order
    uint64_t rejected = 0, clipped = 0, culled = 0, degenerate = 0;
};

// Everything the tile workers read; nothing in it is written during the tile stages except the
// framebuffer, where every tile owns a disjoint set of pixels.
struct Frame {
    std::span<const DrawCall> draws;
    std::span<const Chunk> chunks;
    Viewport vp;   // sample grid
    int k = 1;     // samples per pixel side
    int tile = 64; // tile side in samples (a multiple of k)
    int tiles_x = 0, tiles_y = 0;
    int width = 0, height = 0; // pixels
    glm::vec3 background{0.0f};
    float* out = nullptr; // width * height * 3, rows top to bottom; null when tile_pixels is set
    const std::function<void(const TilePixels&)>* tile_pixels = nullptr; // RasterOptions::tile_pixels
};

struct TileStats {
    uint64_t covered = 0, shaded = 0, batches = 0;
    double raster_ms = 0, shade_ms = 0, resolve_ms = 0;
};

// Per-thread scratch memory, reused from tile to tile and from frame to frame.
class TileWorker {
  public:
    explicit TileWorker(int thread) : thread_(thread) {}
    ~TileWorker();
    TileWorker(const TileWorker&) = delete;
    TileWorker& operator=(const TileWorker&) = delete;
    // Sizes the buffers for a frame; then run() any of its tiles.
    void prepare(const Frame& frame);
    void run(int tile, TileStats& stats);

  private:
    void rasterize(const SetupTri& t, uint32_t id, int sx0, int sy0, int tw, int th, TileStats& stats);
    void group_by_draw(int sx0, int sy0, int tw, int th);
    void shade(int sx0, int sy0, int tw, int th, TileStats& stats);
    template <int kNv> void interpolate(const DrawCall& draw, int n);
    void flush(const DrawCall& draw, int draw_index, int n, TileStats& stats);
    void resolve(int sx0, int sy0, int tw, int th);

    const Frame* frame_ = nullptr;
    int thread_;
    // Where the current tile's pixels go: the framebuffer, or tile_rgb_ when they are handed to
    // Frame::tile_pixels. Pixel (col, row) of the image is at out_ + 3 * ((row - row0) * stride + col -
    // col0).
    float* out_ = nullptr;
    size_t out_stride_ = 0;
    int out_col0_ = 0, out_row0_ = 0;
    std::vector<float> tile_rgb_;
    float* pixel(int col, int row) const {
        return out_ + 3 * (size_t(row - out_row0_) * out_stride_ + size_t(col - out_col0_));
    }
    std::vector<float> depth_;
    std::vector<uint32_t> vis_;         // per sample: 1 + index into tris_ of the visible triangle, 0: none
    std::vector<const SetupTri*> tris_; // the triangles binned to the current tile, in submission order
    const SetupTri* tri_at(size_t sample) const { return tris_[vis_[sample] - 1]; }
    // Attribute planes (planes.h) of the tile's visible triangles only, set up on first use: most
    // triangles of a large mesh cover no sample or are hidden, and planes for all of them were
    // hundreds of MB written once per frame. The same function on the same triangle gives the same
    // doubles in every tile, so where they are computed changes no value.
    // Returns the offset of the planes in planes_ (which may move when it grows: offsets stay valid).
    uint32_t plane_offset(uint32_t vis, const SetupTri& t, const DrawCall& draw);
    static constexpr uint32_t kNoPlanes = UINT32_MAX;
    std::vector<uint32_t> plane_at_; // per entry of tris_: its planes' offset in planes_, or kNoPlanes
    BigVector<double> planes_;       // every value read is written first
    size_t planes_used_ = 0;
    std::vector<float> color_;         // 3 floats per sample (supersampled frames only)
    std::vector<uint32_t> visible_;    // the visible samples in sample order
    std::vector<uint32_t> order_;      // the same grouped by draw call (stable)
    std::vector<uint32_t> draw_count_; // per draw call: its visible samples in this tile
    std::vector<uint32_t> draws_seen_; // the draw calls with visible samples in this tile
    float* dst_[kMaxBatch];            // batch fragment -> where its colour goes
    // Batch arrays (64-byte aligned, kMaxBatch floats each): vary[max_vary], bary[3], x, y, depth, rgb[3].
    float* arena_ = nullptr;
    size_t arena_arrays_ = 0;
    std::vector<float*> vary_;
    float *bary_[3] = {}, *x_ = nullptr, *y_ = nullptr, *depth_b_ = nullptr, *rgb_[3] = {};
    // Per batch fragment, for interpolate(): the sample centre and its triangle; the batch's runs of
    // fragments of one triangle: where each starts, and its planes' offset in planes_.
    alignas(64) double cx_[kMaxBatch], cy_[kMaxBatch], den_[kMaxBatch], rcp_[kMaxBatch];
    int runs_ = 0;
    int run_start_[kMaxBatch + 1];
    uint32_t run_planes_[kMaxBatch];
    const SetupTri* tri_[kMaxBatch];
    uint32_t prim_[kMaxBatch];
    uint8_t front_[kMaxBatch];
};

} // namespace lobe::raster::detail
