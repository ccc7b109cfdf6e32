// The same scene, drawn by the same rasterizer, shaded by the batched interpreter running the
// stdlib's blinn_phong and by that material written by hand in C++ twice (the baselines): once as
// the natural scalar loop over the points, once batch-wise (structure-of-arrays loops over the same
// batches the interpreter gets, which g++ vectorizes where it can: issue 13, item 5). Prints the
// median frame times and the ratios interpreted / C++. Usage:
//   bench_interp_vs_cpp [--runs N] [--threads T] [--width W --height H] [--segments S]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "lang/ir/semantics.h"
#include "runtime/render/scene_renderer.h"

using namespace lobe;

namespace {

std::string scene_json(int width, int height, int segments) {
    std::ostringstream s;
    s << R"({ "image": { "width": )" << width << R"(, "height": )" << height << R"( },
  "camera": { "type": "perspective", "eye": [0, 0.6, 3.2], "target": [0, 0, 0], "fov": 45 },
  "lights": [ { "type": "point", "position": [3, 3, 3], "color": [1, 0.4, 0.4], "intensity": 20 },
              { "type": "point", "position": [-3, 2, 3], "color": [0.4, 1, 0.4], "intensity": 20 },
              { "type": "point", "position": [0, 4, -2], "color": [0.4, 0.4, 1], "intensity": 20 } ],
  "materials": { "m": { "shader": "blinn_phong", "params": { "kd": [0.6, 0.6, 0.6], "ks": [0.3, 0.3, 0.3], "shininess": 64 } } },
  "objects": [ { "mesh": "sphere", "segments": )"
      << segments << R"(, "rings": )" << segments / 2 << R"(, "material": "m" },
               { "mesh": "plane", "size": 6, "material": "m", "transform": { "translate": [0, -1, 0] } } ] })";
    return s.str();
}

// blinn_phong by hand: kd/pi + ks (n+8)/(8 pi) max(N.H, 0)^n, summed over the lights with max(N.L, 0).
// It uses the same light definition and the same semantics functions, so the pixels agree.
void blinn_phong_cpp(const Scene& scene, const ShadingGlobals& g, float* const rgb[3]) {
    const glm::vec3 kd(0.6f), ks(0.3f);
    const float n = 64.0f, pi = 3.14159265f;
    const float norm = (n + 8.0f) / (8.0f * pi);
    static thread_local std::vector<LightDesc> lights;
    if (lights.empty())
        for (const Light& l : scene.lights) lights.push_back(l.desc());
    for (int i = 0; i < g.count; ++i) {
        float N[3] = {g.N[0][i], g.N[1][i], g.N[2][i]}, V[3] = {g.V[0][i], g.V[1][i], g.V[2][i]};
        float c[3] = {0, 0, 0};
        for (const LightDesc& l : lights) {
            LightSample s = sample_light(l, g.P[0][i], g.P[1][i], g.P[2][i]);
            float L[3] = {s.L.x, s.L.y, s.L.z}, h[3] = {L[0] + V[0], L[1] + V[1], L[2] + V[2]}, H[3];
            sem::normalize(h, H, 3);
            float lobe = norm * sem::pow(sem::max(sem::dot(N, H, 3), 0.0f), n);
            float ndl = sem::max(sem::dot(N, L, 3), 0.0f);
            for (int k = 0; k < 3; ++k) c[k] += s.color[k] * (kd[k] / pi + ks[k] * lobe) * ndl;
        }
        for (int k = 0; k < 3; ++k) rgb[k][i] = c[k];
    }
}

// The same material and arithmetic, batch-wise: the lights sampled for the whole batch
// (sample_light_batch, as the interpreter's light loop does), then one loop per step over the
// batch's lanes. Every loop but the pow one is free of calls, so g++ -O2/-O3 vectorizes them; pow
// is glibc's, as in the scalar version and the interpreter. Same operations in the same order per
// point as blinn_phong_cpp, so the two C++ versions give the same bits.
void blinn_phong_cpp_batched(const std::vector<LightDesc>& lights, const ShadingGlobals& g,
                             float* const rgb[3]) {
    const float kd = 0.6f, ks = 0.3f, n = 64.0f, pi = 3.14159265f;
    const float norm = (n + 8.0f) / (8.0f * pi), diffuse = kd / pi;
    const int count = g.count;
    static thread_local std::vector<float> buf;
    buf.resize(size_t(count) * 8);
    float* L[3] = {buf.data(), buf.data() + count, buf.data() + 2 * count};
    float* C[3] = {buf.data() + 3 * count, buf.data() + 4 * count, buf.data() + 5 * count};
    float* nh = buf.data() + 6 * count; // max(N.H, 0), then the lobe
    float* ndl = buf.data() + 7 * count;
    for (int k = 0; k < 3; ++k) std::fill(rgb[k], rgb[k] + count, 0.0f);
    const float *Nx = g.N[0], *Ny = g.N[1], *Nz = g.N[2], *Vx = g.V[0], *Vy = g.V[1], *Vz = g.V[2];
    for (const LightDesc& l : lights) {
        sample_light_batch(l, count, g.P[0], g.P[1], g.P[2], L, C, static_cast<float*>(nullptr));
        for (int i = 0; i < count; ++i) {
            const float N[3] = {Nx[i], Ny[i], Nz[i]}, Li[3] = {L[0][i], L[1][i], L[2][i]};
            const float h[3] = {Li[0] + Vx[i], Li[1] + Vy[i], Li[2] + Vz[i]};
            float H[3];
            sem::normalize(h, H, 3);
            nh[i] = sem::max(sem::dot(N, H, 3), 0.0f);
            ndl[i] = sem::max(sem::dot(N, Li, 3), 0.0f);
        }
        for (int i = 0; i < count; ++i) nh[i] = norm * sem::pow(nh[i], n);
        for (int k = 0; k < 3; ++k)
            for (int i = 0; i < count; ++i) rgb[k][i] += C[k][i] * (diffuse + ks * nh[i]) * ndl[i];
    }
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
    int runs = 7, threads = 0, width = 1920, height = 1080, segments = 140;
    for (int i = 1; i + 1 < argc; i += 2) {
        std::string a = argv[i];
        int v = std::atoi(argv[i + 1]);
        if (a == "--runs")
            runs = v;
        else if (a == "--threads")
            threads = v;
        else if (a == "--width")
            width = v;
        else if (a == "--height")
            height = v;
        else if (a == "--segments")
            segments = v;
    }
    Scene scene = parse_scene(scene_json(width, height, segments), LOBE_SOURCE_DIR, "bench.json");
    RenderOptions opts;
    opts.threads = threads;
    std::ostringstream diag;
    NativeShader native = [&](const ShadingGlobals& g, float* const rgb[3]) {
        blinn_phong_cpp(scene, g, rgb);
    };
    std::vector<LightDesc> light_descs;
    for (const Light& l : scene.lights) light_descs.push_back(l.desc());
    NativeShader batched = [&](const ShadingGlobals& g, float* const rgb[3]) {
        blinn_phong_cpp_batched(light_descs, g, rgb);
    };

    // warm-up (page faults, first allocations), then interleaved runs
    // each prepared once, then frames drawn into reused framebuffers
    SceneRenderer ri(scene, "bench.json", opts, diag), rc(scene, "bench.json", opts, diag, &native),
        rb(scene, "bench.json", opts, diag, &batched);
    raster::Framebuffer fi, fc, fb;
    RenderStats a = ri.render(fi);
    rc.render(fc);
    rb.render(fb);
    double max_diff = 0, max_diff_batched = 0;
    for (size_t k = 0; k < fi.rgb.size(); ++k) {
        max_diff = std::max<double>(max_diff, std::fabs(fi.rgb[k] - fc.rgb[k]));
        max_diff_batched = std::max<double>(max_diff_batched, std::fabs(fb.rgb[k] - fc.rgb[k]));
    }
    std::vector<double> t_interp, t_cpp, s_interp, s_cpp, t_batched, s_batched;
    for (int r = 0; r < runs; ++r) {
        RenderStats si = ri.render(fi);
        RenderStats sc = rc.render(fc);
        RenderStats sb = rb.render(fb);
        t_interp.push_back(si.frame.total_ms);
        t_cpp.push_back(sc.frame.total_ms);
        t_batched.push_back(sb.frame.total_ms);
        s_interp.push_back(si.frame.shade_ms);
        s_cpp.push_back(sc.frame.shade_ms);
        s_batched.push_back(sb.frame.shade_ms);
    }
    std::printf("scene: %dx%d, %zu triangles, 3 point lights, blinn_phong; %llu samples shaded; %d threads; "
                "%d runs\n",
                width, height, a.triangles, static_cast<unsigned long long>(a.frame.samples_shaded),
                a.frame.threads, runs);
    std::printf("max |interpreted - C++| over the image: %g; max |C++ batch-wise - C++ scalar|: %g\n",
                max_diff, max_diff_batched);
    std::printf("frame (raster + shade + resolve), median: interpreted %.1f ms, C++ scalar %.1f ms (ratio "
                "%.3f), C++ batch-wise %.1f ms (ratio %.3f; goal <= 1.0)\n",
                median(t_interp), median(t_cpp), median(t_interp) / median(t_cpp), median(t_batched),
                median(t_interp) / median(t_batched));
    std::printf("shading only (summed over threads), median: interpreted %.1f ms, C++ scalar %.1f ms (ratio "
                "%.3f), C++ batch-wise %.1f ms (ratio %.3f)\n",
                median(s_interp), median(s_cpp), median(s_interp) / median(s_cpp), median(s_batched),
                median(s_interp) / median(s_batched));

    // The arithmetic policies (docs/accuracy.md) on the same scene, interleaved with exact: their time
    // and the error each costs against the double policy (the reference).
    RenderOptions of = opts, od = opts;
    of.math = MathPolicy::Fast;
    od.math = MathPolicy::Double;
    SceneRenderer rf(scene, "bench.json", of, diag), rd(scene, "bench.json", od, diag);
    raster::Framebuffer ff, fd;
    rf.render(ff);
    rd.render(fd);
    std::vector<double> t_fast, t_double, s_fast, s_double, t_exact, s_exact;
    for (int r = 0; r < runs; ++r) {
        RenderStats se = ri.render(fi), sf = rf.render(ff), sd = rd.render(fd);
        t_exact.push_back(se.frame.total_ms), s_exact.push_back(se.frame.shade_ms);
        t_fast.push_back(sf.frame.total_ms), s_fast.push_back(sf.frame.shade_ms);
        t_double.push_back(sd.frame.total_ms), s_double.push_back(sd.frame.shade_ms);
    }
    auto error_vs_double = [&](const raster::Framebuffer& f, double* rms) {
        double mx = 0, sum = 0;
        for (size_t k = 0; k < f.rgb.size(); ++k) {
            const double d = std::fabs(double(f.rgb[k]) - double(fd.rgb[k]));
            mx = std::max(mx, d), sum += d * d;
        }
        *rms = std::sqrt(sum / double(f.rgb.size()));
        return mx;
    };
    double rms_e = 0, rms_f = 0;
    const double max_e = error_vs_double(fi, &rms_e), max_f = error_vs_double(ff, &rms_f);
    std::printf("math policies (interleaved; ratio to exact, error of the linear image against double):\n");
    std::printf("  exact : frame %.1f ms, shading %.1f ms; max |error| %.3g, RMS %.3g\n", median(t_exact),
                median(s_exact), max_e, rms_e);
    std::printf("  fast  : frame %.1f ms (%.3f), shading %.1f ms (%.3f); max |error| %.3g, RMS %.3g\n",
                median(t_fast), median(t_fast) / median(t_exact), median(s_fast),
                median(s_fast) / median(s_exact), max_f, rms_f);
    std::printf("  double: frame %.1f ms (%.3f), shading %.1f ms (%.3f); the reference\n", median(t_double),
                median(t_double) / median(t_exact), median(s_double), median(s_double) / median(s_exact));
    return 0;
}
