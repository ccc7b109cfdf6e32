#include "runtime/scene/primitives.h"

#include <cmath>
#include <glm/gtc/constants.hpp>
#include <vector>

namespace lobe {

namespace {

void add_vertex(Mesh& m, glm::vec3 p, glm::vec3 n, glm::vec2 uv, glm::vec3 t) {
    m.positions.push_back(p);
    m.normals.push_back(n);
    m.uvs.push_back(uv);
    m.tangents.push_back(glm::vec4(t, 1.0f));
}

void add_triangle(Mesh& m, uint32_t a, uint32_t b, uint32_t c) {
    m.indices.insert(m.indices.end(), {a, b, c});
}

// (cos, sin) of 2*pi*i/n, with i taken modulo n so the seam column repeats column 0 bit for bit.
glm::vec2 circle(int i, int n) {
    double a = 2.0 * glm::pi<double>() * double(i % n) / double(n);
    return {float(std::cos(a)), float(std::sin(a))};
}

} // namespace

Mesh make_sphere(float radius, int segments, int rings) {
    Mesh m;
    // Vertex (i, j): u = i / segments around +y (phi = 2 pi u, starting at +z toward +x), v = j / rings from
    // the south pole (v = 0) to the north pole (v = 1). Each pole has one vertex per segment, at the
    // segment's centre u, so that uvs and tangents stay meaningful there; they share one exact position.
    const double pi = glm::pi<double>();
    auto add_pole = [&](float y) {
        for (int i = 0; i < segments; ++i) {
            double phi = 2.0 * pi * (double(i) + 0.5) / double(segments);
            glm::vec2 cs(float(std::cos(phi)), float(std::sin(phi)));
            add_vertex(m, glm::vec3(0.0f, radius * y, 0.0f), glm::vec3(0.0f, y, 0.0f),
                       glm::vec2(float((double(i) + 0.5) / double(segments)), y > 0.0f ? 1.0f : 0.0f),
                       glm::vec3(cs.x, 0.0f, -cs.y));
        }
    };
    add_pole(-1.0f);
    for (int j = 1; j < rings; ++j) {
        double theta = pi * (1.0 - double(j) / double(rings)); // polar angle from +y
        float st = float(std::sin(theta)), ct = float(std::cos(theta));
        for (int i = 0; i <= segments; ++i) {
            glm::vec2 cs = circle(i, segments);
            glm::vec3 n(st * cs.y, ct, st * cs.x);
            glm::vec3 t(cs.x, 0.0f, -cs.y); // d/dphi of the direction, normalized
            add_vertex(m, radius * n, n, glm::vec2(float(i) / float(segments), float(j) / float(rings)), t);
        }
    }
    add_pole(1.0f);
    const uint32_t s = uint32_t(segments);
    auto ring = [&](int i, int j) { return s + uint32_t(j - 1) * (s + 1) + uint32_t(i); }; // j in [1, rings)
    const uint32_t north = s + uint32_t(rings - 1) * (s + 1);
    for (int i = 0; i < segments; ++i) add_triangle(m, uint32_t(i), ring(i + 1, 1), ring(i, 1));
    for (int j = 1; j + 1 < rings; ++j)
        for (int i = 0; i < segments; ++i) {
            add_triangle(m, ring(i, j), ring(i + 1, j), ring(i + 1, j + 1));
            add_triangle(m, ring(i, j), ring(i + 1, j + 1), ring(i, j + 1));
        }
    for (int i = 0; i < segments; ++i)
        add_triangle(m, ring(i, rings - 1), ring(i + 1, rings - 1), north + uint32_t(i));
    return m;
}

namespace {

// One face of an axis-aligned box: the grid coordinate k in [0, n] maps to h * (2k - n) / n, which is
// exactly antisymmetric, so faces meeting at an edge produce bit-identical positions there.
struct Face {
    int axis;           // normal axis
    float sign;         // normal direction along it
    int u_axis, v_axis; // axes along which u and v grow
    float u_sign, v_sign;
};

void add_face(Mesh& m, const Face& f, float h, bool through_origin, int n) {
    uint32_t base = uint32_t(m.positions.size());
    auto coord = [&](int k) { return h * float(2 * k - n) / float(n); };
    glm::vec3 normal(0.0f), tangent(0.0f);
    normal[f.axis] = f.sign;
    tangent[f.u_axis] = f.u_sign;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            glm::vec3 p(0.0f);
            p[f.axis] =
                through_origin ? 0.0f : f.sign * coord(n); // coord(n), not h: same rounding as the edges
            p[f.u_axis] = f.u_sign * coord(i);
            p[f.v_axis] = f.v_sign * coord(j);
            add_vertex(m, p, normal, glm::vec2(float(i) / float(n), float(j) / float(n)), tangent);
        }
    auto at = [&](int i, int j) { return base + uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            add_triangle(m, at(i, j), at(i + 1, j), at(i + 1, j + 1));
            add_triangle(m, at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
}

} // namespace

Mesh make_plane(float size, int subdivisions) {
    Mesh m;
    add_face(m, {1, 1.0f, 0, 2, 1.0f, -1.0f}, 0.5f * size, true, subdivisions); // u along +x, v along -z
    return m;
}

Mesh make_cube(float size, int subdivisions) {
    // For each face cross(u direction, v direction) is the outward normal, so (u, v)-CCW quads are CCW
    // outside.
    static const Face faces[6] = {
        {0, 1.0f, 2, 1, -1.0f, 1.0f},  // +x: u along -z, v along +y
        {0, -1.0f, 2, 1, 1.0f, 1.0f},  // -x: u along +z
        {1, 1.0f, 0, 2, 1.0f, -1.0f},  // +y: u along +x, v along -z
        {1, -1.0f, 0, 2, 1.0f, 1.0f},  // -y: u along +x, v along +z
        {2, 1.0f, 0, 1, 1.0f, 1.0f},   // +z: u along +x, v along +y
        {2, -1.0f, 0, 1, -1.0f, 1.0f}, // -z: u along -x
    };
    Mesh m;
    float h = 0.5f * size;
    for (const Face& f : faces) add_face(m, f, h, false, subdivisions);
    return m;
}

Mesh make_torus(float major_radius, float minor_radius, int segments, int rings) {
    Mesh m;
    // u = i / segments around +y (same phi as the sphere), v = j / rings around the tube, starting outward.
    for (int j = 0; j <= rings; ++j) {
        glm::vec2 tube = circle(j, rings);
        for (int i = 0; i <= segments; ++i) {
            glm::vec2 cs = circle(i, segments);
            glm::vec3 radial(cs.y, 0.0f, cs.x);
            glm::vec3 n = tube.x * radial + glm::vec3(0.0f, tube.y, 0.0f);
            glm::vec3 p = major_radius * radial + minor_radius * n;
            add_vertex(m, p, n, glm::vec2(float(i) / float(segments), float(j) / float(rings)),
                       glm::vec3(cs.x, 0.0f, -cs.y));
        }
    }
    auto at = [&](int i, int j) { return uint32_t(j * (segments + 1) + i); };
    for (int j = 0; j < rings; ++j)
        for (int i = 0; i < segments; ++i) {
            add_triangle(m, at(i, j), at(i + 1, j), at(i + 1, j + 1));
            add_triangle(m, at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
    return m;
}

} // namespace lobe
