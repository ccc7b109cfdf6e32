// Every kind of scene error, with its exact message and JSON path.
#include "scene_test_util.h"

#include "runtime/scene/scene.h"

#include <filesystem>
#include <gtest/gtest.h>

namespace lobe {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
const fs::path kExamples = fs::path(LOBE_SOURCE_DIR) / "examples";

std::string error_of_text(const std::string& text) {
    try {
        parse_scene(text, kExamples, "scene.json");
    } catch (const SceneError& e) {
        return e.what();
    }
    return "(no error)";
}

std::string error_of(const json& j) {
    return error_of_text(j.dump(2));
}

TEST(SceneErrors, BaseSceneIsValid) {
    EXPECT_EQ(error_of(test::base_scene()), "(no error)");
}

// JSON would keep the last of two equal keys and drop the first without a word: an error naming the
// object; a number beyond double's range is an error at its line and column, not an internal error.
TEST(SceneErrors, DuplicateKeysAndOverflowingNumbers) {
    const std::string head = R"({ "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
  "objects": [{"mesh": "sphere"}],
  "lights": [{"type": "point", "position": [1, 1, 1]}, )";
    EXPECT_EQ(
        error_of_text(head + R"({"type": "directional", "intensity": 2, "intensity": 3}] })"),
        "scene.json: error: /lights/1: duplicate key 'intensity' (JSON would keep only the last; write it "
        "once)");
    EXPECT_EQ(error_of_text(R"({ "camera": {"eye": [0, 0, 3]}, "camera": {"eye": [0, 0, 4]} })"),
              "scene.json: error: /: duplicate key 'camera' (JSON would keep only the last; write it once)");
    EXPECT_EQ(error_of_text(R"({ "materials": {"a/b~": {"shader": "lambert", "shader": "phong"}} })"),
              "scene.json: error: /materials/a~1b~0: duplicate key 'shader' (JSON would keep only the last; "
              "write it once)");
    // a top-level key given again after a nested array
    EXPECT_EQ(error_of_text(head +
                            R"({"type": "directional", "intensity": 2}], "objects": [{"mesh": "sphere"}] })"),
              "scene.json: error: /: duplicate key 'objects' (JSON would keep only the last; write it once)");
    // equal keys in sibling objects ("type" in both lights) are fine; this scene's fault is elsewhere
    EXPECT_EQ(error_of_text(head + R"({"type": "point", "position": [2, 2, 2], "intensity": 2}] })")
                  .find("duplicate"),
              std::string::npos);
    EXPECT_EQ(error_of_text(R"({ "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
  "objects": [{"mesh": "sphere"}], "lights": [{"type": "directional", "intensity": 1e400}] })"),
              "scene.json:2:84: error: number overflow parsing '1e400' (beyond the range of a double)");
}

TEST(SceneErrors, UnknownKeysNameTheirPath) {
    json j = test::base_scene();
    j["objects"][1]["transform"] = {{"translat", {0, 0, 0}}};
    EXPECT_EQ(error_of(j), "scene.json: error: /objects/1/transform/translat: unknown key (expected one of: "
                           "translate, rotate, scale)");
    j = test::base_scene();
    j["objects"][1]["transfrom"] = json::object();
    EXPECT_EQ(error_of(j),
              "scene.json: error: /objects/1/transfrom: unknown key (expected one of: mesh, material, "
              "shading, transform, size, subdivisions)");
    j = test::base_scene();
    j["camera"]["height"] = 2; // orthographic only
    EXPECT_EQ(error_of(j),
              "scene.json: error: /camera/height: unknown key (expected one of: type, eye, target, up, "
              "fov, near, far)");
    j = test::base_scene();
    j["lights"][0]["position"] = {1, 2, 3}; // not for directional lights
    EXPECT_EQ(error_of(j),
              "scene.json: error: /lights/0/position: unknown key (expected one of: type, direction, "
              "color, intensity)");
    j = test::base_scene();
    j["renderer"] = "fast";
    EXPECT_EQ(error_of(j),
              "scene.json: error: /renderer: unknown key (expected one of: image, camera, shading, "
              "math, env_samples, env_scheme, tessellation, negative_radiance, lights, materials, objects)");
    j = test::base_scene();
    j["materials"]["a/b"] = {{"shader", "lambert"}, {"param", json::object()}};
    EXPECT_EQ(error_of(j),
              "scene.json: error: /materials/a~1b/param: unknown key (expected one of: shader, params)");
    j = test::base_scene();
    j["negative_radiance"] = "zero";
    EXPECT_NE(error_of(j).find("scene.json: error: /negative_radiance: "), std::string::npos) << error_of(j);
}

TEST(SceneErrors, WrongTypesAndLengths) {
    json j = test::base_scene();
    j["image"]["width"] = "800";
    EXPECT_EQ(error_of(j), "scene.json: error: /image/width: expected an integer, got a string (\"800\")");
    j = test::base_scene();
    j["image"]["width"] = 64.5;
    EXPECT_EQ(error_of(j), "scene.json: error: /image/width: expected an integer (got 64.5)");
    j = test::base_scene();
    j["camera"]["eye"] = {0, 5};
    EXPECT_EQ(error_of(j), "scene.json: error: /camera/eye: expected an array of 3 numbers (got 2 elements)");
    j = test::base_scene();
    j["camera"]["eye"] = {0, "5", 1};
    EXPECT_EQ(error_of(j), "scene.json: error: /camera/eye/1: expected a number, got a string (\"5\")");
    j = test::base_scene();
    j["lights"] = json::object();
    EXPECT_EQ(error_of(j), "scene.json: error: /lights: expected an array, got an object");
    j = test::base_scene();
    j["materials"]["red"]["params"] = json::array({1, 2});
    EXPECT_EQ(error_of(j), "scene.json: error: /materials/red/params: expected an object, got an array");
    j = test::base_scene();
    j["objects"][0]["mesh"] = 3;
    EXPECT_EQ(error_of(j), "scene.json: error: /objects/0/mesh: expected a string, got a number (3)");
    j = test::base_scene();
    j["objects"][0]["transform"] = {{"scale", {1, 2}}};
    EXPECT_EQ(
        error_of(j),
        "scene.json: error: /objects/0/transform/scale: expected an array of 3 numbers (got 2 elements)");
}

TEST(SceneErrors, OutOfRangeValues) {
    struct Case {
        const char* pointer;
        json value;
        const char* message;
    } cases[] = {
        {"/image/width", 0, "/image/width: must be in [1, 16384] (got 0)"},
        {"/image/height", -3, "/image/height: must be in [1, 16384] (got -3)"},
        {"/image/samples", 2, "/image/samples: must be a perfect square: 1, 4, 9, 16, ... (got 2)"},
        {"/image/background", {0, -0.5, 0}, "/image/background/1: must be >= 0 (got -0.5)"},
        {"/camera/fov", 180, "/camera/fov: must be in (0, 180) (got 180)"},
        {"/camera/fov", 0, "/camera/fov: must be in (0, 180) (got 0)"},
        {"/camera/near", 0, "/camera/near: must be > 0 (got 0)"},
        {"/camera/far", 0.05, "/camera/far: far (0.05) must be greater than near (0.1)"},
        {"/camera/target", {0, 0, 5}, "/camera/target: target must differ from eye"},
        {"/camera/up", {0, 0, 2}, "/camera/up: up must be non-zero and not parallel to the view direction"},
        {"/lights/0/intensity", -1, "/lights/0/intensity: must be >= 0 (got -1)"},
        {"/lights/0/direction", {0, 0, 0}, "/lights/0/direction: direction must be non-zero"},
        {"/lights/0/type", "area",
         "/lights/0/type: unknown light type 'area' (expected one of: directional, point, "
         "spot, ambient, environment)"},
        {"/shading", "toon", "/shading: unknown shading mode 'toon' (expected one of: flat, gouraud, phong)"},
        {"/camera/type", "fisheye",
         "/camera/type: unknown camera type 'fisheye' (expected one of: perspective, "
         "orthographic)"},
        {"/objects/0/material", "blue", "/objects/0/material: unknown material 'blue' (defined: red)"},
        {"/objects/0/mesh", "teapot",
         "/objects/0/mesh: unknown mesh 'teapot' (expected one of: sphere, plane, "
         "cube, torus, or a path to an .obj file)"},
        {"/objects/0/segments", 2, "/objects/0/segments: must be in [3, 4096] (got 2)"},
        {"/objects/0/radius", -1, "/objects/0/radius: must be > 0 (got -1)"},
        {"/objects/0/transform", {{"scale", 0}}, "/objects/0/transform/scale: scale must be non-zero"},
        {"/materials/red/shader", "blinn-phong",
         "/materials/red/shader: 'blinn-phong' is neither a stdlib material "
         "name nor a path to a .lobe or .brdf file"},
    };
    for (const Case& c : cases) {
        json j = test::base_scene();
        j[json::json_pointer(c.pointer)] = c.value;
        EXPECT_EQ(error_of(j), std::string("scene.json: error: ") + c.message);
    }
}

TEST(SceneErrors, MissingKeysAndFiles) {
    json j = test::base_scene();
    j.erase("camera");
    EXPECT_EQ(error_of(j), "scene.json: error: missing required key 'camera'");
    j = test::base_scene();
    j["objects"][1].erase("material");
    EXPECT_EQ(error_of(j), "scene.json: error: /objects/1: missing required key 'material'");
    j = test::base_scene();
    j["lights"][0] = {{"type", "point"}};
    EXPECT_EQ(error_of(j), "scene.json: error: /lights/0: missing required key 'position'");
    j = test::base_scene();
    j["objects"][0]["mesh"] = "meshes/bunny.obj";
    EXPECT_EQ(error_of(j), "scene.json: error: /objects/0/mesh: mesh file not found: " +
                               (kExamples / "meshes" / "bunny.obj").string());
    j = test::base_scene();
    j["materials"]["mine"] = {{"shader", "../materials/mine.lobe"}};
    EXPECT_EQ(error_of(j), "scene.json: error: /materials/mine/shader: shader file not found: " +
                               (kExamples.parent_path() / "materials" / "mine.lobe").string());
    j = test::base_scene();
    j["lights"][0] = {{"type", "spot"},
                      {"position", {0, 1, 0}},
                      {"direction", {0, -1, 0}},
                      {"softness", 0.2},
                      {"inner_angle", 10}};
    EXPECT_EQ(error_of(j),
              "scene.json: error: /lights/0/inner_angle: give either softness or inner_angle, not both");
    j = test::base_scene();
    j["objects"][0]["subdivisions"] = 8;
    j["objects"][0]["rings"] = 8;
    EXPECT_EQ(error_of(j),
              "scene.json: error: /objects/0/subdivisions: give either subdivisions or segments/rings, "
              "not both");
}

// Found by fuzz_scene (tests/fuzz/corpus/fuzz_scene/): a file name too long for the file system made
// std::filesystem throw out of parse_scene (lobe render: "internal error") instead of an error at the key.
TEST(SceneErrors, AFileNameTooLongIsAnErrorAtItsKey) {
    const std::string longname(300, 'a');
    json j = test::base_scene();
    j["materials"]["mine"] = {{"shader", longname + "/m.lobe"}};
    EXPECT_EQ(error_of(j), "scene.json: error: /materials/mine/shader: shader file not found: " +
                               (kExamples / longname / "m.lobe").string() + " (File name too long)");
    j = test::base_scene();
    j["objects"][0]["mesh"] = longname + ".obj";
    EXPECT_EQ(error_of(j), "scene.json: error: /objects/0/mesh: mesh file not found: " +
                               (kExamples / (longname + ".obj")).string() + " (File name too long)");
}

TEST(SceneErrors, SyntaxErrorsGiveLineAndColumn) {
    // Line 3, column 14 is the '}' where a value was expected.
    EXPECT_EQ(
        error_of_text("{\n  \"image\": {\n    \"width\": }\n}"),
        "scene.json:3:14: error: syntax error while parsing value - unexpected '}'; expected '[', '{', or a "
        "literal");
    std::string e = error_of_text("{ \"camera\": { \"eye\": [0, 0, 5] }, \"objects\": [ ] ");
    EXPECT_EQ(e.rfind("scene.json:1:", 0), 0u) << e;
    EXPECT_NE(e.find("unexpected end of input"), std::string::npos) << e;
}

TEST(SceneErrors, LoadSceneNamesTheFile) {
    try {
        load_scene(kExamples / "no-such-scene.json");
        FAIL();
    } catch (const SceneError& e) {
        EXPECT_EQ(std::string(e.what()),
                  (kExamples / "no-such-scene.json").string() + ": error: cannot open scene file");
    }
}

} // namespace
} // namespace lobe
