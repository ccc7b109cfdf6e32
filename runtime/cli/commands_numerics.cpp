#include "runtime/cli/commands_numerics.h"

#include <iostream>
#include <cmath>
#include <optional>

#include "lang/analysis/numerics_report.h"
#include "runtime/render/material_setup.h"
#include "runtime/scene/scene_error.h"

namespace lobe {
namespace {

// Every point the scene shades lies in the box of its meshes: widened by a thousandth of its size
// for the rounding of interpolated positions.
std::array<range::Itv, 3> scene_box(const Scene& scene) {
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const Object& o : scene.objects)
        for (const glm::vec3& p : build_mesh(o, scene).positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    std::array<range::Itv, 3> box;
    for (int k = 0; k < 3; ++k) {
        if (!(lo[k] <= hi[k])) return {range::Itv::of(0, 0), range::Itv::of(0, 0), range::Itv::of(0, 0)};
        const double pad =
            1e-3 * (hi[k] - lo[k]) + 1e-6 * std::max(std::fabs(lo[k]), std::fabs(hi[k])) + 1e-6;
        box[k] = range::Itv::of(static_cast<float>(lo[k] - pad), static_cast<float>(hi[k] + pad));
    }
    return box;
}

} // namespace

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
    std::optional<std::array<range::Itv, 3>> box;
    if (scene) {
        try {
            box = scene_box(*scene);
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
            opts.position = box;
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
