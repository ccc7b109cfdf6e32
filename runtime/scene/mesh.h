// Indexed triangle mesh, the unit the renderer draws. Triangles are counter-clockwise seen from the side
// the normals point to (outward for closed meshes), like OpenGL's default front face.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace lobe {

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals; // unit length, one per position
    std::vector<glm::vec2> uvs;     // empty, or one per position
    // Empty, or one per position: xyz = unit dP/du orthogonalized against the normal, w = +-1 handedness so
    // that the bitangent (the direction of dP/dv) is w * cross(normal, tangent.xyz).
    std::vector<glm::vec4> tangents;
    std::vector<uint32_t> indices; // 3 per triangle

    size_t vertex_count() const { return positions.size(); }
    size_t triangle_count() const { return indices.size() / 3; }
};

// Applies an object-to-world matrix: positions by m, normals by the inverse transpose, tangents by m
// (re-orthogonalized). A mirroring matrix (negative determinant) flips the triangle winding and the
// tangent handedness, so front faces stay front faces.
void transform_mesh(Mesh& mesh, const glm::mat4& m);

} // namespace lobe
