// Built-in meshes in object space, with normals, uvs and tangents (dP/du). All are closed except the
// plane and all wind counter-clockwise seen from outside. docs/scene.md gives their parameterizations.
#pragma once

#include "runtime/scene/mesh.h"

namespace lobe {

// UV sphere around the origin, poles on the y axis. segments: around y (>= 3), rings: pole to pole (>= 2).
Mesh make_sphere(float radius, int segments, int rings);
// Square in the y = 0 plane, normal +y, side `size`, `subdivisions` quads per side.
Mesh make_plane(float size, int subdivisions);
// Axis-aligned cube centred at the origin with side `size`; each face a grid of subdivisions^2 quads.
Mesh make_cube(float size, int subdivisions);
// Torus around the y axis: segments around y, rings around the tube.
Mesh make_torus(float major_radius, float minor_radius, int segments, int rings);

} // namespace lobe
