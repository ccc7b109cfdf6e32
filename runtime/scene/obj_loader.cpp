#include "runtime/scene/obj_loader.h"

#include "runtime/scene/normals.h"
#include "runtime/scene/obj_chunks.h"
#include "runtime/scene/obj_check.h"
#include "runtime/scene/scene_error.h"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <istream>
#include <iterator>
#include <span>
#include <sstream>
#include <streambuf>
#include <tiny_obj_loader.h>
#include <vector>

namespace lobe {

namespace {

// The whole file in one read where its size is known (reading it character by character through
// an istreambuf_iterator cost as much as parsing it), into memory that big_buffer.h maps.
using FileText = raster::BigVector<char>;
FileText read_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SceneError(path.string() + ": error: cannot open the OBJ file");
    FileText text;
    std::error_code ec;
    const auto size = std::filesystem::is_regular_file(path, ec) ? std::filesystem::file_size(path, ec) : 0;
    if (!ec && size > 0) {
        text.resize(size);
        in.read(text.data(), std::streamsize(size));
        text.resize(size_t(in.gcount()));
    }
    if (!in.bad())
        text.insert(text.end(), std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) throw SceneError(path.string() + ": error: cannot read the OBJ file");
    return text;
}

// The mesh's vertices are the distinct (position, uv, normal) triples of the faces, numbered in the
// order of first use. Most positions are used with one uv and one normal only, so the vertices of
// a position are kept as a chain from first_[position]: a lookup is an array access and, rarely, a
// walk along the chain.
class VertexNumbering {
  public:
    explicit VertexNumbering(size_t positions) : first_(positions, kNone) { entries_.reserve(positions); }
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

// The mesh of the triangles' corners over the file's elements (3, 2 and 3 floats each), whichever
// reader found them.
class MeshBuilder {
  public:
    MeshBuilder(std::span<const float> vertices, std::span<const float> texcoords,
                std::span<const float> normals, size_t corners)
        : v_(vertices), vt_(texcoords), vn_(normals), npos_(vertices.size() / 3), nuv_(texcoords.size() / 2),
          nnorm_(normals.size() / 3), vertex_of_(npos_) {
        // most files have about one vertex per position
        mesh_.indices.reserve(corners);
        mesh_.positions.reserve(npos_);
        if (nnorm_ > 0) mesh_.normals.reserve(npos_);
        if (nuv_ > 0) mesh_.uvs.reserve(npos_);
    }
    // False for an index out of range.
    bool add(int position, int uv, int normal) {
        if (position < 0 || size_t(position) >= npos_ || (normal >= 0 && size_t(normal) >= nnorm_) ||
            (uv >= 0 && size_t(uv) >= nuv_))
            return false;
        const auto [vertex, inserted] = vertex_of_.find_or_add(position, uv, normal);
        if (inserted) {
            const float* p = &v_[3 * size_t(position)];
            mesh_.positions.emplace_back(p[0], p[1], p[2]);
            // normals and uvs are kept only if every vertex has one: once one lacks it, none is stored
            if (all_normals_) {
                glm::vec3 n(0.0f);
                if (normal >= 0) {
                    const float* q = &vn_[3 * size_t(normal)];
                    n = glm::vec3(q[0], q[1], q[2]);
                }
                float len = glm::length(n);
                if (!(len > 0.0f) || !std::isfinite(len))
                    all_normals_ = false, mesh_.normals.clear(); // generate_normals makes them all
                else
                    mesh_.normals.push_back(n / len);
            }
            if (all_uvs_ && uv < 0) all_uvs_ = false, mesh_.uvs.clear();
            if (all_uvs_) {
                const float* q = &vt_[2 * size_t(uv)];
                mesh_.uvs.emplace_back(q[0], q[1]);
            }
        }
        mesh_.indices.push_back(vertex);
        return true;
    }
    bool empty() const { return mesh_.indices.empty(); }
    Mesh finish(int threads) {
        if (!all_normals_) generate_normals(mesh_, threads);
        if (all_uvs_) generate_tangents(mesh_);
        return std::move(mesh_);
    }

  private:
    std::span<const float> v_, vt_, vn_;
    size_t npos_, nuv_, nnorm_;
    VertexNumbering vertex_of_;
    Mesh mesh_;
    bool all_normals_ = true, all_uvs_ = true;
};

// check_obj_text read every number lobe uses; this is the net under it, should tinyobjloader
// read a number otherwise
bool all_finite(std::initializer_list<std::span<const float>> values) {
    for (std::span<const float> v : values)
        for (float x : v)
            if (!std::isfinite(x)) return false;
    return true;
}

} // namespace

Mesh load_obj(const std::filesystem::path& path, int threads) {
    const FileText text = read_file(path);
    return parse_obj(std::string_view(text.data(), text.size()), path, threads);
}

Mesh parse_obj(std::string_view text, const std::filesystem::path& path, int threads, ObjReader reader) {
    auto fail = [&](const std::string& what) -> SceneError {
        return SceneError(path.string() + ": error: " + what);
    };
    // what tinyobjloader would let through silently (obj_check.h)
    const ObjSummary summary = check_obj_text(text, path, threads);
    if (summary.plain_triangles && reader == ObjReader::Chunks) {
        if (const std::optional<ObjData> data = read_plain_triangles(summary, threads)) {
            if (!all_finite({data->vertices, data->texcoords, data->normals}))
                throw fail("vertex data that is not a finite float");
            MeshBuilder mesh(data->vertices, data->texcoords, data->normals, data->corners.size());
            for (const ObjCorner& c : data->corners)
                if (!mesh.add(c.v, c.vt, c.vn)) throw fail("face index out of range");
            if (mesh.empty()) throw fail("no faces");
            return mesh.finish(threads);
        }
    }
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    TextStreamBuf buf(text);
    std::istream in(&buf);
    // materials are ignored: `mtllib` reads from an empty stream, never from a file
    std::istringstream no_mtl;
    tinyobj::MaterialStreamReader mtl(no_mtl);
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, &mtl, /*triangulate=*/true,
                          /*default_vcols_fallback=*/false)) {
        while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
        throw fail(err.empty() ? "cannot read OBJ file" : err);
    }
    if (!all_finite({attrib.vertices, attrib.texcoords, attrib.normals}))
        throw fail("vertex data that is not a finite float");
    size_t corners = 0;
    for (const tinyobj::shape_t& shape : shapes) corners += shape.mesh.indices.size();
    MeshBuilder mesh(attrib.vertices, attrib.texcoords, attrib.normals, corners);
    for (const tinyobj::shape_t& shape : shapes) {
        const auto& face_sizes = shape.mesh.num_face_vertices;
        size_t offset = 0;
        for (size_t f = 0; f < face_sizes.size(); ++f) {
            if (face_sizes[f] != 3)
                throw fail("shape '" + shape.name + "': face that cannot be triangulated");
            for (size_t k = 0; k < 3; ++k) {
                const tinyobj::index_t& ix = shape.mesh.indices[offset + k];
                if (!mesh.add(ix.vertex_index, ix.texcoord_index, ix.normal_index))
                    throw fail("shape '" + shape.name + "': face index out of range");
            }
            offset += 3;
        }
    }
    if (mesh.empty()) throw fail("no faces");
    return mesh.finish(threads);
}

} // namespace lobe
