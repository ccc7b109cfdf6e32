// specialize: compiles a material against the scene it is drawn in, so that only the effects the
// scene calls for are simulated (issue 5). Every rewrite keeps the pixels bit for bit:
//   - parameters bound by the scene become constants (unless left open: `interactive`);
//   - `ambient` and `environment` become the scene's constants;
//   - the light loop is unrolled for the scene's lights, each light's fields computed by the code
//     for its kind only (lang/light_model.h's sample_light, written as IR): attenuation, cones and
//     distances exist only for the lights that have them; with no lights the loop disappears.
// The fold/cse/dce fixed point that follows removes what became constant or unused.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "lang/ir/ir.h"
#include "lang/light_model.h"

namespace lobe {

struct SceneFacts {
    std::vector<std::optional<Constant>> params; // per module parameter: a value binds it
    bool lights_known = true;
    std::vector<LightDesc> lights;                // directional, point and spot lights, in scene order
    std::optional<Constant> ambient, environment; // vec3 constants
};

// Rewrites `m` (call-free: inline first). Appends one line per decision to `notes`.
void specialize(Module& m, const SceneFacts& facts, std::vector<std::string>* notes = nullptr);

// The shading globals the module still reads (names), for --explain and the renderer.
std::vector<std::string> globals_read(const Module& m);

} // namespace lobe
