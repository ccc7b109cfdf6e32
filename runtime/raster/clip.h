// Homogeneous clipping of a triangle before the perspective divide, the way Mesa's draw module (which
// llvmpipe uses) clips: Sutherland-Hodgman against the six planes of the view volume -w <= x, y, z <= w,
// with no guard band, so that clipped vertices - and the pixels on edges through them - match.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>

namespace lobe::raster::detail {

// A polygon vertex: clip-space position and its weights on the source triangle's three vertices
// (varyings are linear in clip space, so they are interpolated later through these weights), and
// whether the clipper made it (llvmpipe maps those to the window with other float operations than the
// vertices the vertex shader wrote: setup.cpp, to_window).
struct ClipVertex {
    glm::vec4 pos;
    glm::vec3 bary;
    bool made_by_clipper = false;
};

// Outcode bits, in Mesa's plane order (clipping order matters for the rounding of new vertices).
enum : uint32_t {
    kPlaneRight = 1u << 0,  // w - x >= 0
    kPlaneLeft = 1u << 1,   // w + x >= 0
    kPlaneTop = 1u << 2,    // w - y >= 0
    kPlaneBottom = 1u << 3, // w + y >= 0
    kPlaneNear = 1u << 4,   // w + z >= 0
    kPlaneFar = 1u << 5,    // w - z >= 0
    kPlaneW = 1u << 6,      // w >= kMinW: not in GL; only bites where the six planes meet at w = 0
    kPlaneCount = 7,
};

inline constexpr float kMinW = 1e-10f;
inline constexpr int kMaxPolygon = 3 + kPlaneCount; // each plane adds at most one vertex

// Signed distance of v to a plane (>= 0 inside).
float plane_distance(uint32_t plane_bit, const glm::vec4& v);
// Bits of the planes v is outside of (NaN counts as outside).
uint32_t outcode(const glm::vec4& v);

// Clips the polygon poly[0..n) against the planes in `planes`; returns the new vertex count (0 if nothing
// is left). poly must have room for kMaxPolygon vertices. A new vertex is interpolated from whichever end
// of the edge is nearer the plane, as Mesa does, so both triangles sharing an edge get the same vertex.
int clip_polygon(ClipVertex* poly, int n, uint32_t planes);

} // namespace lobe::raster::detail
