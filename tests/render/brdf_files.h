// The .brdf files of the repository (tests/brdf, examples/brdf) and a scene that shows one: for the
// CPU test (tests/render) and the CPU-vs-GL one (tests/render_gl).
#pragma once
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace lobe {

inline std::vector<std::filesystem::path> repository_brdf_files() {
    std::vector<std::filesystem::path> out;
    for (const char* sub : {"tests/brdf", "examples/brdf"})
        for (const auto& e :
             std::filesystem::directory_iterator(std::filesystem::path(LOBE_SOURCE_DIR) / sub))
            if (e.path().extension() == ".brdf") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

// A sphere under a point and a directional light, its tangent frame from the mesh's UVs.
inline std::string brdf_test_scene(const std::string& shader) {
    return R"({ "image": { "width": 96, "height": 72, "samples": 4, "background": [0.1, 0.1, 0.1] },
  "camera": { "eye": [0, 0.5, 3.5], "target": [0, 0, 0], "fov": 40 },
  "lights": [ { "type": "directional", "direction": [-1, -0.5, -1], "intensity": 2 },
              { "type": "point", "position": [2, 2, 2], "color": [1, 0.8, 0.6], "intensity": 15 } ],
  "materials": { "m": { "shader": ")" +
           shader + R"(" } },
  "objects": [ { "mesh": "sphere", "segments": 48, "rings": 24, "material": "m" } ] })";
}

} // namespace lobe
