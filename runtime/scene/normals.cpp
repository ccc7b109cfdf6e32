#include "runtime/scene/normals.h"

#include <cmath>
#include <cstring>
#include <unordered_map>

namespace lobe {

namespace {

struct PositionKey {
    uint32_t bits[3];
    bool operator==(const PositionKey&) const = default;
};
struct PositionHash {
    size_t operator()(const PositionKey& k) const {
        uint64_t h = 1469598103934665603ull;
        for (uint32_t b : k.bits) h = (h ^ b) * 1099511628211ull;
        return size_t(h);
    }
};

PositionKey key_of(const glm::vec3& p) {
    glm::vec3 q = p + glm::vec3(0.0f); // -0 + 0 = +0: both zeros weld
    PositionKey k;
    std::memcpy(k.bits, &q, sizeof k.bits);
    return k;
}

// Angle between the edges a->b and a->c, robust for tiny angles (atan2 of |cross| and dot).
float corner_angle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    glm::vec3 e1 = b - a, e2 = c - a;
    return std::atan2(glm::length(glm::cross(e1, e2)), glm::dot(e1, e2));
}

// Any unit vector perpendicular to n (Duff et al. 2017, "Building an orthonormal basis, revisited").
glm::vec3 perpendicular(const glm::vec3& n) {
    float sign = std::copysign(1.0f, n.z);
    float a = -1.0f / (sign + n.z);
    float b = n.x * n.y * a;
    return {1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x};
}

} // namespace

void generate_normals(Mesh& mesh) {
    size_t nv = mesh.positions.size();
    std::unordered_map<PositionKey, uint32_t, PositionHash> ids;
    std::vector<uint32_t> group(nv);
    for (size_t v = 0; v < nv; ++v)
        group[v] = ids.emplace(key_of(mesh.positions[v]), uint32_t(ids.size())).first->second;

    std::vector<glm::dvec3> sum(ids.size(), glm::dvec3(0.0));
    std::vector<glm::vec3> fallback(ids.size(), glm::vec3(0.0f, 0.0f, 1.0f));
    std::vector<float> fallback_area(ids.size(), 0.0f);
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        uint32_t v[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        const glm::vec3 p[3] = {mesh.positions[v[0]], mesh.positions[v[1]], mesh.positions[v[2]]};
        glm::vec3 c = glm::cross(p[1] - p[0], p[2] - p[0]);
        float len = glm::length(c);
        if (!(len > 0.0f) || !std::isfinite(len)) continue; // degenerate: no direction to contribute
        glm::vec3 n = c / len;
        for (int k = 0; k < 3; ++k) {
            uint32_t g = group[v[k]];
            float angle = corner_angle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
            sum[g] += glm::dvec3(n) * double(angle);
            if (len > fallback_area[g]) fallback_area[g] = len, fallback[g] = n;
        }
    }
    mesh.normals.resize(nv);
    for (size_t v = 0; v < nv; ++v) {
        uint32_t g = group[v];
        double len = glm::length(sum[g]);
        // Relative threshold: opposite faces (a two-sided sheet, a needle) cancel up to rounding.
        mesh.normals[v] = len > 1e-6 ? glm::vec3(sum[g] / len) : fallback[g];
    }
}

void generate_tangents(Mesh& mesh) {
    size_t nv = mesh.positions.size();
    std::vector<glm::dvec3> tsum(nv, glm::dvec3(0.0)), bsum(nv, glm::dvec3(0.0));
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        uint32_t v[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        glm::dvec3 e1 = glm::dvec3(mesh.positions[v[1]] - mesh.positions[v[0]]);
        glm::dvec3 e2 = glm::dvec3(mesh.positions[v[2]] - mesh.positions[v[0]]);
        glm::dvec2 d1 = glm::dvec2(mesh.uvs[v[1]] - mesh.uvs[v[0]]);
        glm::dvec2 d2 = glm::dvec2(mesh.uvs[v[2]] - mesh.uvs[v[0]]);
        double det = d1.x * d2.y - d2.x * d1.y;
        if (det == 0.0 || !std::isfinite(det)) continue;
        // dP/du and dP/dv scaled by |det| (= twice the uv area): area weighting for free.
        glm::dvec3 dpdu = (e1 * d2.y - e2 * d1.y) * (det > 0 ? 1.0 : -1.0);
        glm::dvec3 dpdv = (e2 * d1.x - e1 * d2.x) * (det > 0 ? 1.0 : -1.0);
        for (uint32_t k : v) tsum[k] += dpdu, bsum[k] += dpdv;
    }
    mesh.tangents.resize(nv);
    for (size_t v = 0; v < nv; ++v) {
        glm::dvec3 n = glm::dvec3(mesh.normals[v]);
        glm::dvec3 t = tsum[v] - n * glm::dot(n, tsum[v]);
        double len = glm::length(t);
        glm::vec3 tn = len > 1e-12 ? glm::vec3(t / len) : perpendicular(mesh.normals[v]);
        float w = glm::dot(glm::cross(n, glm::dvec3(tn)), bsum[v]) < 0.0 ? -1.0f : 1.0f;
        mesh.tangents[v] = glm::vec4(tn, w);
    }
}

Mesh flat_shaded(const Mesh& mesh) {
    Mesh out;
    size_t n = mesh.indices.size();
    out.positions.reserve(n);
    out.normals.reserve(n);
    for (size_t t = 0; t + 2 < n; t += 3) {
        const uint32_t* v = &mesh.indices[t];
        glm::vec3 c = glm::cross(mesh.positions[v[1]] - mesh.positions[v[0]],
                                 mesh.positions[v[2]] - mesh.positions[v[0]]);
        float len = glm::length(c);
        for (int k = 0; k < 3; ++k) {
            out.positions.push_back(mesh.positions[v[k]]);
            out.normals.push_back(len > 0.0f ? c / len : mesh.normals[v[k]]);
            if (!mesh.uvs.empty()) out.uvs.push_back(mesh.uvs[v[k]]);
            if (!mesh.tangents.empty()) {
                glm::vec4 tg = mesh.tangents[v[k]];
                glm::vec3 nn = out.normals.back();
                glm::vec3 tt = glm::vec3(tg) - nn * glm::dot(nn, glm::vec3(tg));
                float tl = glm::length(tt);
                out.tangents.push_back(glm::vec4(tl > 0.0f ? tt / tl : perpendicular(nn), tg.w));
            }
            out.indices.push_back(uint32_t(t + k));
        }
    }
    return out;
}

} // namespace lobe
