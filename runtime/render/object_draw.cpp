#include "runtime/render/object_draw.h"

#include <algorithm>
#include <chrono>

#include "lang/ir/semantics.h"
#include "runtime/raster/parallel.h"
#include "runtime/render/face.h"

namespace lobe {

namespace {

// fn(i) for i in [0, n), in blocks on `threads` threads (each i's result its own: no order to keep).
template <class F> void in_blocks(int threads, size_t n, F&& fn) {
    constexpr size_t kBlock = 32768;
    raster::detail::parallel_for(threads, int((n + kBlock - 1) / kBlock), [&](int b, int) {
        for (size_t i = size_t(b) * kBlock; i < std::min(n, size_t(b + 1) * kBlock); ++i) fn(i);
    });
}

} // namespace

Draw prepare_draw(const Object& obj, const Scene& scene, const CompiledMaterial& mat, Shading shading,
                  const FrameConsts& fc, const glm::mat4& view_proj, const NativeShader* native,
                  RenderStats& stats, bool debug_nan, int threads) {
    Draw d;
    d.mat = &mat;
    d.shading = shading;
    Mesh mesh = build_mesh(obj, scene, threads);
    stats.triangles += mesh.triangle_count();
    const size_t nv = mesh.vertex_count(), nt = mesh.triangle_count();
    d.face_normal.resize(nt);
    in_blocks(threads, nt, [&](size_t t) {
        const glm::vec3& a = mesh.positions[mesh.indices[3 * t]];
        const glm::vec3& b = mesh.positions[mesh.indices[3 * t + 1]];
        const glm::vec3& c = mesh.positions[mesh.indices[3 * t + 2]];
        d.face_normal[t] = face_normal(a, b, c);
    });
    const interp::Bytecode& prog = d.mat->program;
    auto needs = [&](GlobalId g) { return prog.globals_needed[static_cast<int>(g)]; };
    const bool has_uv = !mesh.uvs.empty(), has_tan = !mesh.tangents.empty();

    if (d.shading == Shading::Phong) {
        // varyings: only what the program reads (P also for V and lights; N also for T and B)
        bool need_t = needs(GlobalId::T) || needs(GlobalId::B);
        bool need_p = native || needs(GlobalId::P) || (needs(GlobalId::V) && !fc.ortho) || prog.uses_lights;
        bool need_n = native || needs(GlobalId::N) || need_t;
        d.need_ng = !native && needs(GlobalId::Ng);
        int o = 0;
        if (need_p) d.oP = o, o += 3;
        if (need_n) d.oN = o, o += 3;
        if (has_uv && needs(GlobalId::UV)) d.oUV = o, o += 2;
        if (has_tan && need_t) d.oT = o, o += 4;
        d.nvary = o;
        d.vary.resize(nv * static_cast<size_t>(o));
        in_blocks(threads, o > 0 ? nv : 0, [&](size_t v) { // o = 0: the program reads no varying
            float* p = d.vary.data() + v * static_cast<size_t>(o);
            for (int c = 0; c < 3; ++c) {
                if (d.oP >= 0) p[d.oP + c] = mesh.positions[v][c];
                if (d.oN >= 0) p[d.oN + c] = mesh.normals[v][c];
            }
            if (d.oUV >= 0) p[d.oUV] = mesh.uvs[v].x, p[d.oUV + 1] = mesh.uvs[v].y;
            if (d.oT >= 0)
                for (int c = 0; c < 4; ++c) p[d.oT + c] = mesh.tangents[v][c];
        });
        d.indices = std::move(mesh.indices); // the last use of them (a copy was 12 MB for 1M triangles)
    } else if (d.shading == Shading::Gouraud) {
        // the material at each vertex, N turned toward the viewer there; colours interpolated
        std::vector<glm::vec3> N(nv), Ng(nv), colors;
        for (size_t v = 0; v < nv; ++v) {
            glm::vec3 view = fc.ortho ? fc.view_dir : unit_or_zero(fc.eye - mesh.positions[v]);
            N[v] = glm::dot(mesh.normals[v], view) < 0.0f ? -mesh.normals[v] : mesh.normals[v];
            Ng[v] = N[v];
        }
        shade_points(*d.mat, fc, mesh.positions, N, Ng, has_uv ? &mesh.uvs : nullptr,
                     has_tan ? &mesh.tangents : nullptr, colors, native, debug_nan ? &d.probe : nullptr);
        stats.vertices_shaded += nv;
        d.oC = 0;
        d.nvary = 3;
        d.vary.resize(nv * 3);
        for (size_t v = 0; v < nv; ++v)
            for (int c = 0; c < 3; ++c) d.vary[3 * v + c] = colors[v][c];
        d.indices = std::move(mesh.indices);
    } else {
        // flat: the material once per face, at the centroid, with the face normal (toward the viewer)
        std::vector<glm::vec3> P(nt), N(nt);
        std::vector<glm::vec2> uv(has_uv ? nt : 0);
        std::vector<glm::vec4> tan(has_tan ? nt : 0);
        for (size_t t = 0; t < nt; ++t) {
            const FaceInputs f = face_inputs(mesh, t);
            P[t] = f.P;
            glm::vec3 view = fc.ortho ? fc.view_dir : unit_or_zero(fc.eye - f.P);
            N[t] = glm::dot(f.Ng, view) < 0.0f ? -f.Ng : f.Ng;
            if (has_uv) uv[t] = f.uv;
            if (has_tan) tan[t] = f.tangent;
        }
        shade_points(*d.mat, fc, P, N, N, has_uv ? &uv : nullptr, has_tan ? &tan : nullptr, d.face_color,
                     native, debug_nan ? &d.probe : nullptr);
        stats.faces_shaded += nt;
        d.nvary = 0;
        d.indices = std::move(mesh.indices);
    }
    d.clip.resize(nv);
    in_blocks(threads, nv, [&](size_t v) { d.clip[v] = view_proj * glm::vec4(mesh.positions[v], 1.0f); });
    return d;
}

void shade_fragments(const Draw& d, const FrameConsts& fc, interp::Frame& frame, Scratch& s,
                     const raster::FragmentBatch& b, const NativeShader* native, BadSample* probe) {
    const int n = b.count;
    float* N[3] = {s.buf[0], s.buf[1], s.buf[2]};
    float* Ng[3] = {s.buf[13], s.buf[14], s.buf[15]};
    // two-sided: N and Ng turned toward the viewer on back faces
    if (d.oN >= 0)
        for (int i = 0; i < n; ++i) {
            float raw[3] = {b.vary[d.oN][i], b.vary[d.oN + 1][i], b.vary[d.oN + 2][i]}, u[3];
            sem::normalize(raw, u, 3);
            float sign = b.front_facing[i] ? 1.0f : -1.0f;
            for (int c = 0; c < 3; ++c) N[c][i] = sign * u[c];
        }
    if (d.need_ng)
        for (int i = 0; i < n; ++i) {
            const glm::vec3& fn = d.face_normal[b.prim[i]];
            float sign = b.front_facing[i] ? 1.0f : -1.0f;
            for (int c = 0; c < 3; ++c) Ng[c][i] = sign * fn[c];
        }
    Lanes in;
    in.count = n;
    for (int c = 0; c < 3; ++c) {
        in.P[c] = d.oP >= 0 ? b.vary[d.oP + c] : nullptr;
        in.N[c] = d.oN >= 0 ? N[c] : nullptr;
        in.Ng[c] = d.need_ng ? Ng[c] : nullptr;
    }
    if (d.oUV >= 0) in.uv[0] = b.vary[d.oUV], in.uv[1] = b.vary[d.oUV + 1];
    if (d.oT >= 0)
        for (int c = 0; c < 4; ++c) in.tangent[c] = b.vary[d.oT + c];
    if (probe && !native) in.x = b.x, in.y = b.y, in.probe = probe;
    auto t0 = std::chrono::steady_clock::now();
    shade_lanes(frame, fc, in, b.rgb, native, s);
    s.material_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace lobe
