// render(): validation, geometry stage (clip + setup + binning, in parallel over fixed-size chunks of the
// input), then the tile stages (in parallel over tiles). Chunks and tiles do not depend on the thread
// count and each tile's pixels depend only on the tile's own work, so the image is bit-identical for
// any number of threads.
#include "runtime/raster/raster.h"

#include <atomic>

#include "runtime/raster/clip.h"
#include "runtime/raster/parallel.h"
#include "runtime/raster/setup.h"
#include "runtime/raster/tile.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

namespace lobe::raster {

namespace detail {

// What a Rasterizer keeps between frames.
struct RasterState {
    std::vector<size_t> draw_start;
    std::vector<Chunk> chunks;
    std::vector<std::unique_ptr<TileWorker>> workers;
};

} // namespace detail

namespace {

using namespace detail;

// As many input triangles as set-up triangles fill one huge page (big_buffer.h): a chunk's SetupTri
// array is its largest buffer, and a part-used huge page is cleared by the kernel all the same.
constexpr size_t kChunkTriangles = (size_t(2) << 20) / sizeof(SetupTri);

int samples_per_side(int samples) {
    int k = int(std::lround(std::sqrt(double(samples))));
    if (samples < 1 || k * k != samples)
        throw std::invalid_argument("raster: samples must be a perfect square (1, 4, 9, 16, ...), got " +
                                    std::to_string(samples));
    return k;
}

void validate(std::span<const DrawCall> draws) {
    for (size_t d = 0; d < draws.size(); ++d) {
        const DrawCall& dc = draws[d];
        std::string where = "raster: draw " + std::to_string(d) + ": ";
        if (dc.indices.size() % 3 != 0)
            throw std::invalid_argument(where + "index count is not a multiple of 3");
        if (dc.nvary < 0 || dc.varyings.size() != dc.clip.size() * size_t(dc.nvary))
            throw std::invalid_argument(where + "varyings must hold nvary floats per vertex");
        for (uint32_t i : dc.indices)
            if (i >= dc.clip.size()) throw std::invalid_argument(where + "index out of range");
        if (!dc.indices.empty() && !dc.shade) throw std::invalid_argument(where + "no shade function");
    }
}

bool finite(const glm::vec4& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

// False when one edge function is negative at all four corner samples of the tile's part of the
// triangle's bounding box: edge functions are linear, so then no sample there is covered (exact, not a
// heuristic: a large triangle's bounding box spans many tiles it never touches).
bool touches_tile(const SetupTri& t, int sx0, int sy0, const Frame& f) {
    const int x0 = std::max(sx0, t.x0), x1 = std::min(sx0 + f.tile - 1, t.x1);
    const int y0 = std::max(sy0, t.y0), y1 = std::min(sy0 + f.tile - 1, t.y1);
    for (int e = 0; e < 3; ++e) {
        int64_t best = std::numeric_limits<int64_t>::min();
        for (int x : {x0, x1})
            for (int y : {y0, y1})
                best = std::max(best, t.a[e] * (int64_t(x) * kSubpixelOne) +
                                          t.b[e] * (int64_t(y) * kSubpixelOne) + t.c[e] + t.bias(e));
        if (best < 0) return false;
    }
    return true;
}

void bin(Chunk& chunk, const Frame& f) {
    chunk.bins.resize(size_t(f.tiles_x) * size_t(f.tiles_y));
    for (auto& b : chunk.bins) b.clear(); // keeps the capacity for the next frame
    for (uint32_t i = 0; i < chunk.tris.size(); ++i) {
        const SetupTri& t = chunk.tris[i];
        const int tx0 = t.x0 / f.tile, tx1 = t.x1 / f.tile, ty0 = t.y0 / f.tile, ty1 = t.y1 / f.tile;
        const bool one_tile = tx0 == tx1 && ty0 == ty1;
        for (int ty = ty0; ty <= ty1; ++ty)
            for (int tx = tx0; tx <= tx1; ++tx)
                if (one_tile || touches_tile(t, tx * f.tile, ty * f.tile, f))
                    chunk.bins[size_t(ty) * size_t(f.tiles_x) + size_t(tx)].push_back(i);
    }
}

// Clips, sets up and bins input triangles [first, last) (global numbering over all draws). The
// attribute planes are left to the tiles, for the triangles that turn out visible (tile.h).
void process_chunk(Chunk& chunk, const Frame& f, std::span<const size_t> draw_start, size_t first,
                   size_t last) {
    chunk.tris.clear();
    chunk.clip_weights.clear();
    chunk.tris.reserve(last - first);
    chunk.rejected = chunk.clipped = chunk.culled = chunk.degenerate = 0;
    size_t d = size_t(std::upper_bound(draw_start.begin(), draw_start.end(), first) - draw_start.begin()) - 1;
    for (size_t g = first; g < last; ++g) {
        while (g >= draw_start[d + 1]) ++d;
        const DrawCall& dc = f.draws[d];
        uint32_t prim = uint32_t(g - draw_start[d]);
        ClipVertex poly[kMaxPolygon];
        uint32_t any = 0, all = ~0u;
        bool ok = true;
        for (int j = 0; j < 3; ++j) {
            poly[j].pos = dc.clip[dc.indices[3 * size_t(prim) + size_t(j)]];
            poly[j].bary = glm::vec3(0.0f);
            poly[j].bary[j] = 1.0f;
            ok = ok && finite(poly[j].pos);
            uint32_t code = outcode(poly[j].pos);
            any |= code, all &= code;
        }
        if (!ok || all != 0) { // non-finite, or all three vertices outside one plane
            ++chunk.rejected;
            continue;
        }
        int n = 3;
        if (any != 0) {
            ++chunk.clipped;
            n = clip_polygon(poly, 3, any);
            if (n == 0) {
                ++chunk.rejected;
                continue;
            }
        }
        for (int i = 1; i + 1 < n; ++i) {
            SetupTri t;
            glm::vec3 w[3];
            switch (setup_triangle(poly[0], poly[i], poly[i + 1], f.vp, dc.cull, uint32_t(d), prim, t, w)) {
            case SetupResult::Ok:
                if (any == 0) {
                    t.bary = unclipped_weights(t.front);
                } else {
                    chunk.clip_weights.push_back({w[0], w[1], w[2]});
                    t.bary = chunk.clip_weights.back().data();
                }
                chunk.tris.push_back(t);
                break;
            case SetupResult::Culled: ++chunk.culled; break;
            case SetupResult::Degenerate: ++chunk.degenerate; break;
            }
        }
    }
    bin(chunk, f);
}

double ms_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

} // namespace

FrameStats Rasterizer::render(Framebuffer& out, std::span<const DrawCall> draws, const RasterOptions& opt) {
    auto t_start = std::chrono::steady_clock::now();
    if (opt.width <= 0 || opt.height <= 0)
        throw std::invalid_argument("raster: width and height must be > 0");
    int k = samples_per_side(opt.samples);
    if (int64_t(opt.width) * k > kMaxSampleGrid || int64_t(opt.height) * k > kMaxSampleGrid)
        throw std::invalid_argument("raster: width and height times sqrt(samples) must be <= " +
                                    std::to_string(kMaxSampleGrid));
    if (opt.threads < 0 || opt.tile_size < 0)
        throw std::invalid_argument("raster: negative threads or tile size");
    validate(draws);

    FrameStats stats;
    int threads = opt.threads > 0 ? opt.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    stats.threads = threads;

    Frame f;
    f.draws = draws;
    f.k = k;
    f.vp.width = opt.width * k;
    f.vp.height = opt.height * k;
    int tile_px = opt.tile_size > 0 ? opt.tile_size : std::max(4, 64 / k);
    f.tile = tile_px * k;
    f.tiles_x = (f.vp.width + f.tile - 1) / f.tile;
    f.tiles_y = (f.vp.height + f.tile - 1) / f.tile;
    f.width = opt.width;
    f.height = opt.height;
    f.background = opt.background;
    out.width = opt.width;
    out.height = opt.height;
    if (opt.tile_pixels) {
        out.rgb.clear(); // the pixels go to opt.tile_pixels
        f.tile_pixels = &opt.tile_pixels;
    } else {
        out.rgb.resize(size_t(opt.width) * size_t(opt.height) * 3); // every pixel is written by its tile
        f.out = out.rgb.data();
    }

    // Geometry stage.
    std::vector<size_t>& draw_start = state_->draw_start;
    draw_start.assign(draws.size() + 1, 0);
    for (size_t d = 0; d < draws.size(); ++d) draw_start[d + 1] = draw_start[d] + draws[d].indices.size() / 3;
    size_t total = draw_start.back();
    stats.triangles_in = total;
    std::vector<Chunk>& chunks = state_->chunks;
    chunks.resize((total + kChunkTriangles - 1) / kChunkTriangles);
    f.chunks = chunks;
    parallel_for(threads, int(chunks.size()), [&](int c, int) {
        size_t first = size_t(c) * kChunkTriangles;
        process_chunk(chunks[size_t(c)], f, draw_start, first, std::min(total, first + kChunkTriangles));
    });
    for (const Chunk& c : chunks) {
        stats.triangles_rejected += c.rejected;
        stats.triangles_clipped += c.clipped;
        stats.triangles_culled += c.culled;
        stats.triangles_degenerate += c.degenerate;
        stats.triangles_setup += c.tris.size();
    }
    auto t_setup = std::chrono::steady_clock::now();
    stats.setup_ms = ms_between(t_start, t_setup);

    // Tile stages.
    std::vector<std::unique_ptr<TileWorker>>& workers = state_->workers;
    while (int(workers.size()) < threads)
        workers.push_back(std::make_unique<TileWorker>(int(workers.size())));
    for (int t = 0; t < threads; ++t) workers[size_t(t)]->prepare(f);
    std::vector<TileStats> tile_stats(static_cast<size_t>(threads));
    const int tile_total = f.tiles_x * f.tiles_y;
    std::atomic<int> tiles_done{0};
    parallel_for(threads, tile_total, [&](int tile, int thread) {
        workers[size_t(thread)]->run(tile, tile_stats[size_t(thread)]);
        if (opt.progress) opt.progress(++tiles_done, tile_total);
    });
    for (const TileStats& s : tile_stats) {
        stats.samples_covered += s.covered;
        stats.samples_shaded += s.shaded;
        stats.batches += s.batches;
        stats.raster_ms += s.raster_ms;
        stats.shade_ms += s.shade_ms;
        stats.resolve_ms += s.resolve_ms;
    }
    stats.total_ms = ms_between(t_start, std::chrono::steady_clock::now());
    return stats;
}

Rasterizer::Rasterizer() : state_(std::make_unique<detail::RasterState>()) {}
Rasterizer::~Rasterizer() = default;

FrameStats render(Framebuffer& out, std::span<const DrawCall> draws, const RasterOptions& options) {
    Rasterizer r;
    return r.render(out, draws, options);
}

} // namespace lobe::raster
