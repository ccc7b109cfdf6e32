// A valid base scene for the scene tests, as JSON to modify.
#pragma once

#include <nlohmann/json.hpp>

namespace lobe::test {

inline nlohmann::json base_scene() {
    return nlohmann::json::parse(R"({
      "image": { "width": 64, "height": 48 },
      "camera": { "eye": [0, 0, 5] },
      "lights": [ { "type": "directional", "direction": [-1, -1, -1] } ],
      "materials": { "red": { "shader": "blinn_phong", "params": { "kd": [0.8, 0.1, 0.1] } } },
      "objects": [ { "mesh": "sphere", "material": "red" }, { "mesh": "cube", "material": "red" } ]
    })");
}

} // namespace lobe::test
