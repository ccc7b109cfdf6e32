// libFuzzer target: any bytes as a Wavefront OBJ file -> lobe's checks (runtime/scene/obj_check.h) ->
// tinyobjloader -> lobe's mesh (one vertex per index triple, generated normals and tangents). A refusal
// must be a SceneError whose message names the file; an accepted mesh must keep mesh_invariants.h.
// Both readers (obj_loader.h: the chunked one, on 2 threads, and LoadObj) must give the same mesh,
// bit for bit, or the same message.
#include "runtime/scene/obj_loader.h"
#include "runtime/scene/scene_error.h"
#include "tests/fuzz/mesh_invariants.h"

#include <cstring>

namespace {

// The mesh's arrays as bytes, or the message.
std::string outcome(std::string_view text, lobe::ObjReader reader, lobe::Mesh& mesh) {
    try {
        mesh = lobe::parse_obj(text, "fuzz.obj", 2, reader);
    } catch (const lobe::SceneError& e) {
        return std::string("error: ") + e.what();
    }
    std::string bytes;
    auto add = [&](const auto& v) {
        bytes += std::to_string(v.size()) + ":";
        bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(v[0]));
    };
    add(mesh.positions), add(mesh.normals), add(mesh.uvs), add(mesh.tangents), add(mesh.indices);
    return bytes;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace lobe;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    Mesh mesh, library;
    const std::string chunks = outcome(text, ObjReader::Chunks, mesh);
    if (chunks != outcome(text, ObjReader::Library, library))
        fuzz::finding("the chunked reader and LoadObj disagree");
    if (chunks.rfind("error: ", 0) == 0) {
        if (chunks.substr(7, 9) != "fuzz.obj:")
            fuzz::finding("message without the file: " + chunks.substr(7));
        return 0;
    }
    fuzz::check_mesh(mesh, "fuzz.obj");
    return 0;
}
