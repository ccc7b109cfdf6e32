// Wavefront OBJ loading through tinyobjloader.
#pragma once

#include "runtime/scene/mesh.h"

#include <filesystem>
#include <string_view>

namespace lobe {

// All shapes of the file merged into one mesh; polygons triangulated (tinyobjloader's fan/ear clipping);
// one vertex per distinct (position, uv, normal) index triple. Normals are used as given (normalized) only
// if every face corner has a non-zero one, otherwise all normals are generated (see generate_normals).
// Tangents are generated from uvs when every corner has a uv. Throws SceneError naming the file.
Mesh load_obj(const std::filesystem::path& path);
// The same for the file's text; `path` names it in messages (and tinyobjloader finds nothing through it).
Mesh parse_obj(std::string_view text, const std::filesystem::path& path);

} // namespace lobe
