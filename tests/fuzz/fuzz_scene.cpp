// libFuzzer target: any bytes as a scene file (JSON) -> the scene reader (runtime/scene). A refusal must
// be a SceneError naming the file; an accepted scene must read back equal from scene_to_json (its
// documented inverse), and its built-in meshes, where small, must keep mesh_invariants.h.
#include "runtime/scene/scene.h"
#include "tests/fuzz/mesh_invariants.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace lobe;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    Scene scene;
    try {
        scene = parse_scene(text, "/fuzz", "fuzz.json");
    } catch (const SceneError& e) {
        if (std::string_view(e.what()).substr(0, 10) != "fuzz.json:")
            fuzz::finding(std::string("message without the file: ") + e.what());
        return 0;
    }
    const std::string written = scene_to_json(scene).dump();
    Scene again;
    try {
        again = parse_scene(written, "/fuzz", "written.json");
    } catch (const SceneError& e) {
        fuzz::finding(std::string("the written scene does not read back: ") + e.what() + "\n" + written);
    }
    if (!(again == scene)) fuzz::finding("the written scene reads back different:\n" + written);
    for (const Object& o : scene.objects) {
        if (o.kind == MeshKind::Obj) continue; // no files here
        const double t = scene.quality.tessellation;
        if (double(o.params.segments) * o.params.rings * t * t > 20000 || o.params.subdivisions * t > 100)
            continue;
        try {
            fuzz::check_mesh(build_mesh(o, scene), "a built-in mesh");
        } catch (const SceneError& e) {
            fuzz::finding(std::string("build_mesh refused an accepted scene's object: ") + e.what());
        }
    }
    return 0;
}
