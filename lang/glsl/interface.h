// The fixed names of emitted shaders: what a host sets (uniforms, vertex attributes) and what the shaders
// pass between stages. docs/glsl.md, "The program interface", is the reference; the CPU renderer's
// conventions (runtime/render/, docs/rendering.md) are what these uniforms describe.
#pragma once

#include "lang/glsl/target.h"

#include <string>
#include <string_view>
#include <vector>

namespace lobe::glsl {

inline constexpr int kMaxLights = 16; // lights beyond u_light_count (at most this many) are ignored

// Vertex attributes (program form).
inline constexpr int kPositionLocation = 0;      // a_position: vec3, world space
inline constexpr int kNormalLocation = 1;        // a_normal: vec3, world space
inline constexpr int kUvLocation = 2;            // a_uv: vec2 (0 when the mesh has none)
inline constexpr int kTangentLocation = 3;       // a_tangent: vec4, xyz + handedness w; w = 0: no tangent
inline constexpr int kShadePositionLocation = 4; // a_shade_position: vec3, flat shading: the face's centroid
inline constexpr int kShadeNormalLocation = 5;   // a_shade_normal: vec3, flat shading: the face's unit normal

// Uniform block bindings (glsl450; the other targets use plain uniforms of the same names).
inline constexpr int kParamsBinding = 0;   // <material>_params: the material's parameters
inline constexpr int kLightingBinding = 1; // LobeLighting: ambient, environment, lights
inline constexpr int kViewBinding = 2;     // LobeView: camera (program form)

// Light kinds in u_light_kind, in the order of lang/light_model.h LightType.
inline constexpr int kLightDirectional = 0, kLightPoint = 1, kLightSpot = 2;

// Declarations of the lighting uniforms: u_ambient, u_environment, u_light_count and the u_light_* arrays.
std::string lighting_uniforms(Target);
// Declarations of the view uniforms: u_view_proj, u_eye, u_ortho, u_view_dir.
std::string view_uniforms(Target);

// Every name the interface declares (reserved in each shader's name table).
const std::vector<std::string_view>& interface_names();

} // namespace lobe::glsl
