// Mesh property checks shared by the mesh and OBJ tests.
#pragma once

#include "runtime/scene/mesh.h"

#include <cmath>
#include <map>
#include <tuple>

namespace lobe::test {

// The signed volume enclosed by a closed mesh (> 0: outward winding).
inline double signed_volume(const Mesh& m) {
    double v = 0.0;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]),
            c(m.positions[m.indices[t + 2]]);
        v += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return v;
}

// Number of directed edges (by welded position) that are not matched by exactly one opposite edge;
// 0 for a closed, consistently wound mesh.
inline int open_edges(const Mesh& m) {
    using P = std::tuple<float, float, float>;
    std::map<P, int> id;
    auto key = [&](uint32_t v) {
        glm::vec3 p = m.positions[v] + glm::vec3(0.0f);
        return id.emplace(P(p.x, p.y, p.z), int(id.size())).first->second;
    };
    std::map<std::pair<int, int>, int> directed;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            int a = key(m.indices[t + size_t(k)]), b = key(m.indices[t + size_t((k + 1) % 3)]);
            if (a != b) directed[{a, b}]++;
        }
    int bad = 0;
    for (const auto& [e, n] : directed) {
        auto back = directed.find({e.second, e.first});
        if (n != 1 || back == directed.end() || back->second != 1) ++bad;
    }
    return bad;
}

// Triangles whose winding disagrees with their vertex normals (face normal . vertex normal <= 0).
inline int misoriented_triangles(const Mesh& m) {
    int bad = 0;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const uint32_t* v = &m.indices[t];
        glm::vec3 n =
            glm::cross(m.positions[v[1]] - m.positions[v[0]], m.positions[v[2]] - m.positions[v[0]]);
        if (glm::length(n) == 0.0f) continue;
        for (int k = 0; k < 3; ++k) bad += glm::dot(n, m.normals[v[k]]) <= 0.0f;
    }
    return bad;
}

inline int non_unit_normals(const Mesh& m) {
    int bad = 0;
    for (const glm::vec3& n : m.normals) bad += !(std::abs(glm::length(n) - 1.0f) < 1e-5f);
    return bad;
}

} // namespace lobe::test
