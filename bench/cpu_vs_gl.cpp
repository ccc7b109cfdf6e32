// Per-frame time of the CPU renderer vs the emitted GLSL on llvmpipe (issue 4): the same scene
// (1920x1080, a ~20k-triangle sphere and a plane, 3 lights, blinn_phong), the same thread count,
// after warm-up. Context creation and the shader JIT (first draw) are reported separately.
// Usage: bench_cpu_vs_gl [--runs N] [--threads T]  (T also sets LP_NUM_THREADS for llvmpipe)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "runtime/render/gl_render.h"

using namespace lobe;

static double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

int main(int argc, char** argv) {
    int runs = 7, threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    for (int i = 1; i + 1 < argc; i += 2) {
        std::string a = argv[i];
        if (a == "--runs") runs = std::atoi(argv[i + 1]);
        if (a == "--threads") threads = std::atoi(argv[i + 1]);
    }
    setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1); // before the context exists
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
    const std::string json = R"({ "image": { "width": 1920, "height": 1080 },
  "camera": { "eye": [0, 0.6, 3.2], "target": [0, 0, 0], "fov": 45 },
  "lights": [ { "type": "point", "position": [3, 3, 3], "color": [1, 0.4, 0.4], "intensity": 20 },
              { "type": "point", "position": [-3, 2, 3], "color": [0.4, 1, 0.4], "intensity": 20 },
              { "type": "directional", "direction": [0, -1, -0.5], "color": [0.4, 0.4, 1], "intensity": 1 } ],
  "materials": { "m": { "shader": "blinn_phong", "params": { "kd": [0.6, 0.6, 0.6], "ks": [0.3, 0.3, 0.3], "shininess": 64 } } },
  "objects": [ { "mesh": "sphere", "segments": 140, "rings": 70, "material": "m" },
               { "mesh": "plane", "size": 6, "material": "m", "transform": { "translate": [0, -1, 0] } } ] })";
    Scene scene = parse_scene(json, LOBE_SOURCE_DIR, "bench.json");
    std::ostringstream diag;
    RenderOptions opts;
    opts.threads = threads;
    GlRenderResult gl = render_scene_gl(scene, "bench.json", opts, diag, runs); // first draw + `runs` redraws
    std::vector<double> cpu;
    SceneRenderer renderer(scene, "bench.json", opts, diag); // prepared once, like the GL program
    raster::Framebuffer fb;
    renderer.render(fb); // warm-up
    for (int r = 0; r < runs; ++r) cpu.push_back(renderer.render(fb).frame.total_ms);
    const std::vector<double>& gl_frames = gl.gl.redraw_ms;
    std::printf(
        "scene: 1920x1080, %zu triangles, 3 lights, blinn_phong; %d threads (LP_NUM_THREADS=%d); %d runs\n",
        gl.stats.triangles, threads, threads, runs);
    std::printf("llvmpipe: %s; context %.1f ms, compile+link %.1f ms, first draw (JIT) %.1f ms\n",
                gl.gl.renderer.c_str(), gl.gl.context_ms, gl.gl.compile_ms, gl.gl.first_draw_ms);
    std::printf("frame, median: CPU %.1f ms, llvmpipe %.1f ms, ratio CPU/GL %.2f\n", median(cpu),
                median(gl_frames), median(cpu) / median(gl_frames));
    return 0;
}
