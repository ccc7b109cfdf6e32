#include "runtime/render/debug_nan.h"

#include <cmath>
#include <cstdio>

#include "lang/analysis/value_origin.h"
#include "lang/eval_light.h"
#include "lang/diagnostics.h"

namespace lobe {
namespace {

const char* const kGlobalNames[] = {
#define GLOBAL(id, name, type, surface_only, doc) name,
#include "lang/globals.def"
};

std::string vec3_text(const glm::vec3& c) {
    return Constant{Type::Vec3, {c.x, c.y, c.z, 0}}.to_string();
}

// "inf = 3e+38 * 20" style: the op's text name, its result and its operands.
std::string describe(const ValueOrigin& o) {
    const Inst& i = *o.inst;
    std::string s = "`" + std::string(op_name(i.op)) + "` gives " + o.result.to_string();
    if (!o.args.empty()) {
        s += " from ";
        for (size_t k = 0; k < o.args.size(); ++k) s += (k ? ", " : "") + o.args[k].to_string();
    }
    switch (i.op) {
    case Op::Const: s += " (a constant: folded at compile time from the scene's lights or parameters)"; break;
    case Op::Param: s += " (a parameter value)"; break;
    case Op::Global: s += " (a shading input)"; break;
    case Op::LightField: s += " (a light's value at the point)"; break;
    default: break;
    }
    return s;
}

std::string located(const CompiledMaterial& mat, const ValueOrigin& o, const std::string& what) {
    if (!mat.sources || !o.inst->loc.valid())
        return "  " + what + ": " + describe(o) + " (no source location: an op of the reflection equation)\n";
    Diagnostics d(*mat.sources);
    d.warning(o.inst->loc, what + ": " + describe(o));
    return d.render_to_string();
}

} // namespace

std::string debug_nan_report(const CompiledMaterial& mat, const BadSample& s, const FrameConsts& fc) {
    std::string out = "lobe: debug-nan: material '" + mat.name + "' (" + mat.shader + "): ";
    char where[96];
    if (s.pixel)
        std::snprintf(where, sizeof where, "pixel (%d, %d), sample at (%.3f, %.3f)", int(std::floor(s.x)),
                      int(std::floor(s.y)), double(s.x), double(s.y));
    else
        std::snprintf(where, sizeof where, "shading point %zu (a vertex or face, shaded before rasterizing)",
                      s.index);
    out += std::string(where) + ": colour " + vec3_text(s.color) + "\n";

    EvalInputs in;
    in.params = mat.params;
    in.globals = s.globals;
    const Constant& P = s.globals[static_cast<int>(GlobalId::P)];
    std::string lights;
    for (const LightDesc& l : fc.lights) {
        const float at[3] = {float(P.v[0]), float(P.v[1]), float(P.v[2])};
        const EvalLight e = eval_light_at(l, at, mat.math); // as the interpreter's light loop computes it
        in.lights.push_back(e);
        lights += "  light " + std::to_string(in.lights.size() - 1) +
                  " at the point: L = " + e.L.to_string() + ", colour = " + e.color.to_string() + "\n";
    }
    out += "  inputs:";
    for (int g = 0; g < kGlobalCount; ++g)
        if (s.globals[g].type != Type::Error)
            out += std::string(" ") + kGlobalNames[g] + " = " + s.globals[g].to_string();
    out += "\n" + lights;

    OriginTrace t = trace_value_origin(mat.module, in, mat.math);
    if (!t.ok) return out + "  the reference evaluator could not run this point: " + t.error + "\n";
    if (!has_nonfinite(t.value) && !has_negative(t.value))
        return out + "  the reference evaluator computes " + t.value.to_string() +
               " here, which is not bad: the interpreter and the evaluator disagree (a lobe bug; please "
               "report it with this scene)\n";
    if (t.nonfinite) out += located(mat, *t.nonfinite, "the first non-finite value");
    if (t.negative) out += located(mat, *t.negative, "the negative value starts here");
    return out;
}

} // namespace lobe
