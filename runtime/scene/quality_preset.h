// `--quality draft|default|final`: named points of the accuracy/time front, each a setting of every
// quality knob but the shading rate (a look as much as an accuracy choice, left to the scene).
// docs/accuracy.md gives the measurements each point was chosen from.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/scene/scene.h"

namespace lobe {

struct QualityPreset {
    std::string_view name;
    int env_samples;
    EnvScheme env_scheme;
    int spp;
    double tessellation;
    MathPolicy math;
    std::string_view why;
};

const std::vector<QualityPreset>& quality_presets();
std::optional<QualityPreset> quality_preset(std::string_view name);
std::vector<std::string> quality_preset_names();

// The scene with every knob of the preset set (its quality keys and image.samples).
void apply_quality_preset(Scene& scene, const QualityPreset& p);

} // namespace lobe
