#include "runtime/scene/obj_loader.h"

#include "runtime/scene/normals.h"
#include "runtime/scene/obj_check.h"
#include "runtime/scene/scene_error.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <tiny_obj_loader.h>
#include <tuple>

namespace lobe {

Mesh load_obj(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SceneError(path.string() + ": error: cannot open the OBJ file");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw SceneError(path.string() + ": error: cannot read the OBJ file");
    return parse_obj(text, path);
}

Mesh parse_obj(std::string_view text, const std::filesystem::path& path) {
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    config.mtl_search_path = path.parent_path().string(); // materials are ignored, but keep lookups local
    tinyobj::ObjReader reader;
    auto fail = [&](const std::string& what) -> SceneError {
        return SceneError(path.string() + ": error: " + what);
    };
    check_obj_text(text, path); // what tinyobjloader would let through silently (obj_check.h)
    if (!reader.ParseFromString(std::string(text), "", config)) {
        std::string err = reader.Error();
        while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
        throw fail(err.empty() ? "cannot read OBJ file" : err);
    }
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    // check_obj_text read every number lobe uses; this is the net under it, should tinyobjloader
    // read a number otherwise
    for (const auto* values : {&attrib.vertices, &attrib.texcoords, &attrib.normals})
        for (float x : *values)
            if (!std::isfinite(x)) throw fail("vertex data that is not a finite float");
    size_t npos = attrib.vertices.size() / 3, nnorm = attrib.normals.size() / 3,
           nuv = attrib.texcoords.size() / 2;

    Mesh mesh;
    bool all_normals = true, all_uvs = true;
    std::map<std::tuple<int, int, int>, uint32_t> vertex_of; // (position, uv, normal) -> vertex
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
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
                auto key = std::make_tuple(ix.vertex_index, ix.texcoord_index, ix.normal_index);
                auto [it, inserted] = vertex_of.emplace(key, uint32_t(mesh.positions.size()));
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
                mesh.indices.push_back(it->second);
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
