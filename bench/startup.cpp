// Start-up of the lobe process (issue 13, item 1): the CPU time (user + sys, from wait4's rusage) and
// wall time of whole `lobe` runs, each command run alternately with a baseline lobe (--baseline) and
// glslangValidator so that the VM's noise hits both sides alike. Prints medians and ratios, and the
// targets of docs/performance.md ("Start-up"). Not a test: it times things.
//
//   bench_startup --lobe build/lobe [--baseline OLD/lobe] [--runs 21] [--source DIR]
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <spawn.h>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace {

struct Sample {
    double cpu_ms = 0, wall_ms = 0;
    int status = 0;
};

// Runs argv with stdout and stderr to /dev/null; the child's rusage and the wall time.
Sample run(const std::vector<std::string>& argv) {
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    const auto t0 = std::chrono::steady_clock::now();
    pid_t pid = 0;
    Sample s;
    if (posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ) != 0) {
        std::fprintf(stderr, "bench_startup: cannot run %s: %s\n", args[0], std::strerror(errno));
        std::exit(1);
    }
    posix_spawn_file_actions_destroy(&fa);
    rusage ru{};
    while (wait4(pid, &s.status, 0, &ru) < 0 && errno == EINTR) {
    }
    s.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    auto ms = [](timeval t) { return t.tv_sec * 1e3 + t.tv_usec / 1e3; };
    s.cpu_ms = ms(ru.ru_utime) + ms(ru.ru_stime);
    return s;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

struct Case {
    std::string name;
    std::vector<std::string> args; // after the binary
    bool lobe = true;              // false: args[0] is the program (glslangValidator)
    int expect_status = 0;
};

struct Times {
    std::vector<double> cpu, wall, base_cpu, base_wall;
};

} // namespace

int main(int argc, char** argv) {
    std::string lobe = "build/lobe", baseline, source = ".";
    int runs = 21;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        if (a == "--lobe")
            lobe = argv[i + 1];
        else if (a == "--baseline")
            baseline = argv[i + 1];
        else if (a == "--runs")
            runs = std::max(1, std::atoi(argv[i + 1]));
        else if (a == "--source")
            source = argv[i + 1];
        else {
            std::fprintf(stderr,
                         "usage: bench_startup --lobe BIN [--baseline BIN] [--runs N] [--source DIR]\n");
            return 2;
        }
    }
    char tmpl[] = "/tmp/lobe-startup-XXXXXX";
    if (!mkdtemp(tmpl)) return 1;
    const std::string tmp = tmpl, src = source + "/";
    const std::string scene = tmp + "/tiny.json";
    if (FILE* f = std::fopen(scene.c_str(), "w")) {
        // 16x16, one sphere, one light: the process's start-up and the image module dominate
        std::fprintf(f, R"({ "image": { "width": 16, "height": 16 },
  "camera": { "eye": [0, 0, 3], "target": [0, 0, 0], "fov": 45 },
  "lights": [ { "type": "directional", "direction": [-1, -1, -1], "intensity": 2 } ],
  "materials": { "m": { "shader": "blinn_phong" } },
  "objects": [ { "mesh": "sphere", "material": "m" } ] })");
        std::fclose(f);
    }
    std::vector<Case> cases = {
        {"lobe --help", {"--help"}},
        {"lobe check stdlib/blinn_phong.lobe", {"check", src + "stdlib/blinn_phong.lobe"}},
        {"lobe compile plastic --emit program",
         {"compile", src + "examples/materials/plastic.lobe", "--target", "glsl450", "--emit", "program",
          "--scene", src + "examples/scenes/materials.json", "-o", tmp + "/x"}},
        {"glslangValidator x.vert x.frag", {"glslangValidator", tmp + "/x.vert", tmp + "/x.frag"}, false},
        // CLI11 refuses the missing file before the scene is read: start-up up to the scene
        {"lobe render (start-up: missing scene)",
         {"render", tmp + "/none.json", "-o", tmp + "/o.png"},
         true,
         2},
        {"lobe render 16x16", {"render", scene, "-o", tmp + "/o.png", "--threads", "1"}},
    };
    // the files glslangValidator reads
    run({lobe, "compile", src + "examples/materials/plastic.lobe", "--target", "glsl450", "--emit", "program",
         "--scene", src + "examples/scenes/materials.json", "-o", tmp + "/x"});
    for (Case& c : cases) { // warm the page cache, and check each command does what it should
        const Sample s = run(c.lobe ? [&] {
            std::vector<std::string> a = {lobe};
            a.insert(a.end(), c.args.begin(), c.args.end());
            return a;
        }()
                                    : c.args);
        if (!WIFEXITED(s.status) || WEXITSTATUS(s.status) != c.expect_status) {
            std::fprintf(stderr, "bench_startup: '%s' exited with status %d (expected %d)\n", c.name.c_str(),
                         WIFEXITED(s.status) ? WEXITSTATUS(s.status) : -1, c.expect_status);
            return 1;
        }
    }
    std::vector<Times> times(cases.size());
    for (int r = 0; r < runs; ++r)
        for (size_t i = 0; i < cases.size(); ++i) {
            const Case& c = cases[i];
            Times& t = times[i];
            auto with = [&](const std::string& bin) {
                std::vector<std::string> a = {bin};
                a.insert(a.end(), c.args.begin(), c.args.end());
                return a;
            };
            const Sample s = run(c.lobe ? with(lobe) : c.args);
            t.cpu.push_back(s.cpu_ms), t.wall.push_back(s.wall_ms);
            if (c.lobe && !baseline.empty()) {
                const Sample b = run(with(baseline));
                t.base_cpu.push_back(b.cpu_ms), t.base_wall.push_back(b.wall_ms);
            }
        }
    std::printf("start-up, %d runs each, alternated; medians; CPU = user + sys of the whole process\n", runs);
    std::printf("%-40s %10s %10s", "command", "CPU ms", "wall ms");
    if (!baseline.empty()) std::printf(" %12s %12s %9s", "base CPU ms", "base wall", "CPU ratio");
    std::printf("\n");
    for (size_t i = 0; i < cases.size(); ++i) {
        const Times& t = times[i];
        std::printf("%-40s %10.1f %10.1f", cases[i].name.c_str(), median(t.cpu), median(t.wall));
        if (!t.base_cpu.empty())
            std::printf(" %12.1f %12.1f %8.3fx", median(t.base_cpu), median(t.base_wall),
                        median(t.cpu) / median(t.base_cpu));
        std::printf("\n");
    }
    const double check = median(times[1].cpu), compile = median(times[2].cpu), glslang = median(times[3].cpu),
                 render = median(times[4].cpu);
    auto verdict = [](bool ok) { return ok ? "met" : "NOT met"; };
    std::printf("targets: check %.1f ms CPU (<= 20: %s); compile / glslangValidator %.2fx (<= 1.2: %s); "
                "render start-up %.1f ms CPU (<= 30: %s)\n",
                check, verdict(check <= 20), compile / glslang, verdict(compile <= 1.2 * glslang), render,
                verdict(render <= 30));
    std::error_code ec;
    std::filesystem::remove_all(tmp, ec);
    return 0;
}
