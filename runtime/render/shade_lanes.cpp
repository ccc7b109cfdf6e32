#include "runtime/render/shade_lanes.h"

#include <cmath>
#include <cstring>
#include <memory>

#include "lang/ir/semantics.h"
#include "runtime/render/tangent_frame.h"

namespace lobe {
namespace {

constexpr int kLanes = interp::kLanes;

void fill(float* dst, float v, int n) {
    for (int i = 0; i < n; ++i) dst[i] = v;
}

bool bad_color(float r, float g, float b) {
    return !(std::isfinite(r) && std::isfinite(g) && std::isfinite(b)) || r < 0 || g < 0 || b < 0;
}

// Keeps the first bad lane of this batch in the probe, with the globals the program read there.
void probe_lanes(interp::Frame& f, const FrameConsts& fc, const Lanes& in, float* const out[3],
                 float* const V[3], float* const T[3], float* const B[3]) {
    const float* const* sources[kGlobalCount] = {};
    sources[static_cast<int>(GlobalId::P)] = in.P;
    sources[static_cast<int>(GlobalId::N)] = in.N;
    sources[static_cast<int>(GlobalId::Ng)] = in.Ng;
    sources[static_cast<int>(GlobalId::V)] = V;
    sources[static_cast<int>(GlobalId::UV)] = in.uv;
    sources[static_cast<int>(GlobalId::T)] = T;
    sources[static_cast<int>(GlobalId::B)] = B;
    const glm::vec3 consts[2] = {fc.ambient, fc.environment};
    for (int i = 0; i < in.count; ++i) {
        if (!bad_color(out[0][i], out[1][i], out[2][i])) continue;
        BadSample s;
        s.found = true;
        s.pixel = in.x != nullptr;
        if (s.pixel) s.x = in.x[i], s.y = in.y[i];
        s.index = in.index_base + static_cast<size_t>(i);
        if (!s.before(*in.probe)) continue;
        s.color = {out[0][i], out[1][i], out[2][i]};
        for (int g = 0; g < kGlobalCount; ++g) {
            const GlobalId id = static_cast<GlobalId>(g);
            const Type t = g == static_cast<int>(GlobalId::UV) ? Type::Vec2 : Type::Vec3;
            if (!f.global(id, 0)) continue; // the program does not read it
            Constant c = Constant::zero(t);
            for (int k = 0; k < width(t); ++k)
                if (id == GlobalId::Ambient || id == GlobalId::Environment)
                    c.v[k] = consts[id == GlobalId::Environment][k];
                else if (sources[g] && sources[g][k])
                    c.v[k] = sources[g][k][i];
            s.globals[g] = c;
        }
        *in.probe = s;
    }
}

} // namespace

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
    if (in.probe) probe_lanes(f, fc, in, out, V, T, B);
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

void shade_points(const CompiledMaterial& mat, const FrameConsts& fc, const std::vector<glm::vec3>& P,
                  const std::vector<glm::vec3>& N, const std::vector<glm::vec3>& Ng,
                  const std::vector<glm::vec2>* uv, const std::vector<glm::vec4>* tangent,
                  std::vector<glm::vec3>& out, const NativeShader* native, BadSample* probe) {
    interp::Frame frame(mat.program, mat.math);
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
        in.index_base = base;
        in.probe = probe;
        float* rgb[3] = {soa[15], soa[16], soa[17]};
        shade_lanes(frame, fc, in, rgb, native, *s);
        for (int i = 0; i < n; ++i) out[base + i] = {rgb[0][i], rgb[1][i], rgb[2][i]};
    }
}

} // namespace lobe
