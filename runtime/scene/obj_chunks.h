// The OBJ files whose every face is a plain triangle (ObjSummary::plain_triangles) read in parallel:
// each chunk of the checked text by tinyobjloader's own line parser (LoadObjWithCallback, the same
// number reader as LoadObj), the chunks' elements then put end to end in file order. Same data, element
// for element and bit for bit, as LoadObj's attrib_t and its shapes' indices laid end to end, which
// is what the loader falls back to for every other file.
#pragma once

#include "runtime/raster/big_buffer.h"
#include "runtime/scene/obj_check.h"

#include <optional>
#include <streambuf>
#include <string_view>
#include <vector>

namespace lobe {

struct ObjCorner {
    int v, vt, vn; // zero-based; -1: absent (vt, vn)
};

struct ObjData {
    std::vector<float> vertices, texcoords, normals; // 3, 2 and 3 floats per element
    std::vector<ObjCorner> corners;                  // 3 per triangle, in file order
};

// `threads` 0: all cores; the data does not depend on it. Empty where tinyobjloader's raw reader sees
// what the check did not (a face that is no triangle, an index 0): the caller then uses LoadObj.
std::optional<ObjData> read_plain_triangles(const ObjSummary& summary, int threads = 0);

// Text as a read-only stream buffer, without copying it (tinyobjloader reads std::istreams, and
// ObjReader::ParseFromString copies its std::string into a stringbuf: two copies of a large file).
struct TextStreamBuf : std::streambuf {
    explicit TextStreamBuf(std::string_view text) {
        char* p = const_cast<char*>(text.data()); // get area only: never written through
        setg(p, p, p + text.size());
    }
};

} // namespace lobe
