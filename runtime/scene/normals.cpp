#include "runtime/scene/normals.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <thread>

#include "runtime/raster/big_buffer.h"
#include "runtime/raster/parallel.h"

namespace lobe {

namespace {

// Vertices with bit-equal positions (-0 and +0 as one) get one group number, the same for any input
// order: open addressing over the positions' bits (an unordered_map of them was a third of the time).
raster::BigVector<uint32_t> weld_positions(const std::vector<glm::vec3>& positions, uint32_t& groups) {
    auto bits = [&](size_t v) {
        glm::vec3 q = positions[v] + glm::vec3(0.0f); // -0 + 0 = +0: both zeros weld
        std::array<uint32_t, 3> k;
        std::memcpy(k.data(), &q, sizeof k);
        return k;
    };
    size_t size = 16;
    while (size < 2 * positions.size()) size *= 2;
    constexpr uint32_t kEmpty = UINT32_MAX;
    raster::BigVector<uint32_t> slot(size, kEmpty); // a vertex of the group
    raster::BigVector<uint32_t> group(positions.size());
    groups = 0;
    for (size_t v = 0; v < positions.size(); ++v) {
        const std::array<uint32_t, 3> k = bits(v);
        uint64_t h = 1469598103934665603ull;
        for (uint32_t b : k) h = (h ^ b) * 1099511628211ull;
        for (size_t i = size_t(h ^ (h >> 29)) & (size - 1);; i = (i + 1) & (size - 1)) {
            if (slot[i] == kEmpty) {
                slot[i] = uint32_t(v);
                group[v] = groups++;
                break;
            }
            if (bits(slot[i]) == k) {
                group[v] = group[slot[i]];
                break;
            }
        }
    }
    return group;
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

void generate_normals(Mesh& mesh, int threads) {
    const size_t nv = mesh.positions.size(), nt = mesh.indices.size() / 3;
    if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
    uint32_t groups = 0;
    const raster::BigVector<uint32_t> group = weld_positions(mesh.positions, groups);

    // Per triangle, in parallel: its unit normal, twice its area and its corner angles (0 area: none).
    struct Face {
        glm::vec3 n;
        float len;
        float angle[3];
    };
    raster::BigVector<Face> faces(nt); // every one written below
    constexpr size_t kBlock = 16384;
    const int blocks = int((nt + kBlock - 1) / kBlock);
    raster::detail::parallel_for(threads, blocks, [&](int b, int) {
        for (size_t t = size_t(b) * kBlock; t < std::min(nt, size_t(b + 1) * kBlock); ++t) {
            const uint32_t* v = &mesh.indices[3 * t];
            const glm::vec3 p[3] = {mesh.positions[v[0]], mesh.positions[v[1]], mesh.positions[v[2]]};
            glm::vec3 c = glm::cross(p[1] - p[0], p[2] - p[0]);
            Face& f = faces[t];
            f.len = glm::length(c);
            if (!(f.len > 0.0f) || !std::isfinite(f.len)) { // degenerate: no direction to contribute
                f.len = 0.0f;
                continue;
            }
            f.n = c / f.len;
            for (int k = 0; k < 3; ++k) f.angle[k] = corner_angle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
        }
    });
    // The sums in triangle order, as ever (the same bits for any thread count): each thread adds the
    // corners of its own share of the groups.
    raster::BigVector<glm::dvec3> sum(groups, glm::dvec3(0.0));
    raster::BigVector<glm::vec3> fallback(groups, glm::vec3(0.0f, 0.0f, 1.0f));
    raster::BigVector<float> fallback_area(groups, 0.0f);
    const int parts = nt < kBlock ? 1 : std::clamp(threads, 1, 8); // small meshes: no threads started
    raster::detail::parallel_for(parts, parts, [&](int part, int) {
        const uint32_t lo = uint32_t(uint64_t(groups) * uint64_t(part) / uint64_t(parts));
        const uint32_t hi = uint32_t(uint64_t(groups) * uint64_t(part + 1) / uint64_t(parts));
        for (size_t t = 0; t < nt; ++t) {
            const Face& f = faces[t];
            if (f.len == 0.0f) continue;
            for (int k = 0; k < 3; ++k) {
                const uint32_t g = group[mesh.indices[3 * t + size_t(k)]];
                if (g < lo || g >= hi) continue;
                sum[g] += glm::dvec3(f.n) * double(f.angle[k]);
                if (f.len > fallback_area[g]) fallback_area[g] = f.len, fallback[g] = f.n;
            }
        }
    });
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
