// Generic vs scene-specialized shaders (issue 5): the full phong_classic (ambient, a light loop over
// every kind of light, specular) drawn in a scene that uses about half of it — ks = 0 and one
// directional light — once with --no-specialize and once specialized. Same pixels; prints the
// median frame and shading times and the speedup.
#include <algorithm>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/render/scene_renderer.h"

using namespace lobe;

static double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

int main(int argc, char** argv) {
    int runs = 7, threads = 0;
    std::string only; // "specialized" or "generic": draw only those frames (for profiling)
    for (int i = 1; i + 1 < argc; i += 2) {
        std::string a = argv[i];
        if (a == "--runs") runs = std::atoi(argv[i + 1]);
        if (a == "--threads") threads = std::atoi(argv[i + 1]);
        if (a == "--only") only = argv[i + 1];
    }
    const std::string json = R"({ "image": { "width": 1920, "height": 1080 },
  "camera": { "eye": [0, 0.6, 3.2], "target": [0, 0, 0], "fov": 45 },
  "lights": [ { "type": "directional", "direction": [-1, -1, -1], "intensity": 2 } ],
  "materials": { "m": { "shader": "phong_classic", "params": { "ks": [0, 0, 0] } } },
  "objects": [ { "mesh": "sphere", "segments": 140, "rings": 70, "material": "m" },
               { "mesh": "plane", "size": 6, "material": "m", "transform": { "translate": [0, -1, 0] } } ] })";
    Scene scene = parse_scene(json, LOBE_SOURCE_DIR, "bench.json");
    std::ostringstream diag;
    RenderOptions spec, gen;
    spec.threads = gen.threads = threads;
    gen.specialize = false;
    // prepared once each, then frames drawn into reused framebuffers (as an interactive viewer would)
    SceneRenderer rs(scene, "bench.json", spec, diag), rg(scene, "bench.json", gen, diag);
    raster::Framebuffer fs, fg;
    RenderStats a = rs.render(fs); // warm-up
    rg.render(fg);
    bool same = fs.rgb == fg.rgb;
    std::vector<double> ts, tg, ss, sg, ms, mg;
    std::vector<raster::FrameStats> fsx, fsy;
    for (int r = 0; r < runs; ++r) {
        RenderStats x = only == "generic" ? a : rs.render(fs);
        RenderStats y = only == "specialized" ? a : rg.render(fg);
        ts.push_back(x.frame.total_ms), tg.push_back(y.frame.total_ms);
        ss.push_back(x.frame.shade_ms), sg.push_back(y.frame.shade_ms);
        fsx.push_back(x.frame), fsy.push_back(y.frame);
        ms.push_back(x.material_ms), mg.push_back(y.material_ms);
    }
    std::printf(
        "phong_classic, ks = 0, one directional light, 1920x1080, %llu samples, %d threads, %d runs\n",
        static_cast<unsigned long long>(a.frame.samples_shaded), a.frame.threads, runs);
    for (const auto& line : a.explain) std::printf("  %s\n", line.c_str());
    std::printf("pixels identical: %s\n", same ? "yes" : "NO");
    std::printf("frame, median: generic %.1f ms, specialized %.1f ms, speedup %.2fx\n", median(tg),
                median(ts), median(tg) / median(ts));
    std::printf("shading, median: generic %.1f ms, specialized %.1f ms, speedup %.2fx\n", median(sg),
                median(ss), median(sg) / median(ss));
    std::printf("material evaluation (of shading), median: generic %.1f ms, specialized %.1f ms, speedup "
                "%.2fx\n",
                median(mg), median(ms), median(mg) / median(ms));
    auto stages = [&](const char* what, const std::vector<raster::FrameStats>& v) {
        std::vector<double> su, ra, re;
        for (const auto& f : v)
            su.push_back(f.setup_ms), ra.push_back(f.raster_ms), re.push_back(f.resolve_ms);
        std::printf("  %s: geometry %.1f ms (wall), visibility %.1f ms, resolve %.1f ms (summed)\n", what,
                    median(su), median(ra), median(re));
    };
    std::printf("stages, median:\n");
    stages("generic", fsy);
    stages("specialized", fsx);
    return same ? 0 : 1;
}
