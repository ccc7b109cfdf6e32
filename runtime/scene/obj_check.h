// What tinyobjloader lets through silently, checked on the OBJ text before it parses it: a vertex
// coordinate that is not a finite number ("nan", "inf", "1e400", "abc": tinyobjloader reads them as
// 0 or inf) and a face index outside the elements defined so far (an index of 10^20 wraps to a valid
// one). Each is a SceneError "FILE:LINE:COL: error: ...". Lines end with \n, \r\n or a lone \r.
//
// The text is checked in chunks cut at line starts, in parallel; the chunks are the same for any
// thread count, and the error reported is the first in the file, so nothing depends on the threads.
#pragma once
#include <cstddef>
#include <filesystem>
#include <string_view>
#include <vector>

namespace lobe {

// A piece of the text that starts at a line start and ends after a '\n' (or at the end of the text).
struct ObjChunk {
    std::string_view text;
    size_t first_line = 1;       // the number of its first line
    long long before[3] = {};    // v, vt and vn lines before it
    long long counts[3] = {};    // v, vt and vn lines in it
    long long faces = 0;         // 'f' lines in it
    bool plain_triangles = true; // see ObjSummary
};

struct ObjSummary {
    std::vector<ObjChunk> chunks;
    long long totals[3] = {}; // v, vt, vn lines in the file
    // Every line is empty, a comment, or a 'v', 'vt', 'vn', 'o', 'g', 's' or 'f' line, and every face
    // is a triangle whose corners are written i, i/j, i//k or i/j/k with nothing after them: the files
    // that obj_chunks.h reads in parallel, with the same result as tinyobjloader's LoadObj.
    bool plain_triangles = true;
};

inline constexpr size_t kObjChunkBytes = size_t(1) << 20;

// Throws the first error in the file; `threads` 0: all cores.
ObjSummary check_obj_text(std::string_view text, const std::filesystem::path& path, int threads = 0);

} // namespace lobe
