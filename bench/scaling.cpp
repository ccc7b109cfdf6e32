// How the CPU renderer's frame time scales (issue 13, item 6): with the samples shaded and the
// lights (a grid of image sizes x light counts), and with the triangles (a sphere tessellated ever
// finer). Each configuration is prepared once and drawn RUNS times (median); the tables are fitted by
// least squares, frame = a + b samples + c samples x lights and frame = a + b triangles, and the fit's
// R^2 and worst relative residual are printed, so a stage that stops scaling linearly shows.
//   bench_scaling [--runs N (5)] [--threads T (all)]
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/render/scene_renderer.h"

using namespace lobe;

namespace {

std::string scene_json(int width, int height, int lights, int segments) {
    std::ostringstream s;
    s << R"({ "image": { "width": )" << width << R"(, "height": )" << height << R"( },
  "camera": { "type": "perspective", "eye": [0, 0.6, 3.2], "target": [0, 0, 0], "fov": 45 },
  "lights": [ )";
    for (int l = 0; l < lights; ++l) {
        const double a = 6.283185307179586 * l / lights;
        s << (l ? ", " : "") << R"({ "type": "point", "position": [)" << 3 * std::cos(a) << ", 3, "
          << 3 * std::sin(a) << R"(], "intensity": 20 })";
    }
    s << R"( ],
  "materials": { "m": { "shader": "blinn_phong", "params": { "kd": [0.6, 0.6, 0.6], "ks": [0.3, 0.3, 0.3], "shininess": 64 } } },
  "objects": [ { "mesh": "sphere", "segments": )"
      << segments << R"(, "rings": )" << segments / 2 << R"(, "material": "m" },
               { "mesh": "plane", "size": 6, "material": "m", "transform": { "translate": [0, -1, 0] } } ] })";
    return s.str();
}

struct Point {
    double samples = 0, lights = 0, triangles = 0, ms = 0;
};

Point measure(int width, int height, int lights, int segments, int runs, int threads) {
    Scene scene = parse_scene(scene_json(width, height, lights, segments), LOBE_SOURCE_DIR, "scaling.json");
    RenderOptions opts;
    opts.threads = threads;
    std::ostringstream diag;
    SceneRenderer r(scene, "scaling.json", opts, diag);
    raster::Framebuffer fb;
    RenderStats first = r.render(fb); // warm-up: first-touch page faults, allocations
    std::vector<double> ms;
    for (int k = 0; k < runs; ++k) ms.push_back(r.render(fb).frame.total_ms);
    std::sort(ms.begin(), ms.end());
    return {double(first.frame.samples_shaded), double(lights), double(first.triangles), ms[ms.size() / 2]};
}

// Least squares y = X beta for up to 3 columns (normal equations; the columns are well scaled here).
template <size_t K>
std::array<double, K> fit(const std::vector<std::array<double, K>>& x, const std::vector<double>& y) {
    double a[K][K + 1] = {};
    for (size_t i = 0; i < x.size(); ++i)
        for (size_t r = 0; r < K; ++r) {
            for (size_t c = 0; c < K; ++c) a[r][c] += x[i][r] * x[i][c];
            a[r][K] += x[i][r] * y[i];
        }
    for (size_t p = 0; p < K; ++p) { // Gauss-Jordan with partial pivoting
        size_t best = p;
        for (size_t r = p + 1; r < K; ++r)
            if (std::fabs(a[r][p]) > std::fabs(a[best][p])) best = r;
        for (size_t c = 0; c <= K; ++c) std::swap(a[p][c], a[best][c]);
        for (size_t r = 0; r < K; ++r)
            if (r != p) {
                const double f = a[r][p] / a[p][p];
                for (size_t c = 0; c <= K; ++c) a[r][c] -= f * a[p][c];
            }
    }
    std::array<double, K> beta{};
    for (size_t r = 0; r < K; ++r) beta[r] = a[r][K] / a[r][r];
    return beta;
}

template <size_t K>
void report_fit(const std::vector<std::array<double, K>>& x, const std::vector<double>& y,
                const std::array<double, K>& b) {
    double mean = 0, ss_tot = 0, ss_res = 0, worst = 0;
    for (double v : y) mean += v / double(y.size());
    for (size_t i = 0; i < y.size(); ++i) {
        double p = 0;
        for (size_t k = 0; k < K; ++k) p += b[k] * x[i][k];
        ss_tot += (y[i] - mean) * (y[i] - mean);
        ss_res += (y[i] - p) * (y[i] - p);
        worst = std::max(worst, std::fabs(y[i] - p) / y[i]);
    }
    std::printf("  fit: R^2 = %.4f, worst residual %.1f %% of its frame\n", 1 - ss_res / ss_tot, 100 * worst);
}

} // namespace

int main(int argc, char** argv) {
    int runs = 5, threads = 0;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        if (a == "--runs") runs = std::max(1, std::atoi(argv[i + 1]));
        if (a == "--threads") threads = std::atoi(argv[i + 1]);
    }
    std::printf("scaling of the CPU renderer's frame (blinn_phong, point lights; median of %d frames each)\n",
                runs);
    std::printf("pixels x lights (sphere of 140 segments + plane, 19.3k triangles):\n");
    std::printf("  | image | lights | samples shaded | frame ms | ns / sample |\n  |---|---|---|---|---|\n");
    std::vector<std::array<double, 3>> x;
    std::vector<double> y;
    const int sizes[][2] = {{480, 270}, {960, 540}, {1920, 1080}};
    for (const auto& wh : sizes)
        for (int lights : {1, 2, 4, 8}) {
            const Point p = measure(wh[0], wh[1], lights, 140, runs, threads);
            std::printf("  | %dx%d | %d | %.0f | %.1f | %.1f |\n", wh[0], wh[1], lights, p.samples, p.ms,
                        1e6 * p.ms / p.samples);
            x.push_back({1.0, p.samples, p.samples * p.lights});
            y.push_back(p.ms);
        }
    const auto b = fit(x, y);
    std::printf("  frame = %.2f ms + %.1f ns x samples + %.1f ns x samples x lights\n", b[0], 1e6 * b[1],
                1e6 * b[2]);
    report_fit(x, y, b);

    std::printf("triangles (960x540, 1 light, sphere of S segments x S/2 rings + plane):\n");
    std::printf("  | segments | triangles | frame ms | ns / triangle |\n  |---|---|---|---|\n");
    std::vector<std::array<double, 2>> xt;
    std::vector<double> yt;
    for (int segments : {64, 128, 256, 512, 1024, 2048}) {
        const Point p = measure(960, 540, 1, segments, runs, threads);
        std::printf("  | %d | %.0f | %.1f | %.1f |\n", segments, p.triangles, p.ms, 1e6 * p.ms / p.triangles);
        xt.push_back({1.0, p.triangles});
        yt.push_back(p.ms);
    }
    const auto bt = fit(xt, yt);
    std::printf("  frame = %.2f ms + %.1f ns x triangles\n", bt[0], 1e6 * bt[1]);
    report_fit(xt, yt, bt);
    return 0;
}
