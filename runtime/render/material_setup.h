// From a scene's material reference to a program the interpreter runs: compile the lobe source
// (a stdlib name or a file), check and bind the scene's parameter values, wrap a brdf-form
// material in the reflection equation, optimize, and compile to the batched interpreter.
#pragma once
#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "lang/ir/ir.h"
#include "lang/pipeline.h"
#include "runtime/interp/bytecode.h"
#include "runtime/scene/scene.h"

namespace lobe {

struct MaterialOptions {
    int env_samples = kDefaultEnvSamples;     // directions for the environment integral (brdf form)
    EnvScheme env_scheme = kDefaultEnvScheme; // and how they are chosen
    int opt_level = 2;
    bool specialize = true;              // compile against the scene (lang/passes/specialize.h)
    MathPolicy math = MathPolicy::Exact; // the arithmetic both the folder and the interpreter use
    bool keep_sources = false;           // keep the source text for locations (--debug-nan)
};

struct CompiledMaterial {
    std::string name;   // the scene's key
    std::string shader; // the lobe material's name
    Module module;      // after wrapping and optimization (what both back ends run)
    std::vector<Constant> params;
    interp::Bytecode program;
    MathPolicy math = MathPolicy::Exact;          // what the program's frames run in
    int ops_before = 0, ops_after = 0;            // generic (inlined) and final instruction counts
    std::vector<std::string> explain;             // what was kept and removed, for --explain
    std::shared_ptr<const SourceManager> sources; // module.loc's files; MaterialOptions::keep_sources
};

// The material pipeline (lang/pipeline.h) for this scene: the reflection equation's terms for the
// scene's light kinds, specialization to the scene (unless opts.specialize is off), -O2.
PreparedModule prepare_for_scene(Module m, const Scene& scene, const std::vector<Constant>& params,
                                 const MaterialOptions& opts);

// The parameter values `scene` gives the material `name` declared in `file` (the first scene material
// whose shader is that stdlib name or that file), else the defaults. Throws SceneError for bad values.
std::vector<Constant> scene_params_for(const Scene& scene, const std::string& scene_name,
                                       const std::string& name, const std::filesystem::path& file,
                                       const std::vector<IrParam>& params);

// Throws SceneError (bad parameter values, unknown material) with a message naming the JSON path;
// lobe compile errors are rendered to `diag` and reported as a SceneError too.
CompiledMaterial compile_material(const Scene& scene, const std::string& key, const MaterialRef& ref,
                                  const MaterialOptions& opts, std::ostream& diag);

// Every material the scene's objects use, compiled once each (keyed by the scene's material name).
// SceneErrors are prefixed with `scene_name`.
std::map<std::string, CompiledMaterial> compile_scene_materials(const Scene& scene,
                                                                const std::string& scene_name,
                                                                const MaterialOptions& opts,
                                                                std::ostream& diag);

// The rest of compile_material for a material already lowered, with its parameter values bound
// (`lobe plot` loads its material through the CLI's loader and binds --set values itself).
CompiledMaterial compile_bound_material(const std::string& key, Module m, std::vector<Constant> params,
                                        const Scene& scene, const MaterialOptions& opts);

// Binds `value` to the parameter `name` of `material` (declared as `params`) in out[index]: an empty
// string, else why not (no such parameter, with a "did you mean" and the list; a bad value or range).
std::string bind_named_param(const std::string& material, const std::vector<IrParam>& params,
                             const std::string& name, const nlohmann::json& value,
                             std::vector<Constant>& out);

// Converts a scene JSON value to a constant of the parameter's type, checking the range.
// Returns an error message (empty when fine).
std::string bind_param(const IrParam& p, const nlohmann::json& value, Constant& out);

} // namespace lobe
