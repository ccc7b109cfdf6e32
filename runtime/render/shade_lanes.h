// Per-batch shading with the interpreter: the frame-constant inputs, the SoA lane inputs, and the
// one function that fills the globals a program reads, runs it and writes the colours. Used per
// fragment batch (Phong), per vertex (Gouraud) and per face (flat).
#pragma once
#include <array>
#include <glm/glm.hpp>
#include <vector>

#include "lang/ir/eval.h"
#include "lang/light_model.h"
#include "runtime/interp/interpreter.h"
#include "runtime/render/scene_renderer.h"

namespace lobe {

// What is constant over a frame.
struct FrameConsts {
    glm::vec3 ambient{0.0f}, environment{0.0f};
    std::vector<LightDesc> lights;
    bool ortho = false;
    glm::vec3 eye{0.0f}, view_dir{0.0f}; // view_dir: unit, toward the camera (orthographic V)
};
FrameConsts frame_consts(const Scene& scene);

// The first bad sample (a colour with a NaN, an Inf or a negative component) a probe saw, for
// --debug-nan: the globals the program read there, so the reference evaluator can run it again.
struct BadSample {
    bool found = false;
    bool pixel = true;  // a pixel sample at (x, y); else vertex (Gouraud) or face (flat) `index`
    float x = 0, y = 0; // image position: x right, y down, pixel centres at +0.5
    size_t index = 0;
    std::array<Constant, kGlobalCount> globals{};
    glm::vec3 color{0.0f}; // what the interpreter computed
    // raster order (row, then column) for pixels, index order for points
    bool before(const BadSample& o) const {
        if (!found) return false;
        if (!o.found) return true;
        if (pixel != o.pixel) return pixel;
        return pixel ? (y != o.y ? y < o.y : x < o.x) : index < o.index;
    }
};

// Per-lane shading inputs, SoA; N and Ng are unit and already turned toward the viewer. A null array
// is one the program does not read.
struct Lanes {
    int count = 0;
    const float* P[3] = {};
    const float* N[3] = {};
    const float* Ng[3] = {};
    const float* uv[2] = {};
    const float* tangent[4] = {}; // null when the mesh has no tangents
    // --debug-nan: where the lanes are (pixel positions x, y; else points index_base + lane) and
    // the probe that keeps the first bad one (null: no probe)
    const float* x = nullptr;
    const float* y = nullptr;
    size_t index_base = 0;
    BadSample* probe = nullptr;
};

// Per-thread scratch lane arrays, and the time this thread spent in shade_lanes during a frame.
struct Scratch {
    alignas(64) float buf[16][interp::kLanes];
    double material_ms = 0;
};

// Fills the globals the program reads (V, T, B derived here), runs it (or `native`), writes out[0..2].
void shade_lanes(interp::Frame& f, const FrameConsts& fc, const Lanes& in, float* const out[3],
                 const NativeShader* native, Scratch& s);

// Shades points given as arrays of structures (vertices or face centroids) in batches.
void shade_points(const CompiledMaterial& mat, const FrameConsts& fc, const std::vector<glm::vec3>& P,
                  const std::vector<glm::vec3>& N, const std::vector<glm::vec3>& Ng,
                  const std::vector<glm::vec2>* uv, const std::vector<glm::vec4>* tangent,
                  std::vector<glm::vec3>& out, const NativeShader* native, BadSample* probe = nullptr);

} // namespace lobe
