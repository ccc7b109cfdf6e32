#include "runtime/cli/commands_numerics.h"

#include <iostream>
#include <optional>

#include "lang/analysis/numerics_report.h"
#include "runtime/render/material_setup.h"
#include "runtime/scene/scene_error.h"

namespace lobe {

int check_numerics_of(const Compilation& comp, const std::string& file, const std::string& scene_path,
                      const CommonOptions& common, bool werror) {
    std::optional<Scene> scene;
    if (!scene_path.empty()) {
        try {
            scene = load_scene(scene_path);
        } catch (const SceneError& e) {
            std::cerr << e.what() << "\n";
            return kExitErrors;
        }
    }
    int rc = kExitOk;
    for (const MaterialDecl* decl : comp.user_materials()) {
        const MathPolicy math = scene ? scene->quality.math : MathPolicy::Exact;
        Module mod = comp.lower(*decl, math);
        NumericsOptions opts;
        if (scene) { // what `lobe render` runs for this scene (as `lobe ir --scene` prints it)
            try {
                MaterialOptions mo;
                mo.env_samples = scene->quality.env_samples;
                mo.env_scheme = scene->quality.env_scheme;
                mo.math = math;
                mod = prepare_for_scene(
                          mod, *scene, scene_params_for(*scene, scene_path, decl->name, file, mod.params), mo)
                          .module;
            } catch (const SceneError& e) {
                std::cerr << e.what() << "\n";
                return kExitErrors;
            } catch (const std::runtime_error& e) { // the loop budget
                std::cerr << "lobe: error: " << e.what() << "\n";
                return kExitErrors;
            }
            opts.prepared = true;
            opts.scene_name = scene_path;
        }
        const NumericsCheck check = check_numerics(mod, opts);
        Diagnostics diags(comp.sources());
        for (const Diagnostic& w : check.warnings) diags.warning(w.span, w.message).notes = w.notes;
        diags.render(std::cout, common.color);
        std::cout << check.summary() << "\n";
        if (!check.analysed) rc = std::max(rc, static_cast<int>(kExitInternal));
        if (!check.proven && werror) rc = std::max(rc, static_cast<int>(kExitErrors));
    }
    return rc;
}

} // namespace lobe
