// lobe check / ir / params: the front-end subcommands.
#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

#include "lang/driver.h"
#include "lang/ir/print.h"
#include "lang/ir/verify.h"
#include "lang/passes/passes.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/commands_accuracy.h"
#include "runtime/render/material_setup.h"
#include "runtime/cli/compile_helpers.h"

namespace lobe {
namespace {

// Floats as the shortest decimal that reads back to the same float (0.04, not 0.0399999991).
double json_number(double x) {
    return std::stod(format_number(x, false));
}

nlohmann::json constant_json(const Constant& c) {
    if (c.type == Type::Bool) return c.v[0] != 0;
    if (c.type == Type::Int) return static_cast<long long>(c.v[0]);
    if (c.type == Type::Float) return json_number(c.v[0]);
    nlohmann::json a = nlohmann::json::array();
    for (int k = 0; k < width(c.type); ++k) a.push_back(json_number(c.v[k]));
    return a;
}

} // namespace

void add_lang_commands(CLI::App& app, const CommonOptions& common, int& exit_code) {
    // ---- check ----
    auto* check = app.add_subcommand("check", "Parse and type-check lobe files (exit 0 when clean)");
    static std::vector<std::string> check_files;
    static bool werror = false;
    check->add_option("files", check_files, "lobe source files")->required()->check(CLI::ExistingFile);
    check->add_flag("--Werror", werror, "treat warnings as errors");
    static AccuracyOptions accuracy;
    add_accuracy_options(*check, accuracy);
    check->callback([&] {
        int rc = kExitOk;
        for (const auto& f : check_files) {
            Compilation comp;
            int r = load_files(comp, {f}, common, check_files);
            if (r == kExitOk && werror && comp.diagnostics().warning_count() > 0) r = kExitErrors;
            if (r == kExitOk && accuracy.enabled) r = run_accuracy(comp, f, accuracy);
            rc = std::max(rc, r);
        }
        exit_code = rc;
    });

    // ---- ir ----
    auto* ir = app.add_subcommand("ir", "Print the IR of a material, optionally after optimization passes");
    static std::string ir_file, ir_material, ir_passes, ir_out, ir_scene;
    static bool ir_no_specialize = false;
    static int opt_level = 0;
    static bool no_verify = false;
    ir->add_option("file", ir_file, "lobe source file")->required()->check(CLI::ExistingFile);
    ir->add_option("--material,-m", ir_material, "material to print (default: every material in the file)");
    auto* passes_opt =
        ir->add_option("--passes", ir_passes, "comma-separated passes to run in order (see --list-passes)");
    ir->add_option("-O", opt_level,
                   "optimization level: -O0 (none), -O1, -O2 (inline + fold/cse/dce to a fixed point)")
        ->check(CLI::Range(0, 2))
        ->excludes(passes_opt);
    ir->add_option("-o,--output", ir_out, "write to this file instead of stdout");
    ir->add_option("--scene", ir_scene,
                   "the IR `lobe render` runs for this scene: reflection equation, specialization, -O2")
        ->check(CLI::ExistingFile);
    ir->add_flag("--no-specialize", ir_no_specialize, "with --scene: the generic shader");
    ir->add_flag("--no-verify", no_verify, "skip the IR verifier between passes (debugging only)");
    ir->callback([&] {
        Compilation comp;
        if ((exit_code = load_files(comp, {ir_file}, common)) != kExitOk) return;
        std::vector<const MaterialDecl*> mats;
        if ((exit_code = select_materials(comp, ir_material, mats)) != kExitOk) return;
        if (mats.empty()) {
            std::cerr << "lobe: error: " << ir_file << " declares no material\n";
            exit_code = kExitErrors;
            return;
        }
        std::vector<std::string> passes = optimization_pipeline(opt_level);
        if (!ir_passes.empty()) {
            passes.clear();
            std::stringstream ss(ir_passes);
            for (std::string p; std::getline(ss, p, ',');) {
                if (!find_pass(p)) {
                    std::cerr << "lobe: error: unknown pass '" << p << "' (passes:";
                    for (const auto& info : pass_registry()) std::cerr << " " << info.name;
                    std::cerr << ")\n";
                    exit_code = kExitUsage;
                    return;
                }
                if (find_pass(p)->needs_scene) {
                    std::cerr << "lobe: error: pass '" << p
                              << "' needs a scene: use lobe ir --scene SCENE (specializes, then -O2)\n";
                    exit_code = kExitUsage;
                    return;
                }
                passes.push_back(p);
            }
        }
        std::string text;
        for (const MaterialDecl* m : mats) {
            Module mod = comp.lower(*m);
            if (auto errs = verify_module(mod); !errs.empty() && !no_verify) {
                std::cerr << "lobe: internal error: IR verification failed after lowering:\n";
                for (const auto& e : errs) std::cerr << "  " << e << "\n";
                exit_code = kExitInternal;
                return;
            }
            if (!ir_scene.empty()) { // what the renderer runs; the explanation as comments
                try {
                    Scene scene = load_scene(ir_scene);
                    MaterialOptions mo;
                    mo.specialize = !ir_no_specialize;
                    PreparedModule prep = prepare_for_scene(
                        mod, scene, scene_params_for(scene, ir_scene, m->name, ir_file, mod.params), mo);
                    mod = std::move(prep.module);
                    text += "; " + std::to_string(prep.ops_before) + " ops generic, " +
                            std::to_string(prep.ops_after) + " after\n";
                    for (const auto& line : prep.explain) text += "; " + line + "\n";
                } catch (const SceneError& e) {
                    std::cerr << e.what() << "\n";
                    exit_code = kExitErrors;
                    return;
                }
                passes.clear();
            }
            if (auto err = run_passes(mod, passes, !no_verify); !err.empty()) {
                std::cerr << "lobe: internal error: " << err << "\n" << print_module(mod);
                exit_code = kExitInternal;
                return;
            }
            if (!text.empty() && ir_scene.empty()) text += "\n";
            text += print_module(mod);
        }
        exit_code = write_output(ir_out, text);
    });

    // ---- params ----
    auto* params = app.add_subcommand("params", "Print the parameters of the materials in a file as JSON");
    static std::string params_file, params_material;
    params->add_option("file", params_file, "lobe source file")->required()->check(CLI::ExistingFile);
    params->add_option("--material,-m", params_material, "only this material");
    params->callback([&] {
        Compilation comp;
        if ((exit_code = load_files(comp, {params_file}, common)) != kExitOk) return;
        std::vector<const MaterialDecl*> mats;
        if ((exit_code = select_materials(comp, params_material, mats)) != kExitOk) return;
        nlohmann::ordered_json out;
        out["file"] = params_file;
        out["materials"] = nlohmann::ordered_json::array();
        for (const MaterialDecl* m : mats) {
            Module mod = comp.lower(*m);
            nlohmann::ordered_json jm;
            jm["name"] = m->name;
            jm["form"] = mod.form == MaterialForm::Brdf ? "brdf" : "surface";
            jm["params"] = nlohmann::ordered_json::array();
            for (const auto& p : mod.params) {
                nlohmann::ordered_json jp;
                jp["name"] = p.name;
                jp["type"] = p.is_color ? "color" : std::string(type_name(p.type));
                jp["default"] = constant_json(p.def);
                if (p.lo) jp["min"] = constant_json(*p.lo);
                if (p.hi) jp["max"] = constant_json(*p.hi);
                jp["doc"] = p.doc;
                jm["params"].push_back(jp);
            }
            out["materials"].push_back(jm);
        }
        exit_code = write_output("", out.dump(2) + "\n");
    });
    // ---- passes ----
    auto* passes_cmd = app.add_subcommand("passes", "List the IR passes that 'lobe ir --passes' accepts");
    passes_cmd->callback([&] {
        for (const auto& p : pass_registry()) std::cout << p.name << "\t" << p.description << "\n";
        std::cout << "-O1 = inline,promote,fold,dce; -O2 = inline,fixpoint\n";
    });
}

} // namespace lobe
