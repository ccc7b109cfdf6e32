// `lobe testgen`: writing a bundle (bundle.h; the format is docs/testing.md, "Test bundles").
#include "runtime/testgen/bundle.h"

#include "lang/eval_light.h"
#include "lang/glsl/emit.h"
#include "lang/glsl/validate.h"
#include "lang/ir/eval.h"
#include "lang/pipeline.h"
#include "lang/testgen/generator.h"
#include "lang/testgen/gl_tolerance.h"
#include "runtime/io/atomic_write.h"
#include "runtime/testgen/harness.h"
#include "runtime/testgen/json_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>
#include <unistd.h>

#ifndef LOBE_VERSION
#define LOBE_VERSION "unknown"
#endif

namespace fs = std::filesystem;

namespace lobe::testgen {
namespace {

// The runner every bundle carries: a shell and the lobe binary are all it needs.
constexpr const char* kRunScript = R"SH(#!/bin/sh
# Checks this lobe-testgen/1 bundle against the system's OpenGL (EGL; Mesa's environment variables,
# e.g. LIBGL_ALWAYS_SOFTWARE or MESA_LOADER_DRIVER_OVERRIDE, choose the driver). Needs a lobe binary:
# $LOBE, else `lobe` on PATH. Options are those of `lobe testgen --check` (--target T, --strict).
# Exit status: 0 every checked output within its tolerance, 1 a failure, 2 a usage error.
here=$(cd "$(dirname "$0")" && pwd) || exit 2
exec "${LOBE:-lobe}" testgen --check "$here" "$@"
)SH";

const char* uniform_type_name(gl::UniformType t) {
    switch (t) {
    case gl::UniformType::Float: return "float";
    case gl::UniformType::Vec2: return "vec2";
    case gl::UniformType::Vec3: return "vec3";
    case gl::UniformType::Vec4: return "vec4";
    case gl::UniformType::Int: return "int";
    case gl::UniformType::Bool: return "bool";
    default: return "?"; // the harness sets no other type
    }
}

std::string floats(const float* v, int n) {
    std::string s = "[";
    for (int k = 0; k < n; ++k) s += (k ? ", " : "") + json_float(v[k]);
    return s + "]";
}

std::string vec3s(glm::vec3 v) {
    return floats(&v.x, 3);
}

std::string uniform_json(const gl::Uniform& u) {
    std::string s = "{\"name\": " + json_string(u.name) +
                    ", \"type\": " + json_string(uniform_type_name(u.type)) +
                    ", \"count\": " + std::to_string(u.count) + ", \"values\": [";
    if (gl::is_integer(u.type))
        for (size_t k = 0; k < u.ints.size(); ++k) s += (k ? ", " : "") + std::to_string(u.ints[k]);
    else
        for (size_t k = 0; k < u.floats.size(); ++k) s += (k ? ", " : "") + json_float(u.floats[k]);
    return s + "]}";
}

std::string light_json(const LightDesc& l) {
    const char* type = l.type == LightType::Directional ? "directional"
                       : l.type == LightType::Point     ? "point"
                                                        : "spot";
    std::string s = "{\"type\": \"" + std::string(type) + "\", \"radiance\": " + vec3s(l.radiance);
    if (l.type != LightType::Directional)
        s += ", \"position\": " + vec3s(l.position) +
             ", \"inverse_square\": " + (l.inverse_square ? "true" : "false");
    if (l.type != LightType::Point) s += ", \"direction\": " + vec3s(l.direction);
    if (l.type == LightType::Spot)
        s += ", \"cos_outer\": " + json_float(l.cos_outer) + ", \"cos_inner\": " + json_float(l.cos_inner);
    return s + "}";
}

std::string param_json(const IrParam& p) {
    std::string s = "{\"name\": " + json_string(p.name) +
                    ", \"type\": " + json_string(std::string(type_name(p.type))) + ", \"value\": [";
    const int w = std::max(1, width(p.type));
    for (int k = 0; k < w; ++k) {
        const double v = p.def.v[size_t(k)];
        s += (k ? ", " : "") + (p.type == Type::Bool  ? std::string(v != 0 ? "true" : "false")
                                : p.type == Type::Int ? std::to_string(int32_t(v))
                                                      : json_float(float(v)));
    }
    return s + "]}";
}

// One expected output (docs/testing.md, "Test bundles", the tolerance rule): the double-policy value,
// and either its tolerance or why it is not checked.
struct Expected {
    double value = 0;
    double tolerance = 0;
    std::string skip;
};

Expected expect(double f, double d, const Watch& w, bool without_precise) {
    Expected e;
    e.value = d;
    const double df = double(float(d));
    if (w.exempt) {
        e.skip = w.why;
    } else if (without_precise && w.regroup_risk()) { // a glsl330 / essl300 driver may regroup there
        e.skip = kRegroupedWhy;
    } else if (std::isnan(f)) {
        e.skip = "NaN (GLSL need not produce one)";
    } else if (ill_conditioned(f, df)) {
        e.skip = "ill-conditioned";
    } else if (!std::isinf(f)) {
        // GL is held to difftest's rule against lobe's float result f (within a + r·max|.| +
        // amp·ulps·kAmplified, amp = |f - d|), and f is within amp of d rounded to float, which is within
        // 2^-24·|d| of d; dividing by (1 - r) covers r·|GL| where GL's value exceeds max(|f|, |d|).
        const Allowance a = allowance_at(w);
        const double amp = std::fabs(f - df);
        e.tolerance = (a.abs + a.rel * std::max(std::fabs(f), std::fabs(df)) +
                       amp * (a.ulps * kAmplified + 1.0) + 0x1p-24 * std::fabs(d)) /
                      (1.0 - a.rel);
    } // an infinity that f and d agree on: checked exactly (tolerance 0)
    return e;
}

std::string expected_json(const Expected& e) {
    std::string s = "{\"value\": " + json_double(e.value);
    if (!e.skip.empty()) return s + ", \"skip\": " + json_string(e.skip) + "}";
    return s + ", \"tolerance\": " + json_number(e.tolerance, 3) + "}";
}

struct CaseFiles {
    std::vector<std::pair<std::string, std::string>> files; // name, contents
    int checked = 0, skipped = 0;
};

bool make_case(const std::string& name, uint64_t seed, const BundleOptions& o, CaseFiles* out,
               std::string* error) {
    const std::string source = render(generate(seed)) + "\n";
    std::string diag;
    const Compiled c = compile_source(source, &diag);
    if (!c.material) {
        *error = "case " + name + " (seed " + std::to_string(seed) +
                 "): the generated program is rejected:\n" + diag;
        return false;
    }
    std::string err;
    const Module m = library_module(c.comp->lower(*c.material), &err);
    if (!err.empty()) {
        *error = "case " + name + ": " + err;
        return false;
    }
    Module dbl = c.comp->lower(*c.material, MathPolicy::Double);
    dbl.math = MathPolicy::Double;
    const std::vector<Point> pts = make_points(seed, o.points);
    const bool without_precise = std::any_of(o.targets.begin(), o.targets.end(),
                                             [](glsl::Target t) { return t != glsl::Target::Glsl450; });
    out->files.push_back({"material.lobe", source});

    std::string shaders, uniforms;
    Harness first;
    for (size_t t = 0; t < o.targets.size(); ++t) {
        const glsl::Target target = o.targets[t];
        const std::string tn(glsl::target_name(target));
        glsl::LibraryShader lib;
        try {
            lib = glsl::emit_library(m, {target, {}});
        } catch (const std::exception& e) {
            *error = "case " + name + ": " + tn + ": " + e.what();
            return false;
        }
        Harness h = make_harness(lib, target, o.points, &err);
        if (!err.empty()) {
            *error = "case " + name + ": " + err;
            return false;
        }
        for (const auto& [stage, text, ext] : {std::tuple{glsl::Stage::Vertex, &h.vertex, ".vert"},
                                               std::tuple{glsl::Stage::Fragment, &h.fragment, ".frag"}}) {
            const glsl::Validation v = glsl::validate(*text, stage, target, tn + ext);
            if (!v.ok) {
                *error = "case " + name + ": glslang rejects " + tn + ext + ":\n" + v.log + "\n" + *text;
                return false;
            }
            out->files.push_back({tn + ext, *text});
        }
        shaders += std::string(t ? ",\n" : "") + "    " + json_string(tn) +
                   ": {\"vertex\": " + json_string(tn + ".vert") +
                   ", \"fragment\": " + json_string(tn + ".frag") + "}";
        if (t == 0)
            first = h;
        else if (h.param_uniforms != first.param_uniforms || h.globals != first.globals) {
            *error = "case " + name + ": " + tn + " names its uniforms unlike " +
                     std::string(glsl::target_name(o.targets[0]));
            return false;
        }
    }
    const std::vector<gl::Uniform> us = harness_uniforms(first, m, pts);
    for (size_t k = 0; k < us.size(); ++k)
        uniforms += std::string(k ? ",\n" : "") + "    " + uniform_json(us[k]);

    std::string points, expected, lights, params;
    for (size_t k = 0; k < pts.size(); ++k) {
        const Point& p = pts[k];
        points += std::string(k ? ",\n" : "") + "      {\"P\": " + floats(p.P, 3) +
                  ", \"N\": " + floats(p.N, 3) + ", \"V\": " + floats(p.V, 3) +
                  ", \"uv\": " + floats(p.uv, 2) + "}";
        Watch watch;
        const EvalResult f = evaluate(m, inputs_at(p, MathPolicy::Exact), MathPolicy::Exact, &watch);
        const EvalResult d = evaluate(dbl, inputs_at(p, MathPolicy::Double), MathPolicy::Double);
        expected += std::string(k ? ",\n" : "") + "    [";
        for (int ch = 0; ch < 3; ++ch) {
            Expected e;
            if (!f.ok || !d.ok) {
                e.value = NAN;
                e.skip = "evaluator error: " + (f.ok ? d.error : f.error);
            } else {
                e = expect(f.value.v[size_t(ch)], d.value.v[size_t(ch)], watch, without_precise);
            }
            ++(e.skip.empty() ? out->checked : out->skipped);
            expected += std::string(ch ? ", " : "") + expected_json(e);
        }
        expected += "]";
    }
    const std::vector<LightDesc>& ls = test_lights();
    for (size_t k = 0; k < ls.size(); ++k)
        lights += std::string(k ? ",\n" : "") + "      " + light_json(ls[k]);
    for (size_t k = 0; k < m.params.size(); ++k)
        params += std::string(k ? ",\n" : "") + "      " + param_json(m.params[k]);
    const char* bug = known_llvmpipe_bug(m);

    std::string j = "{\n  \"format\": \"" + std::string(kBundleFormat) + "\",\n";
    j += "  \"case\": " + json_string(name) + ",\n  \"seed\": " + std::to_string(seed) + ",\n";
    j += "  \"source\": \"material.lobe\",\n  \"material\": \"g\",\n";
    j += "  \"points\": " + std::to_string(pts.size()) + ",\n";
    j += "  \"inputs\": {\n    \"points\": [\n" + points + "\n    ],\n    \"lights\": [\n" + lights +
         "\n    ],\n    \"params\": [" + (params.empty() ? "" : "\n" + params + "\n    ") + "]\n  },\n";
    j += "  \"shaders\": {\n" + shaders + "\n  },\n";
    j += "  \"draw\": {\"width\": " + std::to_string(pts.size()) +
         ", \"height\": 1, \"target\": \"RGBA32F\", \"attribute\": {\"location\": 0, \"components\": 3}, "
         "\"vertices\": [-1, -1, 0, 3, -1, 0, -1, 3, 0]},\n";
    j += "  \"uniforms\": [\n" + uniforms + "\n  ],\n";
    j += "  \"known_issues\": [" + (bug ? json_string(bug) : std::string()) + "],\n";
    j += "  \"expected\": [\n" + expected + "\n  ]\n}\n";
    out->files.push_back({"case.json", j});
    return true;
}

bool write_text(const fs::path& path, const std::string& text, std::string* error) {
    const auto* b = reinterpret_cast<const unsigned char*>(text.data());
    return write_bytes_atomic(path.string(), {b, text.size()}, error);
}

} // namespace

BundleStatus write_bundle(const std::string& dir, const BundleOptions& o, std::string* error,
                          std::string* summary) {
    std::error_code ec;
    fs::path target = fs::path(dir).lexically_normal();
    if (!target.has_filename()) target = target.parent_path(); // "out/" names the folder "out"
    if (target.empty() || target.filename() == "." || target.filename() == "..") {
        *error = dir + ": name a new folder for the bundle";
        return BundleStatus::BadOutput;
    }
    const fs::file_status st = fs::symlink_status(target, ec);
    if (fs::exists(st)) {
        if (!fs::is_directory(st)) {
            *error = dir + ": exists and is not a folder";
            return BundleStatus::BadOutput;
        }
        if (!fs::is_empty(target, ec) || ec) {
            *error = dir + ": exists and is not empty (testgen writes a new folder)";
            return BundleStatus::BadOutput;
        }
    }
    fs::path parent = target.parent_path();
    if (parent.empty()) parent = ".";
    // the temporary folder sits next to the target, so the final rename stays on one file system
    const fs::path tmp = parent / ("." + target.filename().string() + ".testgen-" + std::to_string(getpid()));
    fs::remove_all(tmp, ec);
    if (!fs::create_directory(tmp, ec)) {
        *error = dir + ": cannot create the bundle folder: " + (ec ? ec.message() : "it exists");
        return BundleStatus::BadOutput;
    }
    auto fail = [&](BundleStatus s) {
        std::error_code ignore;
        fs::remove_all(tmp, ignore);
        return s;
    };
    std::string cases;
    long long checked = 0, skipped = 0;
    for (int k = 0; k < o.count; ++k) {
        char name[16];
        std::snprintf(name, sizeof name, "%04d", k);
        CaseFiles cf;
        if (!make_case(name, o.seed + uint64_t(k), o, &cf, error)) return fail(BundleStatus::Internal);
        if (!fs::create_directory(tmp / name, ec)) {
            *error = dir + ": cannot create " + name + ": " + ec.message();
            return fail(BundleStatus::BadOutput);
        }
        for (const auto& [file, text] : cf.files)
            if (!write_text(tmp / name / file, text, error)) return fail(BundleStatus::BadOutput);
        cases += std::string(k ? ", " : "") + json_string(name);
        checked += cf.checked;
        skipped += cf.skipped;
    }
    std::string targets;
    for (size_t t = 0; t < o.targets.size(); ++t)
        targets += std::string(t ? ", " : "") + json_string(std::string(glsl::target_name(o.targets[t])));
    const std::string manifest =
        "{\n  \"format\": \"" + std::string(kBundleFormat) + "\",\n  \"generator\": \"lobe " + LOBE_VERSION +
        " testgen\",\n  \"seed\": " + std::to_string(o.seed) + ",\n  \"count\": " + std::to_string(o.count) +
        ",\n  \"points\": " + std::to_string(o.points) + ",\n  \"targets\": [" + targets +
        "],\n  \"cases\": [" + cases + "]\n}\n";
    if (!write_text(tmp / "manifest.json", manifest, error) || !write_text(tmp / "run.sh", kRunScript, error))
        return fail(BundleStatus::BadOutput);
    fs::permissions(tmp / "run.sh", fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add, ec);
    if (!ec) fs::rename(tmp, target, ec); // replaces an empty folder
    if (ec) {
        *error = dir + ": " + ec.message();
        return fail(BundleStatus::BadOutput);
    }
    *summary = "lobe testgen: wrote " + std::to_string(o.count) + " cases × " +
               std::to_string(o.targets.size()) + " targets to " + dir + " (" + std::to_string(checked) +
               " outputs checked, " + std::to_string(skipped) + " skipped by rule)";
    return BundleStatus::Ok;
}

} // namespace lobe::testgen
