#include "runtime/raster/tile.h"

#include "runtime/raster/planes.h"
#include "runtime/raster/sample_resolve.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <type_traits>

namespace lobe::raster::detail {

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

TileWorker::~TileWorker() {
    std::free(arena_);
}

void TileWorker::prepare(const Frame& frame) {
    frame_ = &frame;
    size_t n = size_t(frame.tile) * size_t(frame.tile);
    if (depth_.size() < n + 8) depth_.resize(n + 8), vis_.resize(n + 8); // + padding for rasterize()
    if (frame.k > 1 && color_.size() < 3 * n) color_.resize(3 * n);
    const size_t tile_pixels = n / size_t(frame.k * frame.k);
    if (frame.tile_pixels && tile_rgb_.size() < 3 * tile_pixels) tile_rgb_.resize(3 * tile_pixels);
    visible_.reserve(n), order_.reserve(n);
    int max_vary = 0;
    for (const DrawCall& d : frame.draws) max_vary = std::max(max_vary, d.nvary);
    size_t arrays = size_t(max_vary) + 3 + 3 + 3;
    if (arrays > arena_arrays_) {
        std::free(arena_);
        arena_ = static_cast<float*>(std::aligned_alloc(64, arrays * kMaxBatch * sizeof(float)));
        if (!arena_) throw std::bad_alloc();
        arena_arrays_ = arrays;
    }
    float* p = arena_;
    auto take = [&p] {
        float* q = p;
        p += kMaxBatch;
        return q;
    };
    vary_.clear();
    for (int k = 0; k < max_vary; ++k) vary_.push_back(take());
    for (float*& b : bary_) b = take();
    x_ = take(), y_ = take(), depth_b_ = take();
    for (float*& c : rgb_) c = take();
}

void TileWorker::run(int tile, TileStats& stats) {
    int tx = tile % frame_->tiles_x, ty = tile / frame_->tiles_x;
    int sx0 = tx * frame_->tile, sy0 = ty * frame_->tile;
    int tw = std::min(frame_->tile, frame_->vp.width - sx0),
        th = std::min(frame_->tile, frame_->vp.height - sy0);
    size_t n = size_t(tw) * size_t(th);
    const int k = frame_->k;
    if (frame_->tile_pixels) { // this tile's pixels only, top image row first
        out_ = tile_rgb_.data(), out_stride_ = size_t(tw / k);
        out_col0_ = sx0 / k, out_row0_ = frame_->height - (sy0 + th) / k;
    } else {
        out_ = frame_->out, out_stride_ = size_t(frame_->width), out_col0_ = 0, out_row0_ = 0;
    }

    auto t0 = std::chrono::steady_clock::now();
    std::fill_n(depth_.begin(), n, 1.0f); // glClearDepth(1) with GL_LESS
    std::fill_n(vis_.begin(), n, 0u);
    tris_.clear();
    for (const Chunk& chunk : frame_->chunks)
        for (uint32_t i : chunk.bins[size_t(tile)]) {
            tris_.push_back(&chunk.tris[i]);
            rasterize(chunk.tris[i], uint32_t(tris_.size()), sx0, sy0, tw, th, stats);
        }
    stats.raster_ms += ms_since(t0);
    plane_at_.assign(tris_.size(), kNoPlanes);
    planes_used_ = 0;

    auto t1 = std::chrono::steady_clock::now();
    shade(sx0, sy0, tw, th, stats);
    stats.shade_ms += ms_since(t1);

    auto t2 = std::chrono::steady_clock::now();
    resolve(sx0, sy0, tw, th);
    if (frame_->tile_pixels)
        (*frame_->tile_pixels)(TilePixels{out_col0_, out_row0_, tw / k, th / k, out_, thread_});
    stats.resolve_ms += ms_since(t2);
}

namespace {

// Narrows [lo, hi] to the samples i of a row where the edge function e + i * step is not negative.
inline void row_span(int64_t e, int64_t step, int& lo, int& hi) {
    if (step > 0) {
        if (e < 0)
            lo = int(std::max<int64_t>(lo, (-e + step - 1) / step)); // the first i with e + i step >= 0
    } else if (step < 0) {
        if (e < 0)
            hi = -1; // decreasing and already negative: no sample
        else
            hi = int(std::min<int64_t>(hi, e / -step)); // the last i with e + i step >= 0
    } else if (e < 0) {
        hi = -1;
    }
}

} // namespace

void TileWorker::rasterize(const SetupTri& t, uint32_t id, int sx0, int sy0, int tw, int th,
                           TileStats& stats) {
    int x0 = std::max(t.x0, sx0), x1 = std::min(t.x1, sx0 + tw - 1);
    int y0 = std::max(t.y0, sy0), y1 = std::min(t.y1, sy0 + th - 1);
    if (x0 > x1 || y0 > y1) return;
    const int64_t step[3] = {t.a[0] * kSubpixelOne, t.a[1] * kSubpixelOne, t.a[2] * kSubpixelOne};
    const double dz1 = double(t.z[1]) - double(t.z[0]), dz2 = double(t.z[2]) - double(t.z[0]);
    // Depth is linear in window coordinates: z = z0 + lambda_1 dz1 + lambda_2 dz2 = zx * x + zy * y + zc.
    const double zx = t.l[0][0] * dz1 + t.l[1][0] * dz2, zy = t.l[0][1] * dz1 + t.l[1][1] * dz2;
    const double zc = double(t.z[0]) + t.l[0][2] * dz1 + t.l[1][2] * dz2;
    const int n = x1 - x0 + 1;
    uint64_t covered = 0;
    for (int y = y0; y <= y1; ++y) {
        int64_t X = int64_t(x0) * kSubpixelOne, Y = int64_t(y) * kSubpixelOne;
        const int64_t e0 = t.a[0] * X + t.b[0] * Y + t.c[0] + t.bias(0);
        const int64_t e1 = t.a[1] * X + t.b[1] * Y + t.c[1] + t.bias(1);
        const int64_t e2 = t.a[2] * X + t.b[2] * Y + t.c[2] + t.bias(2);
        const double zrow = zy * (double(y) + 0.5);
        const size_t row = size_t(y - sy0) * size_t(tw) + size_t(x0 - sx0);
        float* depth = depth_.data() + row;
        uint32_t* vis = vis_.data() + row;
        // The samples [lo, hi] of the row where no edge function is negative, exactly (integer bounds);
        // the samples outside it are outside the triangle, so their blocks are not scanned.
        int lo = 0, hi = n - 1;
        row_span(e0, step[0], lo, hi), row_span(e1, step[1], lo, hi), row_span(e2, step[2], lo, hi);
        // Branch-free blocks of 8 samples (one vector each way), so that short spans vectorize too: every
        // sample is tested, the buffers rewritten with their own value where the sample is outside the
        // triangle or the span, or hidden. The buffers have 8 samples of padding past the tile's end.
        for (int b = lo; b <= hi; b += 8) {
            for (int j = 0; j < 8; ++j) {
                const int i = b + j;
                const int64_t f0 = e0 + i * step[0], f1 = e1 + i * step[1], f2 = e2 + i * step[2];
                // all three >= 0: inside, or on an edge that owns the sample
                const bool inside = ((f0 | f1 | f2) >= 0) & (i < n);
                covered += inside;
                const double zs = zx * (double(x0 + i) + 0.5) + zrow + zc;
                const float z = std::clamp(float(zs), 0.0f, 1.0f); // glDepthRange(0, 1) clamps
                const bool wins = inside & (z < depth[i]);         // GL_LESS: on a tie the earlier draw stays
                depth[i] = wins ? z : depth[i];
                vis[i] = wins ? id : vis[i];
            }
        }
    }
    stats.covered += covered;
}

// Orders the tile's visible samples by draw call, keeping sample order within each (a stable counting
// sort: the draw calls are few per tile). Entries are (y << 16 | x) in tile coordinates.
void TileWorker::group_by_draw(int sx0, int sy0, int tw, int th) {
    visible_.resize(size_t(tw) * size_t(th));
    draws_seen_.clear();
    if (draw_count_.size() < frame_->draws.size()) draw_count_.assign(frame_->draws.size(), 0);
    // With one sample per pixel the background goes straight to the framebuffer in this same pass.
    const bool direct = frame_->k == 1;
    const glm::vec3 bg = frame_->background;
    size_t count = 0;
    uint32_t run_draw = 0, run = 0; // consecutive samples of one draw, counted locally
    for (int y = 0; y < th; ++y) {
        const uint32_t* row = vis_.data() + size_t(y) * size_t(tw);
        float* out = direct ? pixel(sx0, frame_->height - 1 - (sy0 + y)) : nullptr;
        for (int x = 0; x < tw; ++x) {
            if (!row[x]) {
                if (direct) out[3 * x] = bg.r, out[3 * x + 1] = bg.g, out[3 * x + 2] = bg.b;
                continue;
            }
            const SetupTri* t = tris_[row[x] - 1];
            visible_[count++] = uint32_t(y) << 16 | uint32_t(x);
            if (t->draw != run_draw || run == 0) {
                if (run > 0) draw_count_[run_draw] += run;
                run_draw = t->draw, run = 0;
                if (draw_count_[run_draw] == 0) draws_seen_.push_back(run_draw);
            }
            ++run;
        }
    }
    if (run > 0) draw_count_[run_draw] += run;
    visible_.resize(count);
    if (draws_seen_.size() <= 1) {
        order_.swap(visible_);
        for (uint32_t d : draws_seen_) draw_count_[d] = 0;
        return;
    }
    std::sort(draws_seen_.begin(), draws_seen_.end());
    uint32_t start = 0;
    for (uint32_t d : draws_seen_) {
        uint32_t c = draw_count_[d];
        draw_count_[d] = start; // now: where the draw's next sample goes
        start += c;
    }
    order_.resize(visible_.size());
    for (uint32_t e : visible_) {
        size_t s = size_t(e >> 16) * size_t(tw) + (e & 0xffff);
        order_[draw_count_[tri_at(s)->draw]++] = e;
    }
    for (uint32_t d : draws_seen_) draw_count_[d] = 0;
}

void TileWorker::shade(int sx0, int sy0, int tw, int th, TileStats& stats) {
    group_by_draw(sx0, sy0, tw, th);
    const bool direct = frame_->k == 1; // one sample per pixel: colours go straight to the framebuffer
    const float inv_k = 1.0f / float(frame_->k);
    const float height = float(frame_->vp.height);
    size_t i = 0;
    while (i < order_.size()) {
        const uint32_t e0 = order_[i];
        const uint32_t d = tri_at(size_t(e0 >> 16) * size_t(tw) + (e0 & 0xffff))->draw;
        const DrawCall& draw = frame_->draws[d];
        // The draw's fragments, with the varying count a compile-time constant for the usual counts.
        auto run = [&](auto nv_tag) {
            constexpr int kNv = decltype(nv_tag)::value; // < 0: not a constant
            // Locals, not members: with -fno-strict-aliasing every store below could otherwise change them.
            const uint32_t* const order = order_.data();
            const size_t count = order_.size();
            const uint32_t* const vis_at = vis_.data();
            const float* const depth = depth_.data();
            float* const out = out_;
            float* const color = color_.data();
            const size_t width = out_stride_, top_row = size_t(frame_->height - 1 - out_row0_);
            const int col0 = out_col0_;
            int f = 0;
            uint32_t last_vis = 0; // neighbouring samples mostly show the same triangle
            uint32_t planes = 0, prim = 0;
            uint8_t front = 0;
            const SetupTri* t = nullptr;
            for (; i < count; ++i) {
                const uint32_t e = order[i];
                const size_t s = size_t(e >> 16) * size_t(tw) + (e & 0xffff);
                const uint32_t vis = vis_at[s];
                if (vis != last_vis) { // a new run of one triangle's samples (every batch starts one)
                    t = tris_[vis - 1];
                    if (t->draw != d) break;
                    planes = plane_offset(vis, *t, draw), prim = t->prim, front = t->front, last_vis = vis;
                    run_start_[runs_++] = f;
                }
                const int sx = sx0 + int(e & 0xffff), sy = sy0 + int(e >> 16);
                cx_[f] = double(sx) + 0.5, cy_[f] = double(sy) + 0.5; // the sample centre
                run_planes_[runs_ - 1] = planes;
                tri_[f] = t;
                prim_[f] = prim;
                front_[f] = front;
                x_[f] = float(cx_[f]) * inv_k;            // exact: cx = sx + 0.5 < 2^14
                y_[f] = (height - float(cy_[f])) * inv_k; // image rows go down
                depth_b_[f] = depth[s];
                dst_[f] =
                    direct ? out + 3 * ((top_row - size_t(sy)) * width + size_t(sx - col0)) : color + 3 * s;
                if (++f == kMaxBatch) {
                    interpolate<kNv>(draw, f), flush(draw, int(d), f, stats), f = 0;
                    last_vis = 0, runs_ = 0; // the next batch starts a run
                }
            }
            if (f > 0) interpolate<kNv>(draw, f), flush(draw, int(d), f, stats);
            runs_ = 0;
        };
        switch (draw.nvary) {
        case 0: run(std::integral_constant<int, 0>{}); break;
        case 3: run(std::integral_constant<int, 3>{}); break;
        case 6: run(std::integral_constant<int, 6>{}); break;
        default: run(std::integral_constant<int, -1>{}); break;
        }
    }
}

// Interpolation (planes.h) of the batch's n fragments: each attribute's plane over the denominator's
// plane, one division per fragment. Fragments are taken in runs of the same triangle, whose planes are
// then constants, so each loop vectorizes across fragments; every lane does the same double operations
// in the same order as a scalar evaluation would, so the values are the same bits.
template <int kNv> void TileWorker::interpolate(const DrawCall& draw, int n) {
    const int nv = kNv >= 0 ? kNv : draw.nvary;
    const int nplanes = nv + (draw.barycentrics ? 3 : 0);
    const double* __restrict cx = cx_;
    const double* __restrict cy = cy_;
    double* __restrict den = den_;
    double* __restrict rcp = rcp_;
    run_start_[runs_] = n;
    for (int r = 0; r < runs_; ++r) {
        const double* P = planes_.data() + run_planes_[r];
        const int a = run_start_[r], b = run_start_[r + 1];
        const double p0 = P[0], p1 = P[1], p2 = P[2];
        for (int f = a; f < b; ++f) {
            den[f] = p0 * cx[f] + p1 * cy[f] + p2;
            rcp[f] = 1.0 / den[f]; // not a number where den is not positive and finite: replaced below
        }
        for (int k = 0; k < nplanes; ++k) {
            const double* q = P + 3 * (1 + k);
            const double q0 = q[0], q1 = q[1], q2 = q[2];
            float* __restrict out = k < nv ? vary_[size_t(k)] : bary_[k - nv];
            for (int f = a; f < b; ++f) out[f] = float((q0 * cx[f] + q1 * cy[f] + q2) * rcp[f]);
        }
    }
    int bad = 0; // counted in one vectorizable pass: there are none but at the edges of slivers
    for (int f = 0; f < n; ++f) bad += !((den[f] > 0.0) & (den[f] <= std::numeric_limits<double>::max()));
    if (bad == 0) [[likely]]
        return;
    float* const* bary = draw.barycentrics ? bary_ : nullptr;
    for (int f = 0; f < n; ++f)
        if (!(den[f] > 0.0 && den[f] <= std::numeric_limits<double>::max())) [[unlikely]]
            interpolate_exact(*tri_[f], draw, int(cx[f]), int(cy[f]), vary_.data(), bary, f);
}

uint32_t TileWorker::plane_offset(uint32_t vis, const SetupTri& t, const DrawCall& draw) {
    uint32_t& at = plane_at_[vis - 1];
    if (at == kNoPlanes) {
        const size_t n = plane_doubles(draw.nvary, draw.barycentrics);
        if (planes_.size() < planes_used_ + n) planes_.resize(std::max(2 * planes_.size(), planes_used_ + n));
        attribute_planes(t, draw, planes_.data() + planes_used_);
        at = uint32_t(planes_used_);
        planes_used_ += n;
    }
    return at;
}

void TileWorker::flush(const DrawCall& draw, int draw_index, int n, TileStats& stats) {
    FragmentBatch batch;
    batch.count = n;
    batch.draw = draw_index;
    batch.thread = thread_;
    batch.vary = vary_.data();
    for (int j = 0; j < 3; ++j) {
        batch.bary[j] = draw.barycentrics ? bary_[j] : nullptr;
        batch.rgb[j] = rgb_[j];
    }
    batch.prim = prim_;
    batch.front_facing = front_;
    batch.x = x_;
    batch.y = y_;
    batch.depth = depth_b_;
    draw.shade(batch);
    for (int f = 0; f < n; ++f) {
        float* c = dst_[f];
        c[0] = rgb_[0][f], c[1] = rgb_[1][f], c[2] = rgb_[2][f];
    }
    stats.shaded += uint64_t(n);
    stats.batches += 1;
}

void TileWorker::resolve(int sx0, int sy0, int tw, int th) {
    const size_t n = size_t(tw) * size_t(th);
    const glm::vec3 bg = frame_->background;
    const int k = frame_->k;
    if (k == 1) return; // shaded samples and the background are in the framebuffer already (shade())
    for (size_t s = 0; s < n; ++s) {
        if (vis_[s]) continue;
        color_[3 * s] = bg.r;
        color_[3 * s + 1] = bg.g;
        color_[3 * s + 2] = bg.b;
    }
    const std::ptrdiff_t row = std::ptrdiff_t(3) * tw;
    for (int py = 0; py < th / k; ++py) {
        // The tile stores rows bottom-up (GL window order); the pixel's top sample row is its last one.
        const float* top = color_.data() + (std::ptrdiff_t(py) * k + k - 1) * row;
        int image_row = frame_->height - 1 - (sy0 / k + py);
        float* out = pixel(sx0 / k, image_row);
        for (int px = 0; px < tw / k; ++px)
            resolve_pixel(top + std::ptrdiff_t(3) * px * k, -row, k, out + 3 * px);
    }
}

} // namespace lobe::raster::detail
