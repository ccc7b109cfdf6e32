// lobe compile: a material as GLSL (docs/glsl.md). Every shader is validated with glslang before it is
// written; a rejection is an internal compiler error (exit 3) that prints glslang's log and the shader.
#include <cstdio>
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "lang/pipeline.h"
#include "lang/glsl/check.h"
#include "lang/glsl/emit.h"
#include "lang/glsl/spirv_check.h"
#include "lang/glsl/validate.h"
#include "lang/ir/verify.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/compile_helpers.h"
#include "runtime/cli/file_io.h"
#include "runtime/render/material_setup.h"

namespace lobe {
namespace {

struct CompileArgs {
    std::string file, target = "glsl450", material, form = "library", out, spirv, shading = "phong";
    int env_samples = -1;   // unset: the scene's, else the CPU renderer's default (Quality in scene.h)
    std::string env_scheme; // unset: the scene's, else kDefaultEnvScheme
    std::string math;       // unset: the scene's, else exact
    bool no_validate = false;
    std::string scene; // specialize the program to this scene (as `lobe render` does)
    bool explain = false, no_specialize = false;
};

struct Output {
    std::string path; // "" = stdout
    std::string text;
    glsl::Stage stage;
};

// "file:line" of a span, for the `// file:line` comments.
std::function<std::string(Span)> locator(const Compilation& comp) {
    return [&comp](Span s) -> std::string {
        if (!s.valid()) return "";
        const SourceManager& sm = comp.sources();
        return sm.file(s.file).name + ":" + std::to_string(sm.line_col(s.file, s.begin).line);
    };
}

// The SPIR-V file names: BASE.vert.spv and BASE.frag.spv (a ".spv" ending of BASE is dropped first).
std::string spirv_path(std::string base, glsl::Stage stage) {
    if (base.ends_with(".spv")) base.resize(base.size() - 4);
    return base + (stage == glsl::Stage::Vertex ? ".vert.spv" : ".frag.spv");
}

int run_compile(const CompileArgs& a, const CommonOptions& common) {
    const auto target = glsl::parse_target(a.target);
    if (!target) {
        std::cerr << "lobe: error: unknown target '" << a.target
                  << "' (targets: glsl450, glsl330, essl300)\n";
        return kExitUsage;
    }
    const bool program = a.form == "program";
    if (!a.spirv.empty() && (!program || *target != glsl::Target::Glsl450)) {
        std::cerr
            << "lobe: error: --spirv needs --emit program and --target glsl450 (a library has no main)\n";
        return kExitUsage;
    }
    if (!program && a.shading != "phong") {
        std::cerr << "lobe: error: --shading applies to --emit program only\n";
        return kExitUsage;
    }

    Compilation comp;
    if (int rc = load_files(comp, {a.file}, common); rc != kExitOk) return rc;
    std::vector<const MaterialDecl*> mats;
    if (int rc = select_materials(comp, a.material, mats); rc != kExitOk) return rc;
    if (mats.size() != 1) {
        std::cerr << "lobe: error: " << a.file
                  << (mats.empty() ? " declares no material" : " declares several materials:");
        for (const MaterialDecl* m : mats) std::cerr << " " << m->name;
        std::cerr << (mats.empty() ? "\n" : "; choose one with --material\n");
        return kExitErrors;
    }

    Module lowered = comp.lower(*mats[0]);
    if (auto errs = verify_module(lowered); !errs.empty()) {
        std::cerr << "lobe: internal compiler error: IR verification failed after lowering:\n";
        for (const auto& e : errs) std::cerr << "  " << e << "\n";
        return kExitInternal;
    }
    glsl::EmitOptions opts;
    opts.target = *target;
    opts.locate = locator(comp);
    std::vector<Output> outputs;
    try {
        std::string err;
        if (program) {
            Module m;
            if (!a.scene.empty()) {
                // the very module `lobe render` runs for this material in that scene (specialized)
                Scene scene = load_scene(a.scene);
                std::vector<Constant> params =
                    scene_params_for(scene, a.scene, mats[0]->name, a.file, lowered.params);
                MaterialOptions mo;
                mo.env_samples = a.env_samples >= 0 ? a.env_samples : scene.quality.env_samples;
                mo.env_scheme =
                    a.env_scheme.empty() ? scene.quality.env_scheme : *env_scheme_from_name(a.env_scheme);
                mo.math = a.math.empty() ? scene.quality.math : *policy_from_name(a.math);
                if (mo.math == MathPolicy::Double)
                    throw glsl::EmitError(
                        "GLSL has no double policy: the scene's math is double (use --math exact "
                        "or fast)");
                mo.specialize = !a.no_specialize;
                PreparedModule prep = prepare_for_scene(lowered, scene, params, mo);
                if (a.explain) {
                    std::cerr << "material '" << mats[0]->name << "': " << prep.ops_before << " ops generic, "
                              << prep.ops_after
                              << (a.no_specialize ? " (not specialized)\n" : " specialized\n");
                    for (const auto& line : prep.explain) std::cerr << "  " << line << "\n";
                }
                m = std::move(prep.module);
            } else {
                ReflectionOptions r;
                r.env_samples = a.env_samples >= 0 ? a.env_samples : Quality{}.env_samples;
                if (!a.env_scheme.empty()) r.env_scheme = *env_scheme_from_name(a.env_scheme);
                Module source = lowered;
                if (!a.math.empty())
                    source.math = *policy_from_name(a.math); // the folder's and the emitter's
                m = program_module(source, r, &err);
                if (!err.empty()) throw glsl::EmitError(err);
                check_loop_budget(m, "material '" + mats[0]->name + "'");
            }
            glsl::ProgramShaders p = glsl::emit_program(m, opts,
                                                        a.shading == "gouraud" ? glsl::Shading::Gouraud
                                                        : a.shading == "flat"  ? glsl::Shading::Flat
                                                                               : glsl::Shading::Phong);
            const bool to_stdout = a.out.empty() || a.out == "-";
            outputs.push_back({to_stdout ? "" : a.out + ".vert", std::move(p.vertex), glsl::Stage::Vertex});
            outputs.push_back(
                {to_stdout ? "" : a.out + ".frag", std::move(p.fragment), glsl::Stage::Fragment});
        } else {
            Module m = library_module(lowered, &err);
            if (!err.empty()) throw glsl::EmitError(err);
            glsl::LibraryShader lib = glsl::emit_library(m, opts);
            outputs.push_back({a.out == "-" ? "" : a.out, std::move(lib.text), glsl::Stage::Fragment});
            // a library has no main(): validate it with one that calls the entry point
            if (!a.no_validate) {
                const std::string name = (a.out.empty() || a.out == "-") ? mats[0]->name + ".glsl" : a.out;
                glsl::ShaderCheck c = glsl::check_shader(outputs[0].text + lib.validation_main,
                                                         glsl::Stage::Fragment, *target, name);
                if (!c.ok) {
                    std::cerr << "lobe: internal compiler error: the emitted GLSL does not validate "
                                 "(--no-validate writes it anyway)\n"
                              << c.report;
                    return kExitInternal;
                }
            }
        }
    } catch (const SceneError& e) {
        std::cerr << e.what() << "\n";
        return kExitErrors;
    } catch (const glsl::EmitError& e) {
        std::cerr << "lobe: internal compiler error: cannot emit GLSL for material '" << mats[0]->name
                  << "': " << e.what() << "\n";
        return kExitInternal;
    } catch (const std::runtime_error& e) { // a limit (check_loop_budget)
        std::cerr << "lobe: error: " << e.what() << "\n";
        return kExitErrors;
    }

    if (program && !a.no_validate) {
        for (const Output& o : outputs) {
            const std::string name =
                o.path.empty() ? mats[0]->name + (o.stage == glsl::Stage::Vertex ? ".vert" : ".frag")
                               : o.path;
            glsl::ShaderCheck c = glsl::check_shader(o.text, o.stage, *target, name);
            if (!c.ok) {
                std::cerr << "lobe: internal compiler error: the emitted GLSL does not validate "
                             "(--no-validate writes it anyway)\n"
                          << c.report;
                return kExitInternal;
            }
        }
    }
    if (!a.spirv.empty()) {
        // both stages are compiled and checked before either is written, and a failed write removes
        // what this run wrote before it: the pair is written whole or not at all
        std::vector<std::pair<std::string, std::string>> files; // path, bytes
        for (const Output& o : outputs) {
            const std::string path = spirv_path(a.spirv, o.stage);
            glsl::SpirvResult spv = glsl::to_spirv(o.text, o.stage, *target, path);
            glsl::Validation check =
                spv.ok ? glsl::validate_spirv(spv.words) : glsl::Validation{false, spv.log};
            if (!check.ok) {
                std::cerr << "lobe: internal compiler error: no valid SPIR-V for " << path << ":\n"
                          << check.log << "\n"
                          << glsl::with_line_numbers(o.text);
                return kExitInternal;
            }
            files.emplace_back(path, std::string(reinterpret_cast<const char*>(spv.words.data()),
                                                 spv.words.size() * sizeof(uint32_t)));
        }
        for (size_t i = 0; i < files.size(); ++i) {
            std::string err;
            if (!write_file_atomic(files[i].first, files[i].second, &err)) {
                std::cerr << "lobe: error: " << err << "\n";
                for (size_t k = 0; k < i; ++k) std::remove(files[k].first.c_str());
                return kExitErrors;
            }
        }
    }
    for (const Output& o : outputs) {
        std::string text = o.text;
        if (program && o.path.empty())
            text = std::string("// ==== ") + (o.stage == glsl::Stage::Vertex ? "vertex" : "fragment") +
                   " shader ====\n" + text;
        if (int rc = write_output(o.path, text); rc != kExitOk) return rc;
    }
    return kExitOk;
}

} // namespace

void add_compile_command(CLI::App& app, const CommonOptions& common, int& exit_code) {
    auto* cmd = app.add_subcommand("compile", "Translate a material to GLSL (validated with glslang)");
    static CompileArgs a;
    cmd->add_option("file", a.file, "lobe source file")->required()->check(CLI::ExistingFile);
    cmd->add_option("--target,-t", a.target,
                    "glsl450 (OpenGL 4.5), glsl330 (OpenGL 3.3 core) or essl300 (GLES 3.0 / WebGL 2)")
        ->required();
    cmd->add_option("--material,-m", a.material,
                    "the material to compile (needed when the file declares several)");
    cmd->add_option("--emit", a.form,
                    "library: functions + parameters + entry point; program: OUT.vert + OUT.frag")
        ->check(CLI::IsMember({"library", "program"}));
    cmd->add_option("-o,--output", a.out,
                    "output file (library) or base name (program: OUT.vert, OUT.frag); default stdout");
    cmd->add_option("--spirv", a.spirv,
                    "also write SPIR-V (program form, glsl450): BASE.vert.spv, BASE.frag.spv");
    cmd->add_option(
           "--shading", a.shading,
           "program form: phong (per fragment), gouraud (per vertex) or flat (per face; un-indexed meshes)")
        ->check(CLI::IsMember({"phong", "gouraud", "flat"}));
    cmd->add_option("--env-samples", a.env_samples,
                    "program form, brdf materials: directions for the environment light (0: none; default: "
                    "the scene's, else 64)")
        ->check(CLI::Range(0, 32768));
    cmd->add_option(
           "--math", a.math,
           "program form: exact (the helpers that fix lobe's order of evaluation, the default) or fast "
           "(the driver's dot, length, mix, ... where the helper only fixes the order; hard cases "
           "kept); default: the scene's")
        ->check(CLI::IsMember({"exact", "fast"}));
    cmd->add_option("--env-scheme", a.env_scheme,
                    "program form, brdf materials: how those directions are chosen (docs/accuracy.md; "
                    "default: the scene's, else lobe)")
        ->check(CLI::IsMember(env_scheme_list()));
    cmd->add_flag("--no-validate", a.no_validate, "write the GLSL without validating it (debugging only)");
    cmd->add_option("--scene", a.scene,
                    "program form: specialize to this scene (lights, parameters), as lobe render does")
        ->check(CLI::ExistingFile);
    cmd->add_flag("--explain", a.explain, "with --scene: print what was simulated and removed (on stderr)");
    cmd->add_flag("--no-specialize", a.no_specialize, "with --scene: keep the generic shader (same pixels)");
    cmd->callback([&] { exit_code = run_compile(a, common); });
}

} // namespace lobe
