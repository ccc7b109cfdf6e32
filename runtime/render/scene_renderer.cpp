#include "runtime/render/scene_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <thread>

#include "runtime/render/debug_nan.h"
#include "runtime/render/object_draw.h"

namespace lobe {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

// Samples of one (draw, thread) whose colour was bad, for RenderStats::numerics. A cache line each:
// every batch updates its thread's counts, and neighbours in the vector belong to other threads.
struct alignas(64) SampleCounts {
    uint64_t shaded = 0, nan = 0, inf = 0, negative = 0;
};

} // namespace

struct SceneRenderer::State {
    std::map<std::string, CompiledMaterial> mats; // node-based: Draw::mat pointers stay valid
    FrameConsts fc;
    std::vector<Draw> draws;
    std::vector<std::vector<std::unique_ptr<interp::Frame>>> frames; // [draw][thread], Phong draws only
    std::vector<std::unique_ptr<Scratch>> scratch;                   // [thread]
    std::vector<raster::DrawCall> calls;
    raster::Rasterizer rasterizer;
    raster::RasterOptions ro;
    NativeShader native;
    bool has_native = false;
    RenderStats prepared;
    bool debug_nan = false, aov = false;
    std::vector<std::vector<SampleCounts>> counts; // [draw][thread]
    std::vector<std::vector<BadSample>> probes;    // [draw][thread], --debug-nan (Phong draws)
    raster::Framebuffer* mask = nullptr;           // this frame's --aov nonfinite, if any

    // Counts the batch's bad samples (and marks them in the mask); after the draw's own shading.
    void check(size_t draw, const raster::FragmentBatch& b) {
        SampleCounts& c = counts[draw][size_t(b.thread)];
        c.shaded += uint64_t(b.count);
        // the common case in one vectorizable pass: every component in [0, FLT_MAX] (NaN is not)
        constexpr float kMax = std::numeric_limits<float>::max();
        int bad = 0;
        for (int i = 0; i < b.count; ++i)
            bad += !((b.rgb[0][i] >= 0.0f) & (b.rgb[0][i] <= kMax) & (b.rgb[1][i] >= 0.0f) &
                     (b.rgb[1][i] <= kMax) & (b.rgb[2][i] >= 0.0f) & (b.rgb[2][i] <= kMax));
        if (bad == 0) return;
        for (int i = 0; i < b.count; ++i) {
            const float r = b.rgb[0][i], g = b.rgb[1][i], bl = b.rgb[2][i];
            const bool nan = std::isnan(r) || std::isnan(g) || std::isnan(bl);
            const bool inf = std::isinf(r) || std::isinf(g) || std::isinf(bl);
            const bool neg = r < 0 || g < 0 || bl < 0;
            if (!(nan || inf || neg)) continue;
            c.nan += nan, c.inf += inf, c.negative += neg;
            if (mask) { // tiles own disjoint pixels, so workers never write the same one
                float* px = &mask->rgb[3 * (size_t(b.y[i]) * size_t(mask->width) + size_t(b.x[i]))];
                if (nan || inf) px[0] = 1.0f;
                if (neg) px[2] = 1.0f;
            }
        }
    }
};

SceneRenderer::SceneRenderer(const Scene& scene, const std::string& scene_name, const RenderOptions& opts,
                             std::ostream& diag, const NativeShader* native)
    : s_(std::make_unique<State>()) {
    auto t0 = Clock::now();
    State& S = *s_;
    RenderStats& st = S.prepared;
    if (native) S.native = *native, S.has_native = true;
    const NativeShader* nat = S.has_native ? &S.native : nullptr;
    const int width = opts.width.value_or(scene.image.width);
    const int height = opts.height.value_or(scene.image.height);
    const int threads = opts.threads > 0 ? opts.threads : std::max(1u, std::thread::hardware_concurrency());

    MaterialOptions mo;
    mo.env_samples = opts.env_samples.value_or(scene.quality.env_samples);
    mo.env_scheme = scene.quality.env_scheme;
    mo.math = opts.math.value_or(scene.quality.math);
    mo.specialize = opts.specialize;
    mo.keep_sources = opts.debug_nan;
    S.debug_nan = opts.debug_nan;
    S.aov = opts.nonfinite_aov;
    S.mats = compile_scene_materials(scene, scene_name, mo, diag);
    for (const auto& [k, m] : S.mats) {
        st.materials.push_back(k + " (" + m.shader + "): " + std::to_string(m.ops_before) + " -> " +
                               std::to_string(m.ops_after) + " ops");
        st.explain.push_back("material '" + k + "' (" + m.shader + "): " + std::to_string(m.ops_before) +
                             " ops generic, " + std::to_string(m.ops_after) + " specialized");
        for (const auto& e : m.explain) st.explain.push_back("  " + e);
    }
    st.compile_ms = ms_since(t0);

    S.fc = frame_consts(scene);
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    const glm::mat4 vp = scene.camera.projection(aspect) * scene.camera.view();
    auto t1 = Clock::now();
    for (const Object& obj : scene.objects)
        S.draws.push_back(prepare_draw(obj, scene, S.mats.at(obj.material),
                                       opts.shading.value_or(scene.shading_of(obj)), S.fc, vp, nat, st,
                                       opts.debug_nan, threads));
    st.mesh_ms = ms_since(t1);

    // per-thread interpreter frames and scratch, one frame per Phong draw
    S.frames.resize(S.draws.size());
    for (int t = 0; t < threads; ++t) S.scratch.push_back(std::make_unique<Scratch>());
    for (size_t k = 0; k < S.draws.size(); ++k)
        if (S.draws[k].shading == Shading::Phong)
            for (int t = 0; t < threads; ++t)
                S.frames[k].push_back(
                    std::make_unique<interp::Frame>(S.draws[k].mat->program, S.draws[k].mat->math));

    S.counts.assign(S.draws.size(), std::vector<SampleCounts>(size_t(threads)));
    S.probes.assign(S.draws.size(), std::vector<BadSample>(size_t(threads)));
    S.calls.resize(S.draws.size());
    for (size_t k = 0; k < S.draws.size(); ++k) {
        const Draw& d = S.draws[k];
        raster::DrawCall& call = S.calls[k];
        call.clip = d.clip;
        call.varyings = d.vary;
        call.nvary = d.nvary;
        call.indices = d.indices;
        call.cull = opts.cull_back ? raster::Cull::Back : raster::Cull::None;
        call.barycentrics = false; // the shade callbacks read varyings, prim and facing only
        if (d.shading == Shading::Phong) {
            State* sp = s_.get();
            call.shade = [sp, k, nat](const raster::FragmentBatch& b) {
                shade_fragments(sp->draws[k], sp->fc, *sp->frames[k][size_t(b.thread)],
                                *sp->scratch[size_t(b.thread)], b, nat,
                                sp->debug_nan ? &sp->probes[k][size_t(b.thread)] : nullptr);
            };
        } else if (d.shading == Shading::Gouraud) {
            call.shade = [](const raster::FragmentBatch& b) {
                for (int c = 0; c < 3; ++c)
                    for (int i = 0; i < b.count; ++i) b.rgb[c][i] = b.vary[c][i];
            };
        } else {
            const std::vector<glm::vec3>* colors = &d.face_color;
            call.shade = [colors](const raster::FragmentBatch& b) {
                for (int i = 0; i < b.count; ++i)
                    for (int c = 0; c < 3; ++c) b.rgb[c][i] = (*colors)[b.prim[i]][c];
            };
        }
        State* sp = s_.get();
        call.shade = [sp, k, shade = std::move(call.shade)](const raster::FragmentBatch& b) {
            shade(b);
            sp->check(k, b);
        };
    }
    S.ro.width = width;
    S.ro.height = height;
    S.ro.samples = opts.samples.value_or(scene.image.samples);
    S.ro.threads = threads;
    S.ro.background = scene.image.background;
    S.ro.progress = opts.progress;
    S.ro.tile_pixels = opts.tile_pixels;
    st.total_ms = ms_since(t0);
}

SceneRenderer::~SceneRenderer() = default;

RenderStats SceneRenderer::render(raster::Framebuffer& out, raster::Framebuffer* nonfinite) {
    State& S = *s_;
    RenderStats st = S.prepared;
    for (auto& s : S.scratch) s->material_ms = 0;
    for (auto& per_thread : S.counts) std::fill(per_thread.begin(), per_thread.end(), SampleCounts{});
    for (auto& per_thread : S.probes) std::fill(per_thread.begin(), per_thread.end(), BadSample{});
    S.mask = S.aov ? nonfinite : nullptr;
    if (S.mask) {
        S.mask->width = S.ro.width, S.mask->height = S.ro.height;
        S.mask->rgb.assign(3 * size_t(S.ro.width) * size_t(S.ro.height), 0.0f);
    }
    st.frame = S.rasterizer.render(out, S.calls, S.ro);
    S.mask = nullptr;
    st.total_ms = st.frame.total_ms;
    for (const auto& s : S.scratch) st.material_ms += s->material_ms;

    // per material: the counts of its draws, and its first bad sample (pixels before points)
    for (const auto& [key, mat] : S.mats) {
        MaterialNumerics n;
        n.material = key;
        BadSample first;
        for (size_t k = 0; k < S.draws.size(); ++k) {
            if (S.draws[k].mat != &mat) continue;
            for (const SampleCounts& c : S.counts[k])
                n.shaded += c.shaded, n.nan += c.nan, n.inf += c.inf, n.negative += c.negative;
            if (S.draws[k].probe.before(first)) first = S.draws[k].probe;
            for (const BadSample& p : S.probes[k])
                if (p.before(first)) first = p;
        }
        st.numerics.push_back(n);
        if (S.debug_nan && first.found) st.debug_nan.push_back(debug_nan_report(mat, first, S.fc));
    }
    return st;
}

RenderResult render_scene(const Scene& scene, const std::string& scene_name, const RenderOptions& opts,
                          std::ostream& diag, const NativeShader* native) {
    auto t0 = Clock::now();
    SceneRenderer renderer(scene, scene_name, opts, diag, native);
    RenderResult res;
    res.stats = renderer.render(res.image, &res.nonfinite);
    res.stats.total_ms = ms_since(t0);
    return res;
}

} // namespace lobe
