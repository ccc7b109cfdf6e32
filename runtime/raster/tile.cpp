#include "runtime/raster/tile.h"

#include "runtime/raster/resolve.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <new>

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
    if (depth_.size() < n) depth_.resize(n), vis_.resize(n), color_.resize(3 * n);
    order_.reserve(n);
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

    auto t0 = std::chrono::steady_clock::now();
    std::fill_n(depth_.begin(), n, 1.0f); // glClearDepth(1) with GL_LESS
    std::fill_n(vis_.begin(), n, nullptr);
    for (const Chunk& chunk : frame_->chunks)
        for (uint32_t i : chunk.bins[size_t(tile)]) rasterize(chunk.tris[i], sx0, sy0, tw, th, stats);
    stats.raster_ms += ms_since(t0);

    auto t1 = std::chrono::steady_clock::now();
    shade(sx0, sy0, tw, th, stats);
    stats.shade_ms += ms_since(t1);

    auto t2 = std::chrono::steady_clock::now();
    resolve(sx0, sy0, tw, th);
    stats.resolve_ms += ms_since(t2);
}

void TileWorker::rasterize(const SetupTri& t, int sx0, int sy0, int tw, int th, TileStats& stats) {
    int x0 = std::max(t.x0, sx0), x1 = std::min(t.x1, sx0 + tw - 1);
    int y0 = std::max(t.y0, sy0), y1 = std::min(t.y1, sy0 + th - 1);
    if (x0 > x1 || y0 > y1) return;
    const int64_t step[3] = {t.a[0] * kSubpixelOne, t.a[1] * kSubpixelOne, t.a[2] * kSubpixelOne};
    const double dz1 = double(t.z[1]) - double(t.z[0]), dz2 = double(t.z[2]) - double(t.z[0]);
    // Depth is linear in window coordinates: z = z0 + lambda_1 dz1 + lambda_2 dz2 = zx * x + zy * y + zc.
    const double zx = t.l[0][0] * dz1 + t.l[1][0] * dz2, zy = t.l[0][1] * dz1 + t.l[1][1] * dz2;
    const double zc = double(t.z[0]) + t.l[0][2] * dz1 + t.l[1][2] * dz2;
    uint64_t covered = 0;
    for (int y = y0; y <= y1; ++y) {
        int64_t X = int64_t(x0) * kSubpixelOne, Y = int64_t(y) * kSubpixelOne;
        int64_t e[3];
        for (int i = 0; i < 3; ++i) e[i] = t.a[i] * X + t.b[i] * Y + t.c[i] + t.bias[i];
        size_t row = size_t(y - sy0) * size_t(tw);
        for (int x = x0; x <= x1; ++x) {
            if ((e[0] | e[1] | e[2]) >= 0) { // all three >= 0: inside, or on an edge that owns the sample
                ++covered;
                double zs = zx * (double(x) + 0.5) + zy * (double(y) + 0.5) + zc;
                float z = std::clamp(float(zs), 0.0f, 1.0f); // glDepthRange(0, 1) clamps
                size_t s = row + size_t(x - sx0);
                if (z < depth_[s]) depth_[s] = z, vis_[s] = &t; // GL_LESS: on a tie the earlier draw stays
            }
            for (int i = 0; i < 3; ++i) e[i] += step[i];
        }
    }
    stats.covered += covered;
}

void TileWorker::shade(int sx0, int sy0, int tw, int th, TileStats& stats) {
    size_t n = size_t(tw) * size_t(th);
    order_.clear();
    for (size_t s = 0; s < n; ++s)
        if (vis_[s]) order_.push_back(uint64_t(vis_[s]->draw) << 32 | s);
    std::sort(order_.begin(), order_.end()); // group by draw call, samples in order within each
    const float inv_k = 1.0f / float(frame_->k);
    size_t i = 0;
    while (i < order_.size()) {
        uint32_t d = uint32_t(order_[i] >> 32);
        const DrawCall& draw = frame_->draws[d];
        bool perspective = draw.interpolation == Interpolation::Perspective;
        int f = 0;
        for (; i < order_.size() && uint32_t(order_[i] >> 32) == d; ++i) {
            uint32_t s = uint32_t(order_[i]);
            const SetupTri& t = *vis_[s];
            int sx = sx0 + int(s % uint32_t(tw)), sy = sy0 + int(s / uint32_t(tw));
            // Screen-space barycentrics at the sample centre; perspective: divided by w, renormalized.
            double cx = double(sx) + 0.5, cy = double(sy) + 0.5;
            double b[3];
            b[1] = t.l[0][0] * cx + t.l[0][1] * cy + t.l[0][2];
            b[2] = t.l[1][0] * cx + t.l[1][1] * cy + t.l[1][2];
            b[0] = 1.0 - b[1] - b[2];
            if (perspective)
                for (int j = 0; j < 3; ++j) b[j] *= double(t.inv_w[j]);
            double sum = b[0] + b[1] + b[2];
            if (!(sum > 0.0) || !std::isfinite(sum)) {
                // Extrapolating far outside a sliver went wrong: use the exact, non-negative barycentrics of
                // the snapped triangle instead (sum > 0 since the sample is covered).
                int64_t X = int64_t(sx) * kSubpixelOne, Y = int64_t(sy) * kSubpixelOne;
                for (int j = 0; j < 3; ++j) {
                    b[j] = double(t.a[j] * X + t.b[j] * Y + t.c[j]);
                    if (perspective) b[j] *= double(t.inv_w[j]);
                }
                sum = b[0] + b[1] + b[2];
            }
            glm::dvec3 w(0.0);
            for (int j = 0; j < 3; ++j) w += (b[j] / sum) * glm::dvec3(t.bary[j]);
            for (int j = 0; j < 3; ++j) bary_[j][f] = float(w[j]);
            prim_[f] = t.prim;
            front_[f] = t.front;
            x_[f] = (float(sx) + 0.5f) * inv_k;
            y_[f] = (float(frame_->vp.height - sy) - 0.5f) * inv_k; // image rows go down
            depth_b_[f] = depth_[s];
            sample_of_[f] = s;
            if (++f == kMaxBatch) flush(draw, int(d), f, stats), f = 0;
        }
        if (f > 0) flush(draw, int(d), f, stats);
    }
}

void TileWorker::flush(const DrawCall& draw, int draw_index, int n, TileStats& stats) {
    const int nv = draw.nvary;
    const float* vary = draw.varyings.data();
    for (int f = 0; f < n; ++f) {
        const uint32_t* idx = &draw.indices[3 * size_t(prim_[f])];
        const float* v0 = vary + size_t(idx[0]) * size_t(nv);
        const float* v1 = vary + size_t(idx[1]) * size_t(nv);
        const float* v2 = vary + size_t(idx[2]) * size_t(nv);
        float w0 = bary_[0][f], w1 = bary_[1][f], w2 = bary_[2][f];
        for (int k = 0; k < nv; ++k) vary_[size_t(k)][f] = w0 * v0[k] + w1 * v1[k] + w2 * v2[k];
    }
    FragmentBatch batch;
    batch.count = n;
    batch.draw = draw_index;
    batch.thread = thread_;
    batch.vary = vary_.data();
    for (int j = 0; j < 3; ++j) batch.bary[j] = bary_[j], batch.rgb[j] = rgb_[j];
    batch.prim = prim_;
    batch.front_facing = front_;
    batch.x = x_;
    batch.y = y_;
    batch.depth = depth_b_;
    draw.shade(batch);
    for (int f = 0; f < n; ++f) {
        float* c = &color_[3 * size_t(sample_of_[f])];
        c[0] = rgb_[0][f], c[1] = rgb_[1][f], c[2] = rgb_[2][f];
    }
    stats.shaded += uint64_t(n);
    stats.batches += 1;
}

void TileWorker::resolve(int sx0, int sy0, int tw, int th) {
    size_t n = size_t(tw) * size_t(th);
    const glm::vec3 bg = frame_->background;
    for (size_t s = 0; s < n; ++s) {
        if (vis_[s]) continue;
        color_[3 * s] = bg.r;
        color_[3 * s + 1] = bg.g;
        color_[3 * s + 2] = bg.b;
    }
    const int k = frame_->k;
    const std::ptrdiff_t row = std::ptrdiff_t(3) * tw;
    for (int py = 0; py < th / k; ++py) {
        // The tile stores rows bottom-up (GL window order); the pixel's top sample row is its last one.
        const float* top = color_.data() + (std::ptrdiff_t(py) * k + k - 1) * row;
        int image_row = frame_->height - 1 - (sy0 / k + py);
        float* out = frame_->out + 3 * (size_t(image_row) * size_t(frame_->width) + size_t(sx0 / k));
        for (int px = 0; px < tw / k; ++px)
            resolve_pixel(top + std::ptrdiff_t(3) * px * k, -row, k, out + 3 * px);
    }
}

} // namespace lobe::raster::detail
