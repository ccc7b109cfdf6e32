// OBJ loading (tinyobjloader) with and without normals; the shipped example meshes.
#include "mesh_test_util.h"

#include "runtime/scene/obj_loader.h"
#include "runtime/scene/scene_error.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>

namespace lobe {
namespace {

namespace fs = std::filesystem;
const fs::path kMeshes = fs::path(LOBE_SOURCE_DIR) / "examples" / "meshes";

fs::path write_temp(const std::string& name, const std::string& text) {
    fs::path dir = fs::temp_directory_path() / ("lobe_obj_test_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / name) << text;
    return dir / name;
}

TEST(Obj, TetrahedronWithoutNormals) {
    Mesh m = load_obj(kMeshes / "tetrahedron.obj");
    EXPECT_EQ(m.vertex_count(), 4u);
    EXPECT_EQ(m.triangle_count(), 4u);
    EXPECT_TRUE(m.uvs.empty());
    EXPECT_TRUE(m.tangents.empty());
    // Regular and centred: by symmetry the angle-weighted normal points straight away from the centre.
    for (size_t i = 0; i < 4; ++i)
        EXPECT_LT(glm::length(m.normals[i] - glm::normalize(m.positions[i])), 1e-6f);
    EXPECT_EQ(test::open_edges(m), 0);
    EXPECT_GT(test::signed_volume(m), 0.0);
}

TEST(Obj, CubeWithNormalsAndUvs) {
    Mesh m = load_obj(kMeshes / "cube.obj");
    EXPECT_EQ(m.vertex_count(), 24u);   // 8 positions x 3 faces each: distinct (v, vt, vn) triples
    EXPECT_EQ(m.triangle_count(), 12u); // quads triangulated
    EXPECT_EQ(m.uvs.size(), 24u);
    ASSERT_EQ(m.tangents.size(), 24u);
    for (size_t i = 0; i < 24; ++i) {
        // The file's normals are axis-aligned; each is the face's outward direction.
        const glm::vec3& n = m.normals[i];
        EXPECT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f);
        EXPECT_EQ(glm::dot(n, m.positions[i]), 0.5f);
        EXPECT_EQ(glm::dot(n, glm::vec3(m.tangents[i])), 0.0f);
    }
    EXPECT_EQ(test::misoriented_triangles(m), 0);
    EXPECT_EQ(test::open_edges(m), 0);
    EXPECT_NEAR(test::signed_volume(m), 1.0, 1e-6);
}

// The vertices are the distinct (v, vt, vn) triples in the order the faces first use them, and a
// triple used again is the same vertex: position 1 is used with three uvs, twice each, interleaved.
TEST(Obj, VerticesAreTheDistinctTriplesInOrderOfFirstUse) {
    const fs::path p = write_temp("triples.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                                 "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
                                                 "f 1/1/1 2/2/1 3/3/1\n"  // 1/1 2/2 3/3
                                                 "f 1/2/1 2/2/1 4/3/1\n"  // 1/2 is new; 2/2 again
                                                 "f 1/3/1 1/1/1 2/2/1\n"  // 1/3 new; 1/1 and 2/2 again
                                                 "f 3/3/1 1/2/1 4/3/1\n"); // all seen before
    Mesh m = load_obj(p);
    ASSERT_EQ(m.vertex_count(), 6u);
    const std::vector<uint32_t> want = {0, 1, 2, 3, 1, 4, 5, 0, 1, 2, 3, 4};
    EXPECT_EQ(m.indices, want);
    const glm::vec3 pos[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 0, 0}};
    const glm::vec2 uv[] = {{0, 0}, {1, 0}, {0, 1}, {1, 0}, {0, 1}, {0, 1}};
    ASSERT_EQ(m.uvs.size(), 6u);
    for (size_t i = 0; i < 6; ++i) {
        EXPECT_EQ(m.positions[i], pos[i]) << i;
        EXPECT_EQ(m.uvs[i], uv[i]) << i;
    }
}

TEST(Obj, BlobIsClosedAndSmooth) {
    Mesh m = load_obj(kMeshes / "blob.obj");
    EXPECT_EQ(m.vertex_count(), 162u);
    EXPECT_EQ(m.triangle_count(), 320u);
    EXPECT_EQ(test::open_edges(m), 0);
    EXPECT_GT(test::signed_volume(m), 0.0);
    EXPECT_EQ(test::non_unit_normals(m), 0);
    EXPECT_EQ(test::misoriented_triangles(m), 0);
}

TEST(Obj, MixedNormalsAreRegeneratedAndDegenerateFacesAreHarmless) {
    // One face has normals, one has none, one is degenerate (two equal corners): all normals are
    // generated, none is NaN.
    fs::path p = write_temp("mixed.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 -1\n"
                                         "f 1//1 2//1 3//1\nf 2 4 3\nf 1 1 4\n");
    Mesh m = load_obj(p);
    EXPECT_EQ(test::non_unit_normals(m), 0);
    for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1)); // from the winding, not the file
}

TEST(Obj, MergesShapes) {
    fs::path p = write_temp(
        "two.obj", "o a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\no b\nv 0 0 1\nv 1 0 1\nv 0 1 1\nf 4 5 6\n");
    Mesh m = load_obj(p);
    EXPECT_EQ(m.triangle_count(), 2u);
    EXPECT_EQ(m.vertex_count(), 6u);
}

TEST(Obj, Errors) {
    try {
        load_obj(kMeshes / "missing.obj");
        FAIL() << "no error";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find((kMeshes / "missing.obj").string() + ": error: "),
                  std::string::npos)
            << e.what();
    }
    fs::path p = write_temp("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 9\n");
    EXPECT_THROW(load_obj(p), SceneError);
    p = write_temp("empty.obj", "v 0 0 0\n");
    EXPECT_THROW(load_obj(p), SceneError);
}

// What tinyobjloader reads silently (nan and inf as numbers, 1e400 as inf, an index of 10^20 wrapped
// to a valid one) is an error with the line and column, whatever the line endings.
std::string obj_error(const std::string& text) {
    fs::path p = write_temp("check.obj", text);
    try {
        load_obj(p);
    } catch (const SceneError& e) {
        const std::string what = e.what();
        return what.substr(what.find("check.obj:") + 10); // LINE:COL: error: ...
    }
    return "no error";
}

TEST(Obj, NonFiniteCoordinatesAndWildIndicesAreErrorsWithTheirLine) {
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    EXPECT_EQ(obj_error(tri + "f 1 2 3\n"), "no error");
    EXPECT_EQ(obj_error("v 0 nan 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
              "1:5: error: vertex data 'nan' is not a finite float (in 'v')");
    EXPECT_EQ(obj_error(tri + "vn 0 0 inf\nf 1//1 2//1 3//1\n"),
              "4:8: error: vertex data 'inf' is not a finite float (in 'vn')");
    EXPECT_EQ(obj_error("v 0 0 0\nv 1e400 0 0\nv 0 1 0\nf 1 2 3\n"),
              "2:3: error: vertex data '1e400' is not a finite float (in 'v')");
    EXPECT_EQ(obj_error("v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n"), // finite in double, not in float
              "2:3: error: vertex data '1e39' is not a finite float (in 'v')");
    EXPECT_EQ(obj_error("v 0 0 zero\n"), "1:7: error: 'zero' is not a number (in 'v')");
    EXPECT_EQ(obj_error(tri + "f 1 2 100000000000000000000\n"),
              "4:7: error: '100000000000000000000' is not an index");
    EXPECT_EQ(obj_error(tri + "f 1 2 4\n"),
              "4:7: error: vertex index 4 is outside 1..3 (the file defines 3 vertices)");
    EXPECT_EQ(obj_error(tri + "f -1 -2 -4\n"),
              "4:9: error: vertex index -4 reaches back past the 3 vertices defined so far");
    EXPECT_EQ(
        obj_error(tri + "vt 0 0\nf 1/2 2/1 3/1\n"),
        "5:3: error: texture coordinate index 2 is outside 1..1 (the file defines 1 texture coordinates)");
    // CR-only and CRLF line endings count lines as LF does
    EXPECT_EQ(obj_error("v 0 0 0\rv nan 0 0\rv 0 1 0\rf 1 2 3\r"),
              "2:3: error: vertex data 'nan' is not a finite float (in 'v')");
    EXPECT_EQ(obj_error("v 0 0 0\r\nv 0 0 0\r\nv 0 inf 0\r\n"),
              "3:5: error: vertex data 'inf' is not a finite float (in 'v')");
    // comments are skipped
    EXPECT_EQ(obj_error(tri + "# nan inf 1e400\nf 1 2 3\n"), "no error");
    EXPECT_EQ(obj_error("v 0 0 0 # nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "no error");
}

// Found by fuzz_obj (tests/fuzz/corpus/fuzz_obj/): tinyobjloader reads the coordinates whatever they
// are, so a '#' among them is no comment to it but a 0, and the numbers after it shift into place
// ("v # 1 1e39" gave the position (0, 1, inf)); a missing coordinate reads as 0 as well.
TEST(Obj, ACommentOrAGapAmongTheCoordinatesIsAnError) {
    const std::string tri = "v 0 0 0\nv 1 0 0\n";
    EXPECT_EQ(obj_error(tri + "v # 1 1e39\nf 1 2 3\n"),
              "3:3: error: a comment where 'v' needs coordinate 1 of 3");
    EXPECT_EQ(obj_error(tri + "v 0 1 #\nf 1 2 3\n"),
              "3:7: error: a comment where 'v' needs coordinate 3 of 3");
    EXPECT_EQ(obj_error(tri + "v 0 1\nf 1 2 3\n"), "3:6: error: 'v' has 2 coordinates, needs 3");
    EXPECT_EQ(obj_error(tri + "v 0 1 0\nvn 0 1\nf 1//1 2//1 3//1\n"),
              "4:7: error: 'vn' has 2 coordinates, needs 3");
    EXPECT_EQ(obj_error(tri + "v 0 1 0\nvt 0.5\nf 1/1 2/1 3/1\n"), "no error"); // vt's v is optional
    EXPECT_EQ(obj_error(tri + "v 0x10 1 0\nf 1 2 3\n"), "3:3: error: '0x10' is not a number (in 'v')");
}

} // namespace
} // namespace lobe
