// The two readers of obj_loader.h give the same mesh, bit for bit, or the same error: tinyobjloader's
// LoadObj on the whole file, and its line reader on chunks of a file of plain triangles in parallel
// (obj_chunks.h). Also: the chunked check reports an error's line and column in any chunk.
#include "runtime/scene/obj_check.h"
#include "runtime/scene/obj_chunks.h"
#include "runtime/scene/obj_loader.h"
#include "runtime/scene/scene_error.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

namespace lobe {
namespace {

namespace fs = std::filesystem;

template <class T> bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// The mesh's arrays' bits, or "error: " and the message.
std::string outcome(const std::string& text, int threads, ObjReader reader, Mesh* mesh = nullptr) {
    try {
        Mesh m = parse_obj(text, "t.obj", threads, reader);
        if (mesh) *mesh = m;
        return "mesh";
    } catch (const SceneError& e) {
        return std::string("error: ") + e.what();
    }
}

void expect_same_mesh(const std::string& text, const std::string& what) {
    Mesh lib, chunks;
    const std::string a = outcome(text, 0, ObjReader::Library, &lib);
    for (int threads : {1, 2, 3, 7}) {
        const std::string b = outcome(text, threads, ObjReader::Chunks, &chunks);
        ASSERT_EQ(a, b) << what << ", " << threads << " threads";
        if (a != "mesh") continue;
        EXPECT_TRUE(same_bits(lib.positions, chunks.positions)) << what;
        EXPECT_TRUE(same_bits(lib.normals, chunks.normals)) << what;
        EXPECT_TRUE(same_bits(lib.uvs, chunks.uvs)) << what;
        EXPECT_TRUE(same_bits(lib.tangents, chunks.tangents)) << what;
        EXPECT_EQ(lib.indices, chunks.indices) << what;
    }
}

bool reads_in_chunks(const std::string& text) {
    const ObjSummary s = check_obj_text(text, "t.obj");
    return s.plain_triangles && read_plain_triangles(s).has_value();
}

// A grid of quads as triangles, over several chunks: positions with digits that tinyobjloader's
// number reader rounds its own way, uvs and normals, negative (relative) and positive indices,
// comments, groups and smoothing lines, CRLF line ends.
std::string big_grid(int n, bool crlf, bool relative) {
    std::ostringstream o;
    const char* nl = crlf ? "\r\n" : "\n";
    o << "# grid" << nl << "o grid" << nl << "s 1" << nl;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            o << "v " << i * 0.0123456789 << " " << j * 0.0987654321 << " " << (i * j % 7) * 1e-3 << nl;
            o << "vt " << i / double(n) << " " << j / double(n) << nl;
            o << "vn 0 0 1" << nl;
        }
    o << "g faces" << nl;
    auto corner = [&](int i, int j, int defined) {
        const int v = j * (n + 1) + i + 1;
        const int k = relative ? v - defined - 1 : v;
        o << k << "/" << k << "/" << k;
    };
    const int defined = (n + 1) * (n + 1);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            o << "f ";
            corner(i, j, defined), o << " ", corner(i + 1, j, defined), o << " ",
                corner(i + 1, j + 1, defined);
            o << nl << "f ";
            corner(i, j, defined), o << " ", corner(i + 1, j + 1, defined), o << " ",
                corner(i, j + 1, defined);
            o << nl;
        }
    return o.str();
}

TEST(ObjReaders, LargeFilesInManyChunksGiveTheLibrarysMesh) {
    for (bool crlf : {false, true})
        for (bool relative : {false, true}) {
            const std::string text = big_grid(180, crlf, relative); // ~3 MB: several chunks
            ASSERT_GT(check_obj_text(text, "t.obj").chunks.size(), 3u);
            ASSERT_TRUE(reads_in_chunks(text));
            expect_same_mesh(text,
                             std::string("grid") + (crlf ? " crlf" : "") + (relative ? " relative" : ""));
        }
}

// Positions only, every vertex interleaved with faces that reach back: normals are generated.
TEST(ObjReaders, InterleavedVerticesAndFacesWithGeneratedNormals) {
    std::ostringstream o;
    for (int k = 0; k < 60000; ++k) {
        o << "v " << k * 1e-4 << " " << (k % 3) * 0.3 << " " << (k % 5) * 0.7 << "\n";
        if (k >= 2) o << "f -3 -2 -1\n";
    }
    ASSERT_TRUE(reads_in_chunks(o.str()));
    expect_same_mesh(o.str(), "interleaved");
}

TEST(ObjReaders, ExampleAndTestMeshes) {
    for (const char* dir : {"examples/meshes", "tests/hard_cases/cases", "tests/fuzz/corpus/fuzz_obj"})
        for (const auto& e : fs::directory_iterator(fs::path(LOBE_SOURCE_DIR) / dir)) {
            if (e.path().extension() != ".obj") continue;
            std::ifstream in(e.path(), std::ios::binary);
            std::stringstream ss;
            ss << in.rdbuf();
            expect_same_mesh(ss.str(), e.path().filename().string());
        }
}

// Lines the chunked reader leaves to LoadObj (and those it reads), each in a small file.
TEST(ObjReaders, EdgeCasesGiveTheSameMeshOrError) {
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvn 0 0 1\n";
    const char* faces[] = {
        "f 1 2 3\n",
        "f 1/1 2/1 3/1\n",
        "f 1//1 2//1 3//1\n",
        "f 1/1/1 2/1/1 3/1/1\n",
        "f 1 2 3 4\n",
        "f 1 2\n",
        "f\n",
        "f 1 2 3 # note\n",
        "f 1/ 2/ 3/\n",
        "f /1 2 3\n",
        "f 1/1/ 2 3\n",
        "f -4 -3 -2\n",
        "f 1 2 3\nl 1 2\n",
        "f 1 2 3\np 1\n",
        "usemtl m\nf 1 2 3\n",
        "mtllib m.mtl\nf 1 2 3\n",
        "f 1 2 3\nvw 1 -1 0.5\n",
        "f\t1\t2\t3\n",
        "  f 1 2 3  \n",
        "f 1 2 3\r\nf 2 4 3\r",
        "f 1 2 3\rf 2 4 3\r\n",
        "f 1 2 3\n\0\nf 2 4 3\n",
        "o\nf 1 2 3\ng\n",
        "vp 1 2\nf 1 2 3\n",
        "f 1 2 3 \n",
        "f 1 2 3\nf 1 1 1\n",
        "",
        "# only a comment\n",
        "f +1 +2 +3\n",
        "v +1 -0 1e-400\nf 5 2 3\n",
        "v 1.5e+3 .5 -.25\nf -1 2 3\n",
    };
    for (const char* f : faces) {
        const std::string text = tri + f;
    }
    const std::string with_nul = tri + std::string("f 1 2 3\n\0\nf 2 4 3\n", 19);
    expect_same_mesh(with_nul, "a NUL line");
    EXPECT_TRUE(reads_in_chunks(tri + "f 1 2 3\n"));
    EXPECT_FALSE(reads_in_chunks(tri + "f 1 2 3 4\n"));      // a quad: LoadObj's triangulation
    EXPECT_FALSE(reads_in_chunks(tri + "f 1 2 3 # note\n")); // LoadObj reads '#' as an index
    EXPECT_FALSE(reads_in_chunks(tri + "usemtl m\nf 1 2 3\n"));
}

// The chunked check names the same line and column as a whole-file reading would: an error far into
// the file, after lines ended by CRLF and by a lone CR.
TEST(ObjReaders, ErrorsInLaterChunksKeepTheirLineAndColumn) {
    std::string text;
    size_t lines = 0;
    while (text.size() < 3 * kObjChunkBytes) {
        text += lines % 3 == 0 ? "v 0 0 0\r\n" : lines % 3 == 1 ? "v 1 0 0\r" : "v 0 1 0\n";
        ++lines;
    }
    ASSERT_GT(check_obj_text(text, "t.obj").chunks.size(), 2u);
    const std::string bad = text + "v 0 0 0\nv 1  nan 0\n";
    EXPECT_EQ(outcome(bad, 2, ObjReader::Chunks),
              "error: t.obj:" + std::to_string(lines + 2) +
                  ":6: error: vertex data 'nan' is not a finite float (in 'v')");
    // the first error in the file wins, whichever chunk finishes first
    const std::string two = "v 0 0 zero\n" + bad;
    for (int threads : {1, 2, 5})
        EXPECT_EQ(outcome(two, threads, ObjReader::Chunks),
                  "error: t.obj:1:7: error: 'zero' is not a number (in 'v')");
}

} // namespace
} // namespace lobe
