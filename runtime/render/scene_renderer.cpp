#include "runtime/render/scene_renderer.h"

#include <chrono>
#include <map>
#include <memory>
#include <thread>

#include "runtime/render/object_draw.h"

namespace lobe {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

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
                                       opts.shading.value_or(scene.shading_of(obj)), S.fc, vp, nat, st));
    st.mesh_ms = ms_since(t1);

    // per-thread interpreter frames and scratch, one frame per Phong draw
    S.frames.resize(S.draws.size());
    for (int t = 0; t < threads; ++t) S.scratch.push_back(std::make_unique<Scratch>());
    for (size_t k = 0; k < S.draws.size(); ++k)
        if (S.draws[k].shading == Shading::Phong)
            for (int t = 0; t < threads; ++t)
                S.frames[k].push_back(std::make_unique<interp::Frame>(S.draws[k].mat->program, S.draws[k].mat->math));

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
                                *sp->scratch[size_t(b.thread)], b, nat);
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
    }
    S.ro.width = width;
    S.ro.height = height;
    S.ro.samples = opts.samples.value_or(scene.image.samples);
    S.ro.threads = threads;
    S.ro.background = scene.image.background;
    S.ro.progress = opts.progress;
    st.total_ms = ms_since(t0);
}

SceneRenderer::~SceneRenderer() = default;

RenderStats SceneRenderer::render(raster::Framebuffer& out) {
    RenderStats st = s_->prepared;
    for (auto& s : s_->scratch) s->material_ms = 0;
    st.frame = s_->rasterizer.render(out, s_->calls, s_->ro);
    st.total_ms = st.frame.total_ms;
    for (const auto& s : s_->scratch) st.material_ms += s->material_ms;
    return st;
}

RenderResult render_scene(const Scene& scene, const std::string& scene_name, const RenderOptions& opts,
                          std::ostream& diag, const NativeShader* native) {
    auto t0 = Clock::now();
    SceneRenderer renderer(scene, scene_name, opts, diag, native);
    RenderResult res;
    res.stats = renderer.render(res.image);
    res.stats.total_ms = ms_since(t0);
    return res;
}

} // namespace lobe
