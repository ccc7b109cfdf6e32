// Wavefront OBJ loading through tinyobjloader.
#pragma once

#include "runtime/scene/mesh.h"

#include <filesystem>
#include <string_view>

namespace lobe {

// Which of tinyobjloader's readers parses the checked text: its LoadObj on the whole file, or, for the
// files of plain triangles (obj_check.h), its line reader on chunks of the file in parallel
// (obj_chunks.h). The mesh is the same either way (tests/runtime/obj_readers_test.cpp); `Library` is
// for those tests.
enum class ObjReader { Chunks, Library };

// All shapes of the file merged into one mesh; polygons triangulated (tinyobjloader's fan/ear clipping);
// one vertex per distinct (position, uv, normal) index triple. Normals are used as given (normalized) only
// if every face corner has a non-zero one, otherwise all normals are generated (see generate_normals).
// Tangents are generated from uvs when every corner has a uv. Throws SceneError naming the file.
// `threads` 0: all cores; the mesh does not depend on it.
Mesh load_obj(const std::filesystem::path& path, int threads = 0);
// The same for the file's text; `path` names it in messages (and tinyobjloader finds nothing through it).
Mesh parse_obj(std::string_view text, const std::filesystem::path& path, int threads = 0,
               ObjReader reader = ObjReader::Chunks);

} // namespace lobe
