#include "runtime/render/material_setup.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <ostream>
#include <sstream>

#include "lang/driver.h"
#include "lang/pipeline.h"
#include "stdlib/stdlib_sources.h"

namespace lobe {
std::string bind_param(const IrParam& p, const nlohmann::json& value, Constant& out) {
    const int n = width(p.type);
    out = Constant{p.type, {}};
    std::string want = p.type == Type::Bool    ? "true or false"
                       : p.type == Type::Int   ? "an integer"
                       : p.type == Type::Float ? "a number"
                                               : "an array of " + std::to_string(n) + " numbers";
    if (p.type == Type::Bool) {
        if (!value.is_boolean()) return "expected " + want;
        out.v[0] = value.get<bool>() ? 1 : 0;
        return {};
    }
    std::vector<double> vals;
    if (n == 1) {
        if (!value.is_number()) return "expected " + want;
        vals.push_back(value.get<double>());
    } else {
        if (!value.is_array() || static_cast<int>(value.size()) != n)
            return "expected " + want + (value.is_number() ? " (write [x, x, x] for a grey)" : "");
        for (const auto& x : value) {
            if (!x.is_number()) return "expected " + want;
            vals.push_back(x.get<double>());
        }
    }
    for (int k = 0; k < n; ++k) {
        double v = vals[k];
        if (!std::isfinite(v)) return "value is not finite";
        if (p.type == Type::Int && (v != std::floor(v) || std::fabs(v) > 2147483647.0))
            return "expected " + want;
        // the bounds are the declared ones rounded to float, as the value will be: a scene value
        // written like the bound (0.001 against `in [0.001, 1]`) is the bound
        const double bound_v = p.type == Type::Int ? v : static_cast<double>(static_cast<float>(v));
        if ((p.lo && bound_v < p.lo->v[0]) || (p.hi && bound_v > p.hi->v[0]))
            return format_number(v, false) + " is outside the range [" + p.lo->to_string() + ", " +
                   p.hi->to_string() + "]";
        if (p.type != Type::Int && !std::isfinite(static_cast<float>(v)))
            return format_number(v, false) + " does not fit in a 32-bit float (the largest is 3.40282347e38)";
        out.v[k] = p.type == Type::Int ? v : static_cast<float>(v);
    }
    return {};
}

PreparedModule prepare_for_scene(Module m, const Scene& scene, const std::vector<Constant>& params,
                                 const MaterialOptions& opts) {
    // the reflection equation's terms for the light kinds the scene has (the others are zero)
    PipelineOptions po;
    po.reflection = {false, false, 0};
    SceneFacts facts;
    for (const auto& p : params) facts.params.push_back(p);
    glm::vec3 ambient(0.0f), env(0.0f);
    for (const auto& l : scene.lights) {
        if (l.type == LightType::Ambient) {
            po.reflection.ambient = true;
            ambient += l.radiance();
        } else if (l.type == LightType::Environment) {
            po.reflection.env_samples = opts.env_samples;
            po.reflection.env_scheme = opts.env_scheme;
            env += l.radiance();
        } else {
            po.reflection.lights = true;
            facts.lights.push_back(l.desc());
        }
    }
    facts.ambient = Constant{Type::Vec3, {ambient.x, ambient.y, ambient.z, 0}};
    facts.environment = Constant{Type::Vec3, {env.x, env.y, env.z, 0}};
    po.opt_level = opts.opt_level;
    if (opts.specialize) po.scene = std::move(facts);
    po.math = opts.math;
    po.clamp_negative = scene.clamp_negative;
    PreparedModule prep = prepare_material(std::move(m), po);
    check_loop_budget(prep.module, "material '" + prep.module.material + "'"); // both back ends alike
    return prep;
}

std::vector<Constant> scene_params_for(const Scene& scene, const std::string& scene_name,
                                       const std::string& name, const std::filesystem::path& file,
                                       const std::vector<IrParam>& params) {
    std::vector<Constant> out;
    for (const auto& p : params) out.push_back(p.def);
    std::error_code ec;
    for (const auto& [key, ref] : scene.materials) {
        bool same = ref.is_stdlib() ? ref.stdlib == name
                                    : std::filesystem::weakly_canonical(ref.file, ec) ==
                                          std::filesystem::weakly_canonical(file, ec);
        if (!same) continue;
        for (const auto& [pname, value] : ref.params.items())
            for (size_t k = 0; k < params.size(); ++k)
                if (params[k].name == pname) {
                    std::string err = bind_param(params[k], value, out[k]);
                    if (!err.empty())
                        throw SceneError(scene_name + ": error: /materials/" + key + "/params/" + pname +
                                         ": " + err);
                }
        break;
    }
    return out;
}

std::string bind_named_param(const std::string& material, const std::vector<IrParam>& params,
                             const std::string& name, const nlohmann::json& value,
                             std::vector<Constant>& out) {
    auto it = std::find_if(params.begin(), params.end(), [&](const IrParam& p) { return p.name == name; });
    if (it == params.end()) {
        std::vector<std::string> names;
        for (const auto& p : params) names.push_back(p.name);
        std::string best = closest_match(name, names);
        std::string list;
        for (const auto& nm : names) list += (list.empty() ? "" : ", ") + nm;
        return "material '" + material + "' has no parameter '" + name + "'" +
               (best.empty() ? "" : "; did you mean '" + best + "'?") +
               " (parameters: " + (list.empty() ? "none" : list) + ")";
    }
    Constant c;
    std::string err = bind_param(*it, value, c);
    if (!err.empty())
        return err + " (parameter '" + name + "' of material '" + material + "' is " +
               std::string(type_name(it->type)) + ")";
    out.at(static_cast<size_t>(it - params.begin())) = c;
    return {};
}

CompiledMaterial compile_bound_material(const std::string& key, Module m, std::vector<Constant> params,
                                        const Scene& scene, const MaterialOptions& opts) {
    CompiledMaterial out;
    out.name = key;
    out.shader = m.material;
    out.params = std::move(params);
    PreparedModule prep = prepare_for_scene(std::move(m), scene, out.params, opts);
    out.ops_before = prep.ops_before;
    out.ops_after = prep.ops_after;
    out.explain = std::move(prep.explain);
    out.program = interp::compile(prep.module, out.params);
    out.math = opts.math;
    out.module = std::move(prep.module);
    return out;
}

CompiledMaterial compile_material(const Scene& scene, const std::string& key, const MaterialRef& ref,
                                  const MaterialOptions& opts, std::ostream& diag) {
    const std::string where = "/materials/" + key;
    std::vector<SourceInput> stdlib;
    for (const auto& s : stdlib_sources()) stdlib.push_back({s.name, s.text});
    std::vector<SourceInput> user;
    if (!ref.is_stdlib()) {
        std::ifstream in(ref.file);
        if (!in) throw SceneError("error: " + where + "/shader: cannot read '" + ref.file.string() + "'");
        std::ostringstream s;
        s << in.rdbuf();
        std::error_code ec;
        auto rel = std::filesystem::relative(ref.file, std::filesystem::current_path(), ec);
        user.push_back({ec || rel.empty() ? ref.file.string() : rel.string(), s.str()});
    }
    Compilation comp;
    bool ok = comp.load(user, stdlib);
    comp.diagnostics().render(diag);
    if (!ok) throw SceneError("error: " + where + "/shader: the material does not compile");
    const MaterialDecl* decl = nullptr;
    if (ref.is_stdlib()) {
        decl = comp.find_material(ref.stdlib);
        if (!decl) {
            std::string best = closest_match(ref.stdlib, comp.material_names());
            throw SceneError("error: " + where + "/shader: no stdlib material named '" + ref.stdlib + "'" +
                             (best.empty() ? "" : "; did you mean '" + best + "'?"));
        }
    } else {
        auto mats = comp.user_materials();
        if (mats.empty())
            throw SceneError("error: " + where + "/shader: '" + ref.file.string() + "' declares no material");
        decl = mats.front();
    }
    Module m = comp.lower(*decl, opts.math); // literals at the precision the policy computes in

    // scene parameter values, checked against the declarations
    std::vector<Constant> params;
    params.reserve(m.params.size());
    for (const auto& p : m.params) params.push_back(p.def);
    for (const auto& [pname, value] : ref.params.items()) {
        std::string err = bind_named_param(decl->name, m.params, pname, value, params);
        if (!err.empty()) throw SceneError("error: " + where + "/params/" + pname + ": " + err);
    }
    CompiledMaterial out = compile_bound_material(key, std::move(m), std::move(params), scene, opts);
    if (opts.keep_sources) out.sources = std::make_shared<const SourceManager>(comp.sources());
    return out;
}

std::map<std::string, CompiledMaterial> compile_scene_materials(const Scene& scene,
                                                                const std::string& scene_name,
                                                                const MaterialOptions& opts,
                                                                std::ostream& diag) {
    std::map<std::string, CompiledMaterial> mats;
    for (const auto& obj : scene.objects) {
        if (mats.count(obj.material)) continue;
        try {
            mats.emplace(obj.material,
                         compile_material(scene, obj.material, scene.materials.at(obj.material), opts, diag));
        } catch (const SceneError& e) {
            throw SceneError(scene_name + ": " + e.what());
        }
    }
    return mats;
}

} // namespace lobe
