#include "runtime/scene/mesh.h"

#include <utility>

namespace lobe {

void transform_mesh(Mesh& mesh, const glm::mat4& m) {
    glm::mat3 linear(m);
    glm::mat3 normal_matrix = glm::transpose(glm::inverse(linear));
    float det = glm::determinant(linear);
    for (glm::vec3& p : mesh.positions) p = glm::vec3(m * glm::vec4(p, 1.0f));
    for (glm::vec3& n : mesh.normals) n = glm::normalize(normal_matrix * n);
    for (size_t i = 0; i < mesh.tangents.size(); ++i) {
        glm::vec3 n = mesh.normals[i];
        glm::vec3 t = linear * glm::vec3(mesh.tangents[i]);
        t -= n * glm::dot(n, t); // a non-uniform scale breaks orthogonality
        float len = glm::length(t);
        glm::vec3 tn = len > 0.0f ? t / len : glm::vec3(mesh.tangents[i]);
        mesh.tangents[i] = glm::vec4(tn, det < 0.0f ? -mesh.tangents[i].w : mesh.tangents[i].w);
    }
    if (det < 0.0f)
        for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
            std::swap(mesh.indices[i + 1], mesh.indices[i + 2]);
}

} // namespace lobe
