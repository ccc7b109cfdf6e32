// One scene object prepared for the rasterizer at its shading rate: clip-space positions, the
// varyings the material's program reads (Phong), or colours shaded per vertex (Gouraud) or per face
// (flat) up front; and the per-fragment shading of a Phong draw.
#pragma once
#include <glm/glm.hpp>
#include <vector>

#include "runtime/raster/raster.h"
#include "runtime/render/shade_lanes.h"

namespace lobe {

struct Draw {
    const CompiledMaterial* mat = nullptr;
    Shading shading = Shading::Phong;
    // (resize() leaves them uninitialized: prepare_draw writes every element)
    raster::BigVector<glm::vec4> clip;
    raster::BigVector<float> vary;
    int nvary = 0;
    int oP = -1, oN = -1, oUV = -1, oT = -1, oC = -1; // varying offsets (-1: not interpolated)
    bool need_ng = false;                             // the program reads Ng
    std::vector<uint32_t> indices;
    raster::BigVector<glm::vec3> face_normal; // per triangle, unit (zero for degenerate triangles)
    std::vector<glm::vec3> face_color;        // flat shading: per triangle
    BadSample probe;                          // Gouraud/flat with --debug-nan: the first bad vertex/face
};

// Builds the object's mesh and prepares it; Gouraud and flat draws are shaded here (counted in
// stats.vertices_shaded / faces_shaded), stats.triangles counts the mesh. `threads` build the mesh
// and its per-vertex and per-face arrays (the draw does not depend on it).
Draw prepare_draw(const Object& obj, const Scene& scene, const CompiledMaterial& mat, Shading shading,
                  const FrameConsts& fc, const glm::mat4& view_proj, const NativeShader* native,
                  RenderStats& stats, bool debug_nan = false, int threads = 1);

// Shades a batch of a Phong draw's fragments: N from the interpolated normal, Ng from the face,
// both turned toward the viewer on back faces; then the material (or `native`). `probe` (--debug-nan)
// keeps the batch's first bad sample.
void shade_fragments(const Draw& d, const FrameConsts& fc, interp::Frame& frame, Scratch& s,
                     const raster::FragmentBatch& b, const NativeShader* native, BadSample* probe = nullptr);

} // namespace lobe
