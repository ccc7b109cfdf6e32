#include "runtime/render/render.h"

#include <chrono>
#include <cstring>
#include <map>
#include <memory>
#include <ostream>
#include <thread>

#include "lang/ir/semantics.h"
#include "runtime/interp/interpreter.h"
#include "runtime/interp/onb.h"
#include "runtime/render/face.h"

namespace lobe {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

constexpr int kLanes = interp::kLanes;

// What is constant over a frame.
struct FrameConsts {
    glm::vec3 ambient{0.0f}, environment{0.0f};
    std::vector<LightDesc> lights;
    bool ortho = false;
    glm::vec3 eye{0.0f}, view_dir{0.0f}; // view_dir: unit, toward the camera (orthographic V)
};

// Per-lane shading inputs, SoA; N and Ng are unit and already turned toward the viewer.
struct Lanes {
    int count = 0;
    const float* P[3] = {};
    const float* N[3] = {};
    const float* Ng[3] = {};
    const float* uv[2] = {};
    const float* tangent[4] = {}; // null when the mesh has no tangents
};

// Per-thread scratch for one draw.
struct Scratch {
    alignas(64) float buf[16][kLanes];
};

void fill(float* dst, float v, int n) {
    for (int i = 0; i < n; ++i) dst[i] = v;
}

// Fills the globals the program reads, runs it, and writes the colours.
void shade_lanes(interp::Frame& f, const FrameConsts& fc, const Lanes& in, float* const out[3],
                 const NativeShader* native, Scratch& s) {
    const int n = in.count;
    float* V[3] = {s.buf[10], s.buf[11], s.buf[12]};
    float* T[3] = {s.buf[4], s.buf[5], s.buf[6]};
    float* B[3] = {s.buf[7], s.buf[8], s.buf[9]};
    bool need_v = native || f.global(GlobalId::V, 0);
    if (need_v) {
        for (int i = 0; i < n; ++i) {
            float v[3];
            if (fc.ortho) {
                v[0] = fc.view_dir.x, v[1] = fc.view_dir.y, v[2] = fc.view_dir.z;
            } else {
                float d[3] = {fc.eye.x - in.P[0][i], fc.eye.y - in.P[1][i], fc.eye.z - in.P[2][i]};
                sem::normalize(d, v, 3);
            }
            V[0][i] = v[0], V[1][i] = v[1], V[2][i] = v[2];
        }
    }
    if (native) {
        ShadingGlobals g;
        g.count = n;
        for (int c = 0; c < 3; ++c) g.P[c] = in.P[c], g.N[c] = in.N[c], g.V[c] = V[c];
        (*native)(g, out);
        return;
    }
    if (f.global(GlobalId::T, 0) || f.global(GlobalId::B, 0)) {
        for (int i = 0; i < n; ++i) {
            float nn[3] = {in.N[0][i], in.N[1][i], in.N[2][i]}, t[3], b[3];
            float tan[4] = {0, 0, 0, 0}; // w = 0: no mesh tangent, the basis around N
            if (in.tangent[0])
                for (int c = 0; c < 4; ++c) tan[c] = in.tangent[c][i];
            tangent_frame(nn, tan, t, b);
            for (int c = 0; c < 3; ++c) T[c][i] = t[c], B[c][i] = b[c];
        }
    }
    auto put = [&](GlobalId g, int comps, const float* const* src) {
        for (int c = 0; c < comps; ++c)
            if (float* d = f.global(g, c); d && src[c]) // src is null when the program does not read it
                std::memcpy(d, src[c], sizeof(float) * n);
    };
    put(GlobalId::P, 3, in.P);
    put(GlobalId::N, 3, in.N);
    put(GlobalId::Ng, 3, in.Ng);
    put(GlobalId::V, 3, V);
    if (in.uv[0])
        put(GlobalId::UV, 2, in.uv);
    else
        for (int c = 0; c < 2; ++c)
            if (float* d = f.global(GlobalId::UV, c)) fill(d, 0.0f, n);
    put(GlobalId::T, 3, T);
    put(GlobalId::B, 3, B);
    for (int c = 0; c < 3; ++c) {
        if (float* d = f.global(GlobalId::Ambient, c)) fill(d, fc.ambient[c], n);
        if (float* d = f.global(GlobalId::Environment, c)) fill(d, fc.environment[c], n);
    }
    f.run(n, fc.lights);
    for (int c = 0; c < 3; ++c) std::memcpy(out[c], f.result(c), sizeof(float) * n);
}

FrameConsts frame_consts(const Scene& scene) {
    FrameConsts fc;
    for (const Light& l : scene.lights) {
        switch (l.type) {
        case LightType::Ambient: fc.ambient += l.radiance(); break;
        case LightType::Environment: fc.environment += l.radiance(); break;
        default: fc.lights.push_back(l.desc()); break;
        }
    }
    fc.ortho = scene.camera.type == Projection::Orthographic;
    fc.eye = scene.camera.eye;
    fc.view_dir = -scene.camera.forward();
    return fc;
}

// One object prepared for the rasterizer.
struct Draw {
    const CompiledMaterial* mat = nullptr;
    Shading shading = Shading::Phong;
    std::vector<glm::vec4> clip;
    std::vector<float> vary;
    int nvary = 0;
    int oP = -1, oN = -1, oUV = -1, oT = -1, oC = -1; // varying offsets (-1: not interpolated)
    bool need_ng = false;                             // the program reads Ng
    std::vector<uint32_t> indices;
    std::vector<glm::vec3> face_normal; // per triangle, unit (zero for degenerate triangles)
    std::vector<glm::vec3> face_color;  // flat shading: per triangle
};

// Shades points given as arrays of structures (vertices or face centroids) in batches.
void shade_points(const CompiledMaterial& mat, const FrameConsts& fc, const std::vector<glm::vec3>& P,
                  const std::vector<glm::vec3>& N, const std::vector<glm::vec3>& Ng,
                  const std::vector<glm::vec2>* uv, const std::vector<glm::vec4>* tangent,
                  std::vector<glm::vec3>& out, const NativeShader* native) {
    interp::Frame frame(mat.program);
    auto s = std::make_unique<Scratch>();
    auto soa = std::make_unique<float[][kLanes]>(18);
    out.resize(P.size());
    for (size_t base = 0; base < P.size(); base += kLanes) {
        int n = static_cast<int>(std::min<size_t>(kLanes, P.size() - base));
        Lanes in;
        in.count = n;
        for (int i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c) {
                soa[c][i] = P[base + i][c];
                soa[3 + c][i] = N[base + i][c];
                soa[6 + c][i] = Ng[base + i][c];
                if (uv && c < 2) soa[9 + c][i] = (*uv)[base + i][c];
            }
        if (tangent)
            for (int i = 0; i < n; ++i)
                for (int c = 0; c < 4; ++c) soa[11 + c][i] = (*tangent)[base + i][c];
        for (int c = 0; c < 3; ++c) in.P[c] = soa[c], in.N[c] = soa[3 + c], in.Ng[c] = soa[6 + c];
        if (uv) in.uv[0] = soa[9], in.uv[1] = soa[10];
        if (tangent)
            for (int c = 0; c < 4; ++c) in.tangent[c] = soa[11 + c];
        float* rgb[3] = {soa[15], soa[16], soa[17]};
        shade_lanes(frame, fc, in, rgb, native, *s);
        for (int i = 0; i < n; ++i) out[base + i] = {rgb[0][i], rgb[1][i], rgb[2][i]};
    }
}

} // namespace

RenderResult render_scene(const Scene& scene, const std::string& scene_name, const RenderOptions& opts,
                          std::ostream& diag, const NativeShader* native) {
    auto t0 = Clock::now();
    RenderResult res;
    RenderStats& st = res.stats;
    const int width = opts.width.value_or(scene.image.width);
    const int height = opts.height.value_or(scene.image.height);
    const int samples = opts.samples.value_or(scene.image.samples);
    const int threads = opts.threads > 0 ? opts.threads : std::max(1u, std::thread::hardware_concurrency());

    MaterialOptions mo;
    mo.env_samples = opts.env_samples;
    mo.specialize = opts.specialize;
    std::map<std::string, CompiledMaterial> mats = compile_scene_materials(scene, scene_name, mo, diag);
    for (const auto& [k, m] : mats) {
        st.materials.push_back(k + " (" + m.shader + "): " + std::to_string(m.ops_before) + " -> " +
                               std::to_string(m.ops_after) + " ops");
        st.explain.push_back("material '" + k + "' (" + m.shader + "): " + std::to_string(m.ops_before) +
                             " ops generic, " + std::to_string(m.ops_after) + " specialized");
        for (const auto& e : m.explain) st.explain.push_back("  " + e);
    }
    st.compile_ms = ms_since(t0);

    const FrameConsts fc = frame_consts(scene);
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    const glm::mat4 vp = scene.camera.projection(aspect) * scene.camera.view();

    auto t1 = Clock::now();
    std::vector<Draw> draws(scene.objects.size());
    for (size_t k = 0; k < scene.objects.size(); ++k) {
        const Object& obj = scene.objects[k];
        Draw& d = draws[k];
        d.mat = &mats.at(obj.material);
        d.shading = opts.shading.value_or(scene.shading_of(obj));
        Mesh mesh = build_mesh(obj, scene);
        st.triangles += mesh.triangle_count();
        const size_t nv = mesh.vertex_count(), nt = mesh.triangle_count();
        d.face_normal.resize(nt);
        for (size_t t = 0; t < nt; ++t) {
            const glm::vec3& a = mesh.positions[mesh.indices[3 * t]];
            const glm::vec3& b = mesh.positions[mesh.indices[3 * t + 1]];
            const glm::vec3& c = mesh.positions[mesh.indices[3 * t + 2]];
            d.face_normal[t] = face_normal(a, b, c);
        }
        const interp::Program& prog = d.mat->program;
        auto needs = [&](GlobalId g) { return prog.globals_needed[static_cast<int>(g)]; };
        const bool has_uv = !mesh.uvs.empty(), has_tan = !mesh.tangents.empty();

        if (d.shading == Shading::Phong) {
            // varyings: only what the program reads (P also for V and lights; N also for T and B)
            bool need_t = needs(GlobalId::T) || needs(GlobalId::B);
            bool need_p =
                native || needs(GlobalId::P) || (needs(GlobalId::V) && !fc.ortho) || prog.uses_lights;
            bool need_n = native || needs(GlobalId::N) || need_t;
            d.need_ng = !native && needs(GlobalId::Ng);
            int o = 0;
            if (need_p) d.oP = o, o += 3;
            if (need_n) d.oN = o, o += 3;
            if (has_uv && needs(GlobalId::UV)) d.oUV = o, o += 2;
            if (has_tan && need_t) d.oT = o, o += 4;
            d.nvary = o;
            d.vary.resize(nv * static_cast<size_t>(o));
            for (size_t v = 0; v < nv; ++v) {
                float* p = &d.vary[v * static_cast<size_t>(o)];
                for (int c = 0; c < 3; ++c) {
                    if (d.oP >= 0) p[d.oP + c] = mesh.positions[v][c];
                    if (d.oN >= 0) p[d.oN + c] = mesh.normals[v][c];
                }
                if (d.oUV >= 0) p[d.oUV] = mesh.uvs[v].x, p[d.oUV + 1] = mesh.uvs[v].y;
                if (d.oT >= 0)
                    for (int c = 0; c < 4; ++c) p[d.oT + c] = mesh.tangents[v][c];
            }
            d.indices = mesh.indices;
        } else if (d.shading == Shading::Gouraud) {
            // the material at each vertex, N turned toward the viewer there; colours interpolated
            std::vector<glm::vec3> N(nv), Ng(nv), colors;
            for (size_t v = 0; v < nv; ++v) {
                glm::vec3 view = fc.ortho ? fc.view_dir : unit_or_zero(fc.eye - mesh.positions[v]);
                N[v] = glm::dot(mesh.normals[v], view) < 0.0f ? -mesh.normals[v] : mesh.normals[v];
                Ng[v] = N[v];
            }
            shade_points(*d.mat, fc, mesh.positions, N, Ng, has_uv ? &mesh.uvs : nullptr,
                         has_tan ? &mesh.tangents : nullptr, colors, native);
            st.vertices_shaded += nv;
            d.oC = 0;
            d.nvary = 3;
            d.vary.resize(nv * 3);
            for (size_t v = 0; v < nv; ++v)
                for (int c = 0; c < 3; ++c) d.vary[3 * v + c] = colors[v][c];
            d.indices = mesh.indices;
        } else {
            // flat: the material once per face, at the centroid, with the face normal (toward the viewer)
            std::vector<glm::vec3> P(nt), N(nt);
            std::vector<glm::vec2> uv(has_uv ? nt : 0);
            std::vector<glm::vec4> tan(has_tan ? nt : 0);
            for (size_t t = 0; t < nt; ++t) {
                uint32_t i0 = mesh.indices[3 * t], i1 = mesh.indices[3 * t + 1], i2 = mesh.indices[3 * t + 2];
                P[t] = centroid(mesh.positions[i0], mesh.positions[i1], mesh.positions[i2]);
                glm::vec3 view = fc.ortho ? fc.view_dir : unit_or_zero(fc.eye - P[t]);
                N[t] = glm::dot(d.face_normal[t], view) < 0.0f ? -d.face_normal[t] : d.face_normal[t];
                if (has_uv) uv[t] = (mesh.uvs[i0] + mesh.uvs[i1] + mesh.uvs[i2]) / 3.0f; // as centroid()
                if (has_tan) tan[t] = mesh.tangents[i0];
            }
            shade_points(*d.mat, fc, P, N, N, has_uv ? &uv : nullptr, has_tan ? &tan : nullptr, d.face_color,
                         native);
            st.faces_shaded += nt;
            d.nvary = 0;
            d.indices = mesh.indices;
        }
        d.clip.resize(nv);
        for (size_t v = 0; v < nv; ++v) d.clip[v] = vp * glm::vec4(mesh.positions[v], 1.0f);
    }
    st.mesh_ms = ms_since(t1);

    // per-thread interpreter frames, one per draw
    std::vector<std::vector<std::unique_ptr<interp::Frame>>> frames(draws.size());
    std::vector<std::unique_ptr<Scratch>> scratch(threads);
    for (auto& s : scratch) s = std::make_unique<Scratch>();
    for (size_t k = 0; k < draws.size(); ++k)
        if (draws[k].shading == Shading::Phong)
            for (int t = 0; t < threads; ++t)
                frames[k].push_back(std::make_unique<interp::Frame>(draws[k].mat->program));

    std::vector<raster::DrawCall> calls(draws.size());
    for (size_t k = 0; k < draws.size(); ++k) {
        const Draw& d = draws[k];
        raster::DrawCall& call = calls[k];
        call.clip = d.clip;
        call.varyings = d.vary;
        call.nvary = d.nvary;
        call.indices = d.indices;
        call.cull = opts.cull_back ? raster::Cull::Back : raster::Cull::None;
        if (d.shading == Shading::Phong) {
            call.shade = [&, k](const raster::FragmentBatch& b) {
                const Draw& dd = draws[k];
                Scratch& s = *scratch[b.thread];
                const int n = b.count;
                float* N[3] = {s.buf[0], s.buf[1], s.buf[2]};
                float* Ng[3] = {s.buf[13], s.buf[14], s.buf[15]};
                // two-sided: N and Ng turned toward the viewer on back faces
                if (dd.oN >= 0)
                    for (int i = 0; i < n; ++i) {
                        float raw[3] = {b.vary[dd.oN][i], b.vary[dd.oN + 1][i], b.vary[dd.oN + 2][i]}, u[3];
                        sem::normalize(raw, u, 3);
                        float sign = b.front_facing[i] ? 1.0f : -1.0f;
                        for (int c = 0; c < 3; ++c) N[c][i] = sign * u[c];
                    }
                if (dd.need_ng)
                    for (int i = 0; i < n; ++i) {
                        const glm::vec3& fn = dd.face_normal[b.prim[i]];
                        float sign = b.front_facing[i] ? 1.0f : -1.0f;
                        for (int c = 0; c < 3; ++c) Ng[c][i] = sign * fn[c];
                    }
                Lanes in;
                in.count = n;
                for (int c = 0; c < 3; ++c) {
                    in.P[c] = dd.oP >= 0 ? b.vary[dd.oP + c] : nullptr;
                    in.N[c] = dd.oN >= 0 ? N[c] : nullptr;
                    in.Ng[c] = dd.need_ng ? Ng[c] : nullptr;
                }
                if (dd.oUV >= 0) in.uv[0] = b.vary[dd.oUV], in.uv[1] = b.vary[dd.oUV + 1];
                if (dd.oT >= 0)
                    for (int c = 0; c < 4; ++c) in.tangent[c] = b.vary[dd.oT + c];
                shade_lanes(*frames[k][b.thread], fc, in, b.rgb, native, s);
            };
        } else if (d.shading == Shading::Gouraud) {
            call.shade = [](const raster::FragmentBatch& b) {
                for (int c = 0; c < 3; ++c) std::memcpy(b.rgb[c], b.vary[c], sizeof(float) * b.count);
            };
        } else {
            call.shade = [&, k](const raster::FragmentBatch& b) {
                const auto& colors = draws[k].face_color;
                for (int i = 0; i < b.count; ++i)
                    for (int c = 0; c < 3; ++c) b.rgb[c][i] = colors[b.prim[i]][c];
            };
        }
    }
    raster::RasterOptions ro;
    ro.width = width;
    ro.height = height;
    ro.samples = samples;
    ro.threads = threads;
    ro.background = scene.image.background;
    ro.progress = opts.progress;
    st.frame = opts.rasterizer ? opts.rasterizer->render(res.image, calls, ro)
                               : raster::render(res.image, calls, ro);
    st.total_ms = ms_since(t0);
    return res;
}

} // namespace lobe
