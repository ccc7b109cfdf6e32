// lobe tradeoff: what each accuracy knob costs in time and buys in error, for one scene.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unistd.h>

#include "runtime/cli/commands.h"
#include "runtime/cli/report_errors.h"
#include "runtime/image/backend.h"
#include "runtime/tradeoff/sweep.h"

namespace lobe {
namespace {

// "NAME=V1,V2,..." -> (NAME, values); false if malformed.
bool parse_knob(const std::string& arg, std::string& name, std::vector<std::string>& values) {
    auto eq = arg.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size()) return false;
    name = arg.substr(0, eq);
    std::stringstream ss(arg.substr(eq + 1));
    for (std::string v; std::getline(ss, v, ',');) {
        if (v.empty()) return false;
        values.push_back(v);
    }
    return !values.empty();
}

} // namespace

void add_tradeoff_command(CLI::App& app, const CommonOptions& common, int& exit_code) {
    auto* cmd = app.add_subcommand(
        "tradeoff",
        "Render a scene under many quality settings: time, error against a reference, Pareto front");
    static std::string scene_path, out_dir;
    static std::vector<std::string> knob_args, ref_args;
    static int runs = 3, threads = 0;
    static bool quiet = false;
    cmd->add_option("scene", scene_path, "scene file (docs/scene.md)")->required()->check(CLI::ExistingFile);
    cmd->add_option("-o,--output", out_dir,
                    "folder for tradeoff.csv/.md/.svg/.png, error images, the reference")
        ->required();
    cmd->add_option("--knob", knob_args,
                    "NAME=V1,V2,... (env_samples, env_scheme, spp, shading, tessellation, math); several "
                    "--knob: every combination. Default: each knob swept alone around the scene's settings");
    cmd->add_option("--reference", ref_args,
                    "NAME=V: a knob of the reference (default: double, 4096 lobe-sampled directions, "
                    "16 spp, phong, 4x tessellation)");
    static bool presets = false;
    cmd->add_flag("--presets", presets, "also measure the --quality presets draft, default and final");
    cmd->add_option("--runs", runs, "frames timed per configuration (the median is reported)")
        ->check(CLI::Range(1, 1000));
    cmd->add_option("--threads", threads, "worker threads (default: all cores)")->check(CLI::Range(0, 256));
    cmd->add_flag("-q,--quiet", quiet, "no progress bar or summary");
    cmd->callback([&] {
        tradeoff::TradeoffOptions opts;
        opts.runs = runs;
        opts.threads = threads;
        opts.presets = presets;
        for (const auto& a : knob_args) {
            std::string name;
            std::vector<std::string> vals;
            if (!parse_knob(a, name, vals)) {
                std::cerr << "lobe: error: --knob " << a << ": expected NAME=V1,V2,...\n";
                exit_code = kExitUsage;
                return;
            }
            auto& dst = opts.knobs[name];
            dst.insert(dst.end(), vals.begin(), vals.end());
        }
        for (const auto& a : ref_args) {
            std::string name;
            std::vector<std::string> vals;
            if (!parse_knob(a, name, vals) || vals.size() != 1) {
                std::cerr << "lobe: error: --reference " << a << ": expected NAME=VALUE\n";
                exit_code = kExitUsage;
                return;
            }
            opts.reference[name] = vals[0];
        }
        if (isatty(2) && !quiet)
            opts.progress = [](int done, int total, const std::string& what) {
                int bar = total > 0 ? done * 30 / total : 30;
                std::fprintf(stderr, "\r[%.*s%*s] %d/%d %-40.40s", bar,
                             "==============================", 30 - bar, "", done, total, what.c_str());
                if (done == total) std::fprintf(stderr, "\r%*s\r", 80, "");
            };
        exit_code = run_reporting_errors(
            [&] {
                std::ifstream in(scene_path, std::ios::binary);
                std::ostringstream text;
                text << in.rdbuf();
                Scene scene = load_scene(scene_path);
                check_image_backend(); // a missing image module is reported before the sweep renders
                auto r = tradeoff::run_tradeoff(scene, scene_path, text.str(), out_dir, opts, std::cerr);
                if (!quiet) {
                    std::fprintf(stderr, "lobe: %s: %zu configurations; wrote", out_dir.c_str(),
                                 r.table.rows.size());
                    for (const auto& f : {"tradeoff.csv", "tradeoff.md", "tradeoff.svg", "tradeoff.png"})
                        std::fprintf(stderr, " %s", f);
                    std::fprintf(stderr, " and %zu error images\n", r.table.rows.size() - 1);
                    for (const auto& line : r.readings) std::fprintf(stderr, "  %s\n", line.c_str());
                }
                return kExitOk;
            },
            kExitUsage); // a bad --sweep or --set value
    });
    (void)common;
}

} // namespace lobe
