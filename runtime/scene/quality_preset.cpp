#include "runtime/scene/quality_preset.h"

namespace lobe {

const std::vector<QualityPreset>& quality_presets() {
    static const std::vector<QualityPreset> kPresets = {
        {"draft", 16, EnvScheme::Lobe, 1, 0.5, MathPolicy::Fast,
         "16 lobe-sampled directions do not blotch (RMSE 0.012 on glossy_sky, a fifth of 64 cosine "
         "directions'); fast math and half the tessellation for speed"},
        {"default", kDefaultEnvSamples, kDefaultEnvScheme, 1, 1.0, MathPolicy::Exact,
         "lobe's defaults: the knee of the env_samples curve, where the error reaches the floor that "
         "one sample per pixel leaves"},
        {"final", 256, EnvScheme::Lobe, 16, 2.0, MathPolicy::Exact,
         "16 samples per pixel and twice the tessellation lower the geometric floor; 256 directions "
         "keep the environment integral below it"},
    };
    return kPresets;
}

std::optional<QualityPreset> quality_preset(std::string_view name) {
    for (const auto& p : quality_presets())
        if (p.name == name) return p;
    return std::nullopt;
}

std::vector<std::string> quality_preset_names() {
    std::vector<std::string> out;
    for (const auto& p : quality_presets()) out.emplace_back(p.name);
    return out;
}

void apply_quality_preset(Scene& scene, const QualityPreset& p) {
    scene.quality.env_samples = p.env_samples;
    scene.quality.env_scheme = p.env_scheme;
    scene.quality.tessellation = p.tessellation;
    scene.quality.math = p.math;
    scene.image.samples = p.spp;
}

} // namespace lobe
