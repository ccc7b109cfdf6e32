#include "runtime/scene/obj_loader.h"

#include "runtime/scene/normals.h"
#include "runtime/scene/obj_check.h"
#include "runtime/scene/scene_error.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <streambuf>
#include <tiny_obj_loader.h>
#include <vector>

namespace lobe {

Mesh load_obj(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SceneError(path.string() + ": error: cannot open the OBJ file");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw SceneError(path.string() + ": error: cannot read the OBJ file");
    return parse_obj(text, path);
}

namespace {

// The text as a read-only stream buffer, without copying it (ObjReader::ParseFromString takes a
// std::string and copies it into a stringbuf: two copies of a large file, and their page faults).
struct ViewBuf : std::streambuf {
    explicit ViewBuf(std::string_view text) {
        char* p = const_cast<char*>(text.data()); // get area only: never written through
        setg(p, p, p + text.size());
    }
};

// The mesh's vertices are the distinct (position, uv, normal) triples of the faces, numbered in the
// order of first use. Most positions are used with one uv and one normal only, so the vertices of
// a position are kept as a chain from first_[position]: a lookup is an array access and, rarely, a
// walk along the chain.
class VertexNumbering {
  public:
    explicit VertexNumbering(size_t positions) : first_(positions, kNone) {}
    // The vertex of the triple, and whether it is new (then it is numbered size() - 1).
    std::pair<uint32_t, bool> find_or_add(int position, int uv, int normal) {
        uint32_t* link = &first_[size_t(position)];
        while (*link != kNone) {
            const Entry& e = entries_[*link];
            if (e.uv == uv && e.normal == normal) return {*link, false};
            link = &entries_[*link].next;
        }
        const uint32_t vertex = uint32_t(entries_.size());
        *link = vertex; // before the push_back: `link` may point into entries_
        entries_.push_back({uv, normal, kNone});
        return {vertex, true};
    }

  private:
    static constexpr uint32_t kNone = UINT32_MAX;
    struct Entry {
        int uv, normal;
        uint32_t next; // the next vertex with the same position
    };
    std::vector<uint32_t> first_;
    std::vector<Entry> entries_;
};

} // namespace

Mesh parse_obj(std::string_view text, const std::filesystem::path& path) {
    auto fail = [&](const std::string& what) -> SceneError {
        return SceneError(path.string() + ": error: " + what);
    };
    check_obj_text(text, path); // what tinyobjloader would let through silently (obj_check.h)
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    ViewBuf buf(text);
    std::istream in(&buf);
    // materials are ignored: `mtllib` reads from an empty stream, never from a file
    std::istringstream no_mtl;
    tinyobj::MaterialStreamReader mtl(no_mtl);
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, &mtl, /*triangulate=*/true,
                          /*default_vcols_fallback=*/false)) {
        while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
        throw fail(err.empty() ? "cannot read OBJ file" : err);
    }
    // check_obj_text read every number lobe uses; this is the net under it, should tinyobjloader
    // read a number otherwise
    for (const auto* values : {&attrib.vertices, &attrib.texcoords, &attrib.normals})
        for (float x : *values)
            if (!std::isfinite(x)) throw fail("vertex data that is not a finite float");
    size_t npos = attrib.vertices.size() / 3, nnorm = attrib.normals.size() / 3,
           nuv = attrib.texcoords.size() / 2;

    Mesh mesh;
    bool all_normals = true, all_uvs = true;
    VertexNumbering vertex_of(npos);
    for (const tinyobj::shape_t& shape : shapes) {
        const auto& face_sizes = shape.mesh.num_face_vertices;
        size_t offset = 0;
        for (size_t f = 0; f < face_sizes.size(); ++f) {
            if (face_sizes[f] != 3)
                throw fail("shape '" + shape.name + "': face that cannot be triangulated");
            for (size_t k = 0; k < 3; ++k) {
                const tinyobj::index_t& ix = shape.mesh.indices[offset + k];
                if (ix.vertex_index < 0 || size_t(ix.vertex_index) >= npos ||
                    (ix.normal_index >= 0 && size_t(ix.normal_index) >= nnorm) ||
                    (ix.texcoord_index >= 0 && size_t(ix.texcoord_index) >= nuv))
                    throw fail("shape '" + shape.name + "': face index out of range");
                const auto [vertex, inserted] =
                    vertex_of.find_or_add(ix.vertex_index, ix.texcoord_index, ix.normal_index);
                if (inserted) {
                    const float* p = &attrib.vertices[3 * size_t(ix.vertex_index)];
                    mesh.positions.emplace_back(p[0], p[1], p[2]);
                    glm::vec3 n(0.0f);
                    if (ix.normal_index >= 0) {
                        const float* q = &attrib.normals[3 * size_t(ix.normal_index)];
                        n = glm::vec3(q[0], q[1], q[2]);
                    }
                    float len = glm::length(n);
                    if (!(len > 0.0f) || !std::isfinite(len)) all_normals = false;
                    mesh.normals.push_back(len > 0.0f ? n / len : n);
                    glm::vec2 uv(0.0f);
                    if (ix.texcoord_index >= 0) {
                        const float* t = &attrib.texcoords[2 * size_t(ix.texcoord_index)];
                        uv = glm::vec2(t[0], t[1]);
                    } else {
                        all_uvs = false;
                    }
                    mesh.uvs.push_back(uv);
                }
                mesh.indices.push_back(vertex);
            }
            offset += 3;
        }
    }
    if (mesh.indices.empty()) throw fail("no faces");
    if (!all_normals) generate_normals(mesh);
    if (all_uvs)
        generate_tangents(mesh);
    else
        mesh.uvs.clear();
    return mesh;
}

} // namespace lobe
