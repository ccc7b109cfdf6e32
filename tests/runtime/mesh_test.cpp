// Built-in meshes, transforms, normal and tangent generation.
#include "mesh_test_util.h"

#include "runtime/scene/normals.h"
#include "runtime/scene/primitives.h"
#include "runtime/scene/transform.h"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

namespace lobe {
namespace {

struct Named {
    const char* name;
    Mesh mesh;
    bool closed;
    double volume; // analytic volume of the smooth shape (closed ones)
    double tolerance;
};

std::vector<Named> primitives() {
    const double pi = glm::pi<double>();
    return {
        {"sphere", make_sphere(1.5f, 48, 24), true, 4.0 / 3.0 * pi * 1.5 * 1.5 * 1.5, 0.02},
        {"coarse sphere", make_sphere(1.0f, 3, 2), true, 0.0, 0.0},
        {"cube", make_cube(2.0f, 3), true, 8.0, 1e-6},
        {"torus", make_torus(1.0f, 0.3f, 64, 32), true, 2.0 * pi * pi * 1.0 * 0.3 * 0.3, 0.01},
        {"plane", make_plane(2.0f, 4), false, 0.0, 0.0},
    };
}

TEST(Primitives, UnitNormalsAndOutwardCcwWinding) {
    for (const Named& p : primitives()) {
        const Mesh& m = p.mesh;
        ASSERT_GT(m.triangle_count(), 0u) << p.name;
        EXPECT_EQ(m.normals.size(), m.positions.size()) << p.name;
        EXPECT_EQ(test::non_unit_normals(m), 0) << p.name;
        EXPECT_EQ(test::misoriented_triangles(m), 0) << p.name;
        if (p.closed) {
            EXPECT_GT(test::signed_volume(m), 0.0) << p.name;
        }
        if (p.volume > 0.0) {
            EXPECT_NEAR(test::signed_volume(m), p.volume, p.volume * p.tolerance) << p.name;
        }
    }
}

TEST(Primitives, ClosedMeshesAreWatertight) {
    for (const Named& p : primitives()) EXPECT_EQ(test::open_edges(p.mesh), p.closed ? 0 : 16) << p.name;
}

TEST(Primitives, TangentsFollowUvDirections) {
    // Per triangle, dP/du and dP/dv from positions and uvs must agree with the stored tangent frame.
    for (const Named& p : primitives()) {
        const Mesh& m = p.mesh;
        ASSERT_EQ(m.tangents.size(), m.positions.size()) << p.name;
        ASSERT_EQ(m.uvs.size(), m.positions.size()) << p.name;
        int bad = 0;
        for (size_t i = 0; i < m.positions.size(); ++i) {
            glm::vec3 t(m.tangents[i]);
            bad += std::abs(glm::length(t) - 1.0f) > 1e-5f || std::abs(glm::dot(t, m.normals[i])) > 1e-5f ||
                   std::abs(std::abs(m.tangents[i].w) - 1.0f) != 0.0f;
            bad += m.uvs[i].x < 0.0f || m.uvs[i].x > 1.0f || m.uvs[i].y < 0.0f || m.uvs[i].y > 1.0f;
        }
        for (size_t t = 0; t < m.indices.size(); t += 3) {
            const uint32_t* v = &m.indices[t];
            glm::vec3 e1 = m.positions[v[1]] - m.positions[v[0]], e2 = m.positions[v[2]] - m.positions[v[0]];
            glm::vec2 d1 = m.uvs[v[1]] - m.uvs[v[0]], d2 = m.uvs[v[2]] - m.uvs[v[0]];
            float det = d1.x * d2.y - d2.x * d1.y;
            if (std::abs(det) < 1e-12f) continue;
            glm::vec3 dpdu = (e1 * d2.y - e2 * d1.y) / det, dpdv = (e2 * d1.x - e1 * d2.x) / det;
            for (int k = 0; k < 3; ++k) {
                glm::vec4 tg = m.tangents[v[k]];
                glm::vec3 bitangent = tg.w * glm::cross(m.normals[v[k]], glm::vec3(tg));
                bad += glm::dot(glm::vec3(tg), dpdu) <= 0.0f || glm::dot(bitangent, dpdv) <= 0.0f;
            }
        }
        EXPECT_EQ(bad, 0) << p.name;
    }
}

TEST(Primitives, SphereShape) {
    Mesh m = make_sphere(2.0f, 16, 8);
    for (size_t i = 0; i < m.positions.size(); ++i) {
        EXPECT_NEAR(glm::length(m.positions[i]), 2.0f, 1e-5f);
        EXPECT_LT(glm::length(m.normals[i] - m.positions[i] / 2.0f), 1e-5f);
    }
    EXPECT_EQ(m.triangle_count(), size_t(16 * (2 * 8 - 2))); // no zero-area triangles at the poles
}

TEST(Transform, OrderIsScaleRotateXYZTranslate) {
    Transform t;
    t.rotate = {90.0f, 90.0f, 0.0f}; // X first: y -> z, then Y: z -> x
    glm::vec3 r = glm::vec3(t.matrix() * glm::vec4(0, 1, 0, 0));
    EXPECT_LT(glm::length(r - glm::vec3(1, 0, 0)), 1e-6f);
    t = {};
    t.scale = {2.0f, 1.0f, 1.0f};
    t.rotate = {0.0f, 0.0f, 90.0f};
    t.translate = {0.0f, 0.0f, 5.0f};
    glm::vec3 p = glm::vec3(t.matrix() * glm::vec4(1, 0, 0, 1)); // scaled to (2,0,0), rotated to (0,2,0)
    EXPECT_LT(glm::length(p - glm::vec3(0, 2, 5)), 1e-6f);
}

TEST(Transform, NormalsByInverseTransposeAndMirroring) {
    Mesh m = make_sphere(1.0f, 24, 12);
    Transform t;
    t.scale = {3.0f, 0.5f, 1.0f};
    t.rotate = {10.0f, 20.0f, 30.0f};
    Mesh s = m;
    transform_mesh(s, t.matrix());
    // Each normal stays perpendicular to the transformed surface: to M times the original tangent (a
    // normal transformed by M itself would not be, under this non-uniform scale).
    glm::mat3 linear(t.matrix());
    for (size_t i = 0; i < s.positions.size(); ++i) {
        glm::vec3 surface_dir = glm::normalize(linear * glm::vec3(m.tangents[i]));
        EXPECT_LT(std::abs(glm::dot(s.normals[i], surface_dir)), 1e-5f) << i;
    }
    EXPECT_EQ(test::non_unit_normals(s), 0);
    EXPECT_EQ(test::misoriented_triangles(s), 0);
    double vol = test::signed_volume(m) * 1.5;
    EXPECT_NEAR(test::signed_volume(s), vol, 1e-3 * vol);

    // A mirror keeps the winding outward (indices are flipped) and flips the tangent handedness.
    Mesh mirrored = m;
    Transform mir;
    mir.scale = {-1.0f, 1.0f, 1.0f};
    transform_mesh(mirrored, mir.matrix());
    EXPECT_EQ(test::misoriented_triangles(mirrored), 0);
    EXPECT_GT(test::signed_volume(mirrored), 0.0);
    EXPECT_EQ(test::open_edges(mirrored), 0);
    for (size_t i = 0; i < m.tangents.size(); ++i) EXPECT_EQ(mirrored.tangents[i].w, -m.tangents[i].w);
}

// The 8-corner cube with one diagonal per face: some corners touch a face through one triangle, others
// through two, so only angle weighting gives the symmetric corner normal +-(1,1,1)/sqrt(3) everywhere.
Mesh shared_corner_cube() {
    Mesh m;
    for (int i = 0; i < 8; ++i)
        m.positions.emplace_back(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f);
    m.indices = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                 2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
    return m;
}

TEST(Normals, AngleWeighted) {
    Mesh m = shared_corner_cube();
    ASSERT_GT(test::signed_volume(m), 0.0);
    generate_normals(m);
    for (size_t i = 0; i < 8; ++i)
        EXPECT_LT(glm::length(m.normals[i] - m.positions[i] / std::sqrt(3.0f)), 1e-6f) << "corner " << i;
}

TEST(Normals, WeldsEqualPositions) {
    // Splitting every vertex (as a uv seam does) must not change the generated normals.
    Mesh welded = shared_corner_cube(), split;
    for (uint32_t v : welded.indices) {
        split.indices.push_back(uint32_t(split.positions.size()));
        split.positions.push_back(welded.positions[v]);
    }
    generate_normals(welded);
    generate_normals(split);
    for (size_t i = 0; i < split.indices.size(); ++i)
        EXPECT_EQ(split.normals[i], welded.normals[welded.indices[i]]);
}

TEST(Normals, DegenerateAndCancellingFacesGiveNoNaN) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0},  // 0-2: a two-sided sheet: normals cancel
                   {5, 5, 5}, {5, 5, 5}, {6, 5, 5},  // 3-5: zero-area triangle only
                   {0, 0, 3}, {1, 0, 3}, {2, 0, 3}}; // 6-8: collinear
    m.indices = {0, 1, 2, 0, 2, 1, 3, 4, 5, 6, 7, 8};
    generate_normals(m);
    EXPECT_EQ(test::non_unit_normals(m), 0);
    for (int i : {0, 1, 2}) EXPECT_EQ(std::abs(m.normals[size_t(i)].z), 1.0f); // a face normal of the sheet
    for (int i = 3; i < 9; ++i) EXPECT_EQ(m.normals[size_t(i)], glm::vec3(0, 0, 1)); // no face to ask
}

TEST(Normals, FlatShadedUsesFaceNormals) {
    Mesh m = make_sphere(1.0f, 8, 4);
    Mesh f = flat_shaded(m);
    ASSERT_EQ(f.positions.size(), f.indices.size());
    for (size_t t = 0; t < f.indices.size(); t += 3) {
        glm::vec3 n = glm::normalize(
            glm::cross(f.positions[t + 1] - f.positions[t], f.positions[t + 2] - f.positions[t]));
        for (size_t k = 0; k < 3; ++k) EXPECT_LT(glm::length(f.normals[t + k] - n), 1e-6f);
    }
    EXPECT_EQ(f.tangents.size(), f.positions.size());
}

TEST(Normals, GeneratedTangents) {
    Mesh m = make_torus(1.0f, 0.4f, 16, 8);
    Mesh g = m;
    g.tangents.clear();
    generate_tangents(g);
    for (size_t i = 0; i < m.tangents.size(); ++i) {
        EXPECT_GT(glm::dot(glm::vec3(g.tangents[i]), glm::vec3(m.tangents[i])), 0.97f) << i;
        EXPECT_EQ(g.tangents[i].w, m.tangents[i].w) << i;
    }
}

} // namespace
} // namespace lobe
