// Derived vertex attributes for meshes that lack them (OBJ files), and flat-shading expansion.
#pragma once

#include "runtime/scene/mesh.h"

namespace lobe {

// Replaces mesh.normals with angle-weighted averages of the adjacent face normals. Vertices with bit-equal
// positions are treated as one (so uv seams do not crease). Zero-area triangles contribute nothing; where
// the weighted sum cancels (or only degenerate faces touch a vertex) the normal of the largest adjacent
// face is used, and (0, 0, 1) if there is none, so no normal is ever NaN.
// `threads` 0: all cores; the normals do not depend on it (the sums are taken in triangle order).
void generate_normals(Mesh& mesh, int threads = 0);

// Fills mesh.tangents from the uvs (per-triangle dP/du, area-weighted, orthogonalized against the normal).
// Requires normals and uvs; where the uvs give no direction an arbitrary unit tangent is chosen.
void generate_tangents(Mesh& mesh);

// Unshares all vertices and gives each triangle's three vertices its geometric face normal (the
// "flat" shading rate). Zero-area triangles keep the interpolated vertex normal.
Mesh flat_shaded(const Mesh& mesh);

} // namespace lobe
