#include "runtime/scene/obj_chunks.h"

#include <algorithm>
#include <istream>
#include <thread>
#include <tiny_obj_loader.h>

#include "runtime/raster/parallel.h"

namespace lobe {
namespace {

// Where one chunk's elements go in the file's arrays (the check counted them: ObjChunk), and how many
// it has written; a chunk whose counts come out otherwise than the check's is refused.
struct ChunkWriter {
    ObjData* out;
    const ObjChunk* chunk;
    size_t corner_start;
    size_t written[3] = {0, 0, 0}; // v, vt, vn
    size_t corners = 0;
    bool ok = true;
    float* element(int kind, int floats) {
        if (written[kind] >= size_t(chunk->counts[kind])) return ok = false, nullptr;
        auto& v = kind == 0 ? out->vertices : kind == 1 ? out->texcoords : out->normals;
        return &v[size_t(floats) * (size_t(chunk->before[kind]) + written[kind]++)];
    }
};

void add_vertex(void* user, float x, float y, float z, float) {
    if (float* p = static_cast<ChunkWriter*>(user)->element(0, 3)) p[0] = x, p[1] = y, p[2] = z;
}
void add_texcoord(void* user, float x, float y, float) {
    if (float* p = static_cast<ChunkWriter*>(user)->element(1, 2)) p[0] = x, p[1] = y;
}
void add_normal(void* user, float x, float y, float z) {
    if (float* p = static_cast<ChunkWriter*>(user)->element(2, 3)) p[0] = x, p[1] = y, p[2] = z;
}

// tinyobjloader's fixIndex on a raw index (LoadObj's: n + raw for a negative one, with n the elements
// defined so far); 0 is no index (vt, vn).
int fix_index(int raw, long long defined) {
    return raw > 0 ? raw - 1 : raw < 0 ? int(defined + raw) : -1;
}

void add_face(void* user, tinyobj::index_t* ix, int n) {
    ChunkWriter& w = *static_cast<ChunkWriter*>(user);
    if (n != 3 || w.corners + 3 > 3 * size_t(w.chunk->faces)) {
        w.ok = false;
        return;
    }
    long long defined[3];
    for (int k = 0; k < 3; ++k) defined[k] = w.chunk->before[k] + (long long)(w.written[k]);
    for (int k = 0; k < 3; ++k) {
        if (ix[k].vertex_index == 0)
            w.ok = false; // LoadObj refuses it; the check lets nothing like it through
        w.out->corners[w.corner_start + w.corners++] = {fix_index(ix[k].vertex_index, defined[0]),
                                                        fix_index(ix[k].texcoord_index, defined[1]),
                                                        fix_index(ix[k].normal_index, defined[2])};
    }
}

bool read_chunk(const ObjChunk& chunk, size_t corner_start, ObjData& out) {
    ChunkWriter w{&out, &chunk, corner_start};
    tinyobj::callback_t cb;
    cb.vertex_cb = add_vertex;
    cb.texcoord_cb = add_texcoord;
    cb.normal_cb = add_normal;
    cb.index_cb = add_face;
    TextStreamBuf buf(chunk.text);
    std::istream in(&buf);
    std::string warn, err;
    const bool read = tinyobj::LoadObjWithCallback(in, cb, &w, nullptr, &warn, &err);
    for (int k = 0; k < 3; ++k) w.ok = w.ok && w.written[k] == size_t(chunk.counts[k]);
    return read && w.ok && w.corners == 3 * size_t(chunk.faces);
}

} // namespace

std::optional<ObjData> read_plain_triangles(const ObjSummary& summary, int threads) {
    const int n = int(summary.chunks.size());
    const int workers = threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
    std::vector<size_t> corner_start(static_cast<size_t>(n) + 1, 0);
    for (int c = 0; c < n; ++c)
        corner_start[size_t(c) + 1] = corner_start[size_t(c)] + 3 * size_t(summary.chunks[size_t(c)].faces);
    // every element is written by its chunk (read_chunk checks the counts), so no zero-filling first
    ObjData out;
    out.vertices.resize(3 * size_t(summary.totals[0]));
    out.texcoords.resize(2 * size_t(summary.totals[1]));
    out.normals.resize(3 * size_t(summary.totals[2]));
    out.corners.resize(corner_start.back());
    std::vector<char> ok(static_cast<size_t>(n), 0);
    raster::detail::parallel_for(workers, n, [&](int c, int) {
        ok[size_t(c)] = read_chunk(summary.chunks[size_t(c)], corner_start[size_t(c)], out);
    });
    if (std::find(ok.begin(), ok.end(), 0) != ok.end()) return std::nullopt;
    return out;
}

} // namespace lobe
