// libFuzzer target: any bytes as a Wavefront OBJ file -> lobe's checks (runtime/scene/obj_check.h) ->
// tinyobjloader -> lobe's mesh (one vertex per index triple, generated normals and tangents). A refusal
// must be a SceneError whose message names the file; an accepted mesh must keep mesh_invariants.h.
#include "runtime/scene/obj_loader.h"
#include "runtime/scene/scene_error.h"
#include "tests/fuzz/mesh_invariants.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace lobe;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    Mesh mesh;
    try {
        mesh = parse_obj(text, "fuzz.obj");
    } catch (const SceneError& e) {
        if (std::string_view(e.what()).substr(0, 9) != "fuzz.obj:")
            fuzz::finding(std::string("message without the file: ") + e.what());
        return 0;
    }
    fuzz::check_mesh(mesh, "fuzz.obj");
    return 0;
}
