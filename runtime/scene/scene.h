// A scene as read from its JSON file (format: docs/scene.md). Plain data with defaults; the loader checks
// every value and names the JSON path of the first problem in a SceneError.
#pragma once

#include "lang/ir/policy.h"
#include "lang/passes/reflection.h"
#include "runtime/scene/camera.h"
#include "runtime/scene/light.h"
#include "runtime/scene/mesh.h"
#include "runtime/scene/scene_error.h"
#include "runtime/scene/transform.h"

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lobe {

enum class Shading { Flat, Gouraud, Phong };

struct Image {
    int width = 800;
    int height = 600;
    glm::vec3 background{0.0f}; // linear RGB
    int samples = 1;            // per pixel, a perfect square (k x k regular grid)
    bool operator==(const Image&) const = default;
};

struct MaterialRef {
    // Exactly one of the two is set: a stdlib material name ("blinn_phong") or an absolute .lobe path.
    std::string stdlib;
    std::filesystem::path file;
    nlohmann::json params = nlohmann::json::object(); // type-checked against the material by the render layer

    bool is_stdlib() const { return !stdlib.empty(); }
    bool operator==(const MaterialRef&) const = default;
};

enum class MeshKind { Sphere, Plane, Cube, Torus, Obj };

struct MeshParams {
    float radius = 1.0f;       // sphere
    float size = 2.0f;         // plane, cube: side length
    float major_radius = 1.0f; // torus
    float minor_radius = 0.25f;
    int segments = 64;    // sphere, torus: around the y axis
    int rings = 32;       // sphere: pole to pole; torus: around the tube
    int subdivisions = 1; // plane, cube: quads per side
    bool operator==(const MeshParams&) const = default;
};

struct Object {
    MeshKind kind = MeshKind::Sphere;
    std::filesystem::path file; // MeshKind::Obj: absolute path
    MeshParams params;
    std::string material;           // a key of Scene::materials
    std::optional<Shading> shading; // overrides Scene::shading
    Transform transform;
    bool operator==(const Object&) const = default;
};

// Accuracy knobs that are not the image's or an object's (docs/scene.md, docs/accuracy.md).
struct Quality {
    MathPolicy math = MathPolicy::Exact;      // "math": "exact" | "fast" | "double" (lang/ir/policy.h)
    int env_samples = kDefaultEnvSamples;     // "env_samples": directions of an environment light's integral
    EnvScheme env_scheme = kDefaultEnvScheme; // "env_scheme": how they are chosen (lang/passes/reflection.h)
    double tessellation = 1.0; // "tessellation": factor on built-in meshes' segments/rings/subdivisions
    bool operator==(const Quality&) const = default;
};

struct Scene {
    Image image;
    Quality quality;
    Camera camera;
    Shading shading = Shading::Phong;
    // "negative_radiance": what a material's negative colour components become: kept (the default;
    // the render warns) or clamped to 0 at the material's output on both back ends
    bool clamp_negative = false;
    std::vector<Light> lights;
    std::map<std::string, MaterialRef> materials;
    std::vector<Object> objects;
    std::filesystem::path dir; // absolute folder of the scene file; relative paths were resolved against it

    Shading shading_of(const Object& o) const { return o.shading.value_or(shading); }
    bool operator==(const Scene&) const = default;
};

// Reads and checks a scene file. Messages start with the path as given.
Scene load_scene(const std::filesystem::path& path);
// Parses scene text; relative paths resolve against `dir` (made absolute); `name` prefixes messages.
Scene parse_scene(std::string_view json, std::filesystem::path dir, std::string_view name);
// The scene as JSON that parse_scene reads back to an equal Scene (paths are written absolute).
nlohmann::json scene_to_json(const Scene& scene);

// The object's mesh in world space (built-in or OBJ, transform applied). Throws SceneError for a bad OBJ.
Mesh build_mesh(const Object& object, const Scene& scene,
                int threads = 0); // threads: OBJ files (0: all cores)

const char* to_string(Shading s);
const char* to_string(LightType t);

} // namespace lobe
