// The CPU renderer: a scene whose materials are lobe scripts, drawn by the tile rasterizer with
// every visible sample shaded by the batched interpreter. docs/rendering.md describes the
// conventions (shading rates, two-sided shading, the globals each rate provides).
#pragma once
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/raster/raster.h"
#include "runtime/render/material_setup.h"
#include "runtime/scene/scene.h"

namespace lobe {

struct RenderOptions {
    std::optional<Shading> shading; // overrides the scene and every object
    std::optional<int> samples, width, height;
    int threads = 0; // 0: all cores
    // Override the scene's quality keys (Scene::quality) when set.
    std::optional<int> env_samples; // directions for an environment light
    std::optional<MathPolicy> math; // arithmetic policy of every material
    bool cull_back = false;
    bool specialize = true; // compile each material against the scene (--no-specialize)
    // --debug-nan: find each material's first bad sample and trace the op that made it bad
    bool debug_nan = false;
    bool nonfinite_aov = false;                        // fill RenderResult::nonfinite (--aov nonfinite)
    std::function<void(int done, int total)> progress; // tiles done (called from worker threads)
    // raster::RasterOptions::tile_pixels: when set, the frame's pixels go to it tile by tile and
    // RenderResult::image is sized but holds none
    std::function<void(const raster::TilePixels&)> tile_pixels;
};

// Per material: the image samples it shaded whose colour had a NaN, an Inf or a negative component
// (a sample may count in several). Never silent: the CLI warns when any is non-zero.
struct MaterialNumerics {
    std::string material; // the scene's key
    uint64_t shaded = 0, nan = 0, inf = 0, negative = 0;
    bool any() const { return nan > 0 || inf > 0 || negative > 0; }
};

struct RenderStats {
    raster::FrameStats frame;
    size_t triangles = 0;
    size_t vertices_shaded = 0; // Gouraud
    size_t faces_shaded = 0;    // flat
    double compile_ms = 0, mesh_ms = 0, total_ms = 0;
    // Of frame.shade_ms: the per-pixel material evaluation (globals the program reads, the program),
    // summed over threads; the rest of shade_ms is barycentrics and varying interpolation.
    double material_ms = 0;
    std::vector<std::string> materials;     // "key (shader): ops before -> after"
    std::vector<std::string> explain;       // per material: what was simulated and what was not
    std::vector<MaterialNumerics> numerics; // per material, in key order
    std::vector<std::string> debug_nan;     // RenderOptions::debug_nan: a report per bad material
};

struct RenderResult {
    raster::Framebuffer image;
    RenderStats stats;
    // RenderOptions::nonfinite_aov: per pixel, red 1 where a sample was NaN or Inf, blue 1 where one
    // was negative (else 0)
    raster::Framebuffer nonfinite;
};

// A custom shading function can replace the interpreter for a material (the C++ baseline of the
// benchmark uses this). It receives the filled globals for `count` lanes and writes rgb.
struct ShadingGlobals {
    int count = 0;
    const float* P[3] = {};
    const float* N[3] = {};
    const float* V[3] = {};
};
using NativeShader = std::function<void(const ShadingGlobals&, float* const rgb[3])>;

// A scene prepared once (materials compiled and specialized, meshes built, Gouraud/flat colours shaded,
// interpreter frames allocated) and then drawn any number of times; every frame after the first reuses
// the rasterizer's working memory and, when the caller passes the same framebuffer, the image's. The
// scene need not outlive the constructor; `native` and `opts.progress` are copied (whatever they
// capture must live while render() runs).
// Throws SceneError for bad scenes (messages start with `scene_name`).
class SceneRenderer {
  public:
    SceneRenderer(const Scene& scene, const std::string& scene_name, const RenderOptions& opts,
                  std::ostream& diag, const NativeShader* native = nullptr);
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    // Draws one frame into `out` (resized if its size differs). The stats are the preparation's
    // (compile_ms, mesh_ms, counts, explain) plus this frame's (frame, total_ms = this frame).
    // `nonfinite` (RenderOptions::nonfinite_aov) receives the mask of RenderResult::nonfinite.
    RenderStats render(raster::Framebuffer& out, raster::Framebuffer* nonfinite = nullptr);

  private:
    struct State;
    std::unique_ptr<State> s_;
};

// Prepares and draws the scene once. total_ms covers both. Throws SceneError for bad scenes.
RenderResult render_scene(const Scene& scene, const std::string& scene_name, const RenderOptions& opts,
                          std::ostream& diag, const NativeShader* native = nullptr);

} // namespace lobe
