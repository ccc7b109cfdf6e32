// Valid scenes: values, defaults, path resolution, round trip through scene_to_json, build_mesh.
#include "mesh_test_util.h"
#include "scene_test_util.h"

#include "runtime/scene/scene.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace lobe {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
const fs::path kMeshes = fs::path(LOBE_SOURCE_DIR) / "examples" / "meshes";

// The example of docs/scene.md, in a temporary folder with materials/mine.lobe and meshes/bunny.obj.
const char* kExample = R"({
  // comments are allowed
  "image":   { "width": 800, "height": 600, "background": [0, 0, 0], "samples": 4 },
  "camera":  { "type": "perspective", "eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0], "fov": 40 },
  "shading": "phong",
  "lights": [
    { "type": "directional", "direction": [-1, -1, -1], "color": [1, 1, 1], "intensity": 1.0 },
    { "type": "point", "position": [2, 3, 4], "color": [1, 0.9, 0.8], "intensity": 20,
      "attenuation": "inverse-square" },
    { "type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "angle": 30, "softness": 0.25,
      "intensity": 10 },
    { "type": "ambient", "color": [0.05, 0.05, 0.05] },
    { "type": "environment", "color": [1, 1, 1], "intensity": 1.0 }
  ],
  "materials": {
    "red":   { "shader": "blinn_phong", "params": { "kd": [0.8, 0.1, 0.1], "shininess": 64 } },
    "mine":  { "shader": "materials/mine.lobe", "params": { } }
  },
  "objects": [
    { "mesh": "sphere", "subdivisions": 64, "material": "red",
      "transform": { "translate": [1, 2, 3], "rotate": [0, 90, 0], "scale": 2 } },
    { "mesh": "meshes/bunny.obj", "material": "mine", "shading": "gouraud" },
    { "mesh": "torus", "major_radius": 2, "minor_radius": 0.5, "segments": 12, "rings": 6,
      "material": "red" },
    { "mesh": "plane", "size": 10, "subdivisions": 2, "material": "red",
      "transform": { "scale": [1, -1, 1] } }
  ]
})";

struct TempScene {
    fs::path dir;
    TempScene() {
        dir = fs::temp_directory_path() / ("lobe_scene_test_" + std::to_string(::getpid()));
        fs::create_directories(dir / "materials");
        fs::create_directories(dir / "meshes");
        std::ofstream(dir / "materials" / "mine.lobe") << "// test material\n";
        fs::copy_file(kMeshes / "blob.obj", dir / "meshes" / "bunny.obj",
                      fs::copy_options::overwrite_existing);
        std::ofstream(dir / "scene.json") << kExample;
    }
    ~TempScene() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
};

TEST(SceneParse, ExampleValues) {
    TempScene t;
    Scene s = load_scene(t.dir / "scene.json");
    EXPECT_EQ(s.dir, t.dir);
    EXPECT_EQ(s.image.width, 800);
    EXPECT_EQ(s.image.samples, 4);
    EXPECT_EQ(s.camera.type, Projection::Perspective);
    EXPECT_EQ(s.camera.fov, 40.0f);
    EXPECT_EQ(s.shading, Shading::Phong);
    ASSERT_EQ(s.lights.size(), 5u);
    EXPECT_EQ(s.lights[0].type, LightType::Directional);
    EXPECT_EQ(s.lights[0].direction, glm::vec3(-1, -1, -1)); // as written; L = -normalize(direction)
    EXPECT_EQ(s.lights[1].attenuation, Attenuation::InverseSquare);
    EXPECT_EQ(s.lights[1].radiance(), glm::vec3(20.0f, 18.0f, 16.0f));
    EXPECT_EQ(s.lights[2].type, LightType::Spot);
    EXPECT_EQ(s.lights[2].attenuation, Attenuation::InverseSquare); // the default
    EXPECT_FLOAT_EQ(s.lights[2].inner_angle, 22.5f);                // angle * (1 - softness)
    EXPECT_EQ(s.lights[3].radiance(), glm::vec3(0.05f));
    EXPECT_EQ(s.lights[4].type, LightType::Environment);

    ASSERT_EQ(s.materials.size(), 2u);
    EXPECT_TRUE(s.materials.at("red").is_stdlib());
    EXPECT_EQ(s.materials.at("red").stdlib, "blinn_phong");
    EXPECT_EQ(s.materials.at("red").params["shininess"], 64);
    EXPECT_FALSE(s.materials.at("mine").is_stdlib());
    EXPECT_EQ(s.materials.at("mine").file, t.dir / "materials" / "mine.lobe");
    EXPECT_TRUE(s.materials.at("mine").file.is_absolute());

    ASSERT_EQ(s.objects.size(), 4u);
    const Object& sphere = s.objects[0];
    EXPECT_EQ(sphere.kind, MeshKind::Sphere);
    EXPECT_EQ(sphere.params.segments, 64);
    EXPECT_EQ(sphere.params.rings, 32);
    EXPECT_EQ(sphere.transform.scale, glm::vec3(2.0f));
    EXPECT_EQ(sphere.transform.rotate, glm::vec3(0, 90, 0));
    EXPECT_EQ(s.shading_of(sphere), Shading::Phong);
    EXPECT_EQ(s.objects[1].kind, MeshKind::Obj);
    EXPECT_EQ(s.objects[1].file, t.dir / "meshes" / "bunny.obj");
    EXPECT_EQ(s.shading_of(s.objects[1]), Shading::Gouraud);
    EXPECT_EQ(s.objects[2].params.major_radius, 2.0f);
    EXPECT_EQ(s.objects[2].params.rings, 6);
}

TEST(SceneParse, Defaults) {
    Scene s = parse_scene(R"({"camera": {"eye": [1, 2, 3]}, "objects": []})", "/tmp", "s");
    EXPECT_EQ(s.image, Image{});
    EXPECT_EQ(s.image.width, 800);
    EXPECT_EQ(s.image.height, 600);
    EXPECT_EQ(s.camera.target, glm::vec3(0.0f));
    EXPECT_EQ(s.camera.up, glm::vec3(0, 1, 0));
    EXPECT_EQ(s.camera.fov, 40.0f);
    EXPECT_EQ(s.shading, Shading::Phong);
    EXPECT_FALSE(s.clamp_negative); // negative radiance kept (and warned about)
    EXPECT_TRUE(s.lights.empty());
    Scene spot = parse_scene(R"({"camera": {"eye": [1, 2, 3]}, "objects": [],
                                 "lights": [{"type": "spot", "position": [0, 1, 0],
                                             "direction": [0, -1, 0]}]})",
                             "/tmp", "s");
    EXPECT_EQ(spot.lights[0].angle, 30.0f);
    EXPECT_EQ(spot.lights[0].inner_angle, 30.0f * (1.0f - 0.1f)); // default softness 0.1
    EXPECT_EQ(spot.lights[0].attenuation, Attenuation::InverseSquare);
    Scene o = parse_scene(R"({"camera": {"type": "orthographic", "eye": [0, 0, 3], "height": 4, "near": -1},
                              "objects": []})",
                          "/tmp", "s");
    EXPECT_EQ(o.camera.type, Projection::Orthographic);
    EXPECT_EQ(o.camera.height, 4.0f);
    EXPECT_EQ(o.camera.znear, -1.0f); // orthographic views may start behind the eye
}

TEST(SceneParse, RoundTrip) {
    TempScene t;
    Scene s = load_scene(t.dir / "scene.json");
    json j = scene_to_json(s);
    Scene again = parse_scene(j.dump(), "/somewhere/else", "round-trip");
    again.dir = s.dir; // everything else is absolute already
    EXPECT_EQ(again, s);
    // And a second trip gives the same JSON text.
    EXPECT_EQ(scene_to_json(again).dump(), j.dump());
    // The comparison is not vacuous.
    again.lights[2].inner_angle += 1.0f;
    EXPECT_NE(again, s);
    // negative_radiance survives the trip too
    s.clamp_negative = true;
    EXPECT_EQ(parse_scene(scene_to_json(s).dump(), "/x", "rt").clamp_negative, true);
    EXPECT_TRUE(parse_scene(R"({"camera": {"eye": [1, 2, 3]}, "objects": [], "negative_radiance": "clamp"})",
                            "/tmp", "s")
                    .clamp_negative);
}

TEST(SceneParse, BuildMeshAppliesTransform) {
    TempScene t;
    Scene s = load_scene(t.dir / "scene.json");
    Mesh sphere = build_mesh(s.objects[0], s);
    for (const glm::vec3& p : sphere.positions) EXPECT_NEAR(glm::length(p - glm::vec3(1, 2, 3)), 2.0f, 1e-5f);
    EXPECT_EQ(test::misoriented_triangles(sphere), 0);
    Mesh bunny = build_mesh(s.objects[1], s);
    EXPECT_EQ(bunny.triangle_count(), 320u);
    Mesh torus = build_mesh(s.objects[2], s);
    EXPECT_EQ(torus.triangle_count(), size_t(2 * 12 * 6));
    Mesh plane = build_mesh(s.objects[3], s); // mirrored in y: now faces down, still CCW from its front
    for (const glm::vec3& n : plane.normals) EXPECT_EQ(n, glm::vec3(0, -1, 0));
    EXPECT_EQ(test::misoriented_triangles(plane), 0);
}

} // namespace
} // namespace lobe
