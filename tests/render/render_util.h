// Helpers for renderer tests: scenes from JSON text, pixel access.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "runtime/render/scene_renderer.h"

namespace lobe::test {

inline RenderResult render_json(const std::string& json, RenderOptions opts = {}) {
    Scene scene = parse_scene(json, LOBE_SOURCE_DIR, "test.json");
    std::ostringstream diag;
    RenderResult r = render_scene(scene, "test.json", opts, diag);
    EXPECT_EQ(diag.str(), "");
    return r;
}

// An orthographic view of the unit sphere at the origin, looking down -z, `size` pixels square,
// the view `height` world units tall, lit by one directional light of intensity pi coming from
// angle `gamma` (radians) around the y axis: L = (sin g, 0, cos g).
inline std::string lambert_sphere_scene(int size, double height, double gamma, int samples, int segments,
                                        const std::string& extra_lights = "",
                                        const std::string& kd = "[1, 1, 1]") {
    std::ostringstream s;
    s.precision(17);
    s << R"({ "image": { "width": )" << size << R"(, "height": )" << size << R"(, "samples": )" << samples
      << R"( },
  "camera": { "type": "orthographic", "eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0], "height": )"
      << height << R"( },
  "lights": [ )";
    if (extra_lights.empty())
        s << R"({ "type": "directional", "direction": [)" << -std::sin(gamma) << ", 0, " << -std::cos(gamma)
          << R"(], "intensity": 3.14159265358979 })";
    else
        s << extra_lights;
    s << R"( ],
  "materials": { "m": { "shader": "lambert", "params": { "kd": )"
      << kd << R"( } } },
  "objects": [ { "mesh": "sphere", "segments": )"
      << segments << R"(, "rings": )" << segments / 2 << R"(, "material": "m" } ] })";
    return s.str();
}

} // namespace lobe::test
