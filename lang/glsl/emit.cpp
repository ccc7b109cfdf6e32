// Assembles whole shaders around emit_function(): the #version line, the parameter and interface
// uniforms, the helpers the code uses, the material function, and (program form) main().
#include "lang/glsl/emit.h"

#include "lang/glsl/interface.h"
#include "lang/glsl/literal.h"
#include "lang/ir/verify.h"

#include <algorithm>
#include <span>

namespace lobe::glsl {
namespace {

constexpr int kGlobalOrder[] = {
    static_cast<int>(GlobalId::P), static_cast<int>(GlobalId::N),  static_cast<int>(GlobalId::Ng),
    static_cast<int>(GlobalId::V), static_cast<int>(GlobalId::UV), static_cast<int>(GlobalId::T),
    static_cast<int>(GlobalId::B),
};
const char* kGlobalNames[] = {
#define GLOBAL(id, name, type, surface_only, doc) name,
#include "lang/globals.def"
};
const Type kGlobalTypes[] = {
#define GLOBAL(id, name, type, surface_only, doc) Type::type,
#include "lang/globals.def"
};

struct Reads {
    std::array<bool, kGlobalCount> globals{};
    bool lights = false;
    bool lighting() const {
        return lights || globals[static_cast<int>(GlobalId::Ambient)] ||
               globals[static_cast<int>(GlobalId::Environment)];
    }
};

const Function& entry_of(const Module& m) {
    if (m.entry < 0 || m.entry >= static_cast<int>(m.functions.size()))
        throw EmitError("the module has no entry");
    return m.functions[m.entry];
}

Reads scan(const Function& f) {
    Reads r;
    for_each_inst(f.body, [&](const Inst& i) {
        if (i.op == Op::Global) r.globals[i.imm] = true;
        if (i.op == Op::ForeachLight) r.lights = true;
        if (i.op == Op::Call) throw EmitError("a call is left in the IR (run the inline pass first)");
    });
    return r;
}

// Comments are plain ASCII (ESSL's character set); the few symbols lobe's docs use are spelled out.
std::string ascii(std::string_view s) {
    static const std::pair<std::string_view, std::string_view> kSpell[] = {
        {"\xC2\xB7", "."},      {"\xE2\x80\x94", "-"}, {"\xE2\x80\x93", "-"}, {"\xE2\x89\xA4", "<="},
        {"\xE2\x89\xA5", ">="}, {"\xCF\x80", "pi"},    {"\xC3\x97", "x"},     {"\xE2\x86\x92", "->"}};
    std::string out;
    for (size_t k = 0; k < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[k]);
        if (c < 0x80) {
            out.push_back(c < 0x20 ? ' ' : static_cast<char>(c));
            ++k;
            continue;
        }
        bool spelled = false;
        for (auto [from, to] : kSpell)
            if (s.substr(k).starts_with(from)) {
                out += to, k += from.size(), spelled = true;
                break;
            }
        if (spelled) continue;
        out.push_back('?');
        for (++k; k < s.size() && (static_cast<unsigned char>(s[k]) & 0xC0) == 0x80; ++k) {
        }
    }
    return out;
}

std::string preamble(Target target) {
    std::string s = std::string(version_directive(target)) + "\n";
    if (target == Target::Essl300) s += "precision highp float;\nprecision highp int;\n";
    return s;
}

std::string pad(std::string s, size_t n) {
    s.resize(std::max(s.size() + 1, n), ' ');
    return s;
}

// One shader being assembled: its names, helpers and the material's uniforms.
struct Unit {
    Target target;
    NameTable names;
    HelperSet helpers;
    std::string prefix;              // the material's name, mangled
    std::string params_block;        // glsl450
    std::vector<std::string> params; // uniform of each parameter
    std::function<std::string(Span)> locate;
    MathPolicy math; // the module's: fast lets the driver's built-ins replace the order-fixing helpers

    Unit(const Module& m, const EmitOptions& o)
        : target(o.target), names(o.target), locate(o.locate), math(m.math) {
        for (std::string_view n : helper_names()) names.claim(std::string(n));
        for (std::string_view n : interface_names()) names.claim(std::string(n));
        prefix = sanitize_identifier(m.material);
        if (prefix.starts_with("gl_")) prefix.insert(0, "x");
        if (prefix.back() == '_') prefix.pop_back();
        if (prefix.empty()) prefix = "material";
    }
    // Names the material's uniforms, after the entry point has its name.
    void name_params(const Module& m) {
        params_block = names.unique(prefix + "_params");
        for (const IrParam& p : m.params) params.push_back(names.unique(prefix + "_" + p.name));
    }

    std::string params_declaration(const Module& m) const {
        if (m.params.empty()) return "";
        const bool block = target == Target::Glsl450;
        std::string s;
        if (block)
            s += "layout(std140, binding = " + std::to_string(kParamsBinding) + ") uniform " + params_block +
                 " {\n";
        for (size_t k = 0; k < m.params.size(); ++k) {
            const IrParam& p = m.params[k];
            std::string decl = std::string(glsl_type(p.type)) + " " + params[k];
            // glsl330 plain uniforms start at the default; ESSL has no uniform initializers, blocks neither.
            // An infinite default is written through uintBitsToFloat, which is no constant expression.
            const std::string def = constant_text(p.def);
            const bool initialize =
                target == Target::Glsl330 && def.find("uintBitsToFloat") == std::string::npos;
            if (initialize) decl += " = " + def;
            std::string comment = ascii(p.doc);
            if (!initialize) comment += (comment.empty() ? "" : "; ") + std::string("default ") + def;
            decl = (block ? "    " : "uniform ") + decl + ";";
            s += (comment.empty() ? decl : pad(decl, 40) + "// " + comment) + "\n";
        }
        if (block) s += "};\n";
        return s;
    }

    std::string params_doc(const Module& m) const {
        if (m.params.empty()) return "// Parameters: none.\n";
        std::string s = target == Target::Glsl450
                            ? "// Parameters: uniform block " + params_block + " (std140, binding " +
                                  std::to_string(kParamsBinding) + "), members:\n"
                            : std::string("// Parameters: uniforms\n");
        for (size_t k = 0; k < m.params.size(); ++k)
            s += "//   " + m.params[k].name + " -> " + params[k] + "\n";
        return s;
    }

    FunctionEnv env() {
        FunctionEnv e;
        e.params = params;
        e.names = &names;
        e.helpers = &helpers;
        e.locate = locate;
        e.math = math;
        // GLSL 4.00's `precise`; glsl330 and essl300 have none (docs/glsl.md)
        if (target == Target::Glsl450 && math != MathPolicy::Fast) e.precise = "precise ";
        return e;
    }
};

std::string form_name(const Module& m) {
    if (m.form == MaterialForm::Brdf) return "brdf form";
    // wrap_brdf's entry (lang/passes/reflection.h)
    if (m.functions[m.entry].name == "reflect") return "brdf form, in the reflection equation";
    return "surface form";
}

std::string banner(const Module& m, Target target, std::string_view what) {
    return "// lobe material '" + ascii(m.material) + "' (" + form_name(m) + "): " + std::string(what) +
           " for " + std::string(target_name(target)) +
           ". Generated by `lobe compile`; docs/glsl.md describes it.\n";
}

// The entry's parameters for the globals it reads (in the fixed order P N Ng V uv T B), with their
// GLSL names filled into `env`. For the brdf form, N and V are the function's own arguments.
std::vector<std::string> global_parameters(const Reads& reads, bool brdf, FunctionEnv& env,
                                           std::vector<int>* ids = nullptr) {
    std::vector<std::string> params;
    for (int g : kGlobalOrder) {
        const bool read = reads.globals[g] || (g == static_cast<int>(GlobalId::P) && reads.lights);
        if (brdf && (g == static_cast<int>(GlobalId::N) || g == static_cast<int>(GlobalId::V))) continue;
        if (!read) continue;
        env.globals[g] = kGlobalNames[g];
        if (ids) ids->push_back(g);
        params.push_back(std::string(glsl_type(kGlobalTypes[g])) + " " + kGlobalNames[g]);
    }
    if (reads.lights) env.light_point = "P";
    env.globals[static_cast<int>(GlobalId::Ambient)] = "u_ambient";
    env.globals[static_cast<int>(GlobalId::Environment)] = "u_environment";
    return params;
}

std::string join(const std::vector<std::string>& v, std::string_view sep) {
    std::string s;
    for (size_t k = 0; k < v.size(); ++k) s += (k ? std::string(sep) : "") + v[k];
    return s;
}

// The material's function for a surface-form module: `vec3 <prefix>_surface(<globals>)`.
struct SurfaceFunction {
    std::string name, signature, text;
    std::vector<int> inputs; // GlobalId of each parameter
};

SurfaceFunction surface_function(const Module& m, Unit& u, const std::string& name) {
    const Function& f = entry_of(m);
    const Reads reads = scan(f);
    FunctionEnv env = u.env();
    SurfaceFunction sf;
    sf.name = name;
    std::vector<std::string> params = global_parameters(reads, false, env, &sf.inputs);
    sf.signature = "vec3 " + name + "(" + join(params, ", ") + ")";
    sf.text = emit_function(f, sf.signature, env);
    return sf;
}

std::string call_with(const SurfaceFunction& sf) {
    std::vector<std::string> args;
    for (int g : sf.inputs) args.push_back(kGlobalNames[g]);
    return sf.name + "(" + join(args, ", ") + ")";
}

// gl_Position as glm computes mat4 * vec4(p, 1): (m0 x + m1 y) + (m2 z + m3), so that a CPU rasterizer
// using glm gets bit-identical clip coordinates (llvmpipe does not reassociate or contract).
std::string clip_position(std::string_view p) {
    const std::string s(p);
    return "gl_Position = (u_view_proj[0] * " + s + ".x + u_view_proj[1] * " + s +
           ".y) + (u_view_proj[2] * " + s + ".z + u_view_proj[3]);";
}

struct Varying {
    const char* type;
    const char* name;
};
constexpr Varying kPhongVaryings[] = {
    {"vec3", "v_position"}, {"vec3", "v_normal"}, {"vec2", "v_uv"}, {"vec4", "v_tangent"}};
constexpr Varying kGouraudVaryings[] = {{"vec3", "v_color"}};

std::string varyings(Target target, const char* dir, std::span<const Varying> v) {
    std::string s;
    for (size_t k = 0; k < v.size(); ++k) {
        // ARB_gl_spirv needs locations; glsl330 and ESSL 3.00 have none for varyings (matched by name)
        if (target == Target::Glsl450) s += "layout(location = " + std::to_string(k) + ") ";
        s += std::string(dir) + " " + v[k].type + " " + v[k].name + ";\n";
    }
    return s;
}

std::string attributes(bool flat) {
    std::string s =
        "layout(location = 0) in vec3 a_position; // world space\n"
        "layout(location = 1) in vec3 a_normal;   // world space\n"
        "layout(location = 2) in vec2 a_uv;       // 0 when the mesh has none\n"
        "layout(location = 3) in vec4 a_tangent;  // xyz + handedness w; w = 0 when the mesh has none\n";
    if (flat)
        s += "layout(location = 4) in vec3 a_shade_position; // flat shading: the face's centroid\n"
             "layout(location = 5) in vec3 a_shade_normal;   // flat shading: the face's unit normal\n";
    return s;
}

// Statements that set the shading globals `sf` reads, at a vertex (Gouraud), a face (flat) or a
// fragment (Phong).
std::string shading_globals(const SurfaceFunction& sf, HelperSet& helpers, bool per_vertex, bool flat) {
    auto reads = [&](GlobalId g) {
        return std::find(sf.inputs.begin(), sf.inputs.end(), static_cast<int>(g)) != sf.inputs.end();
    };
    const bool frame = reads(GlobalId::T) || reads(GlobalId::B);
    std::string s;
    helpers.use("lobe_normalize", 3);
    if (per_vertex) {
        // runtime/render/object_draw.cpp, Gouraud: N turned toward the viewer at the vertex, Ng = N;
        // flat: the same at the face's centroid with the face normal
        helpers.use("lobe_dot", 3);
        const std::string p = flat ? "a_shade_position" : "a_position",
                          n = flat ? "a_shade_normal" : "a_normal";
        s += "    vec3 P = " + p +
             ";\n"
             "    vec3 V = u_ortho != 0 ? u_view_dir : lobe_normalize(u_eye - P);\n"
             "    vec3 N = lobe_dot(" +
             n + ", V) < 0.0 ? -" + n + " : " + n + ";\n";
        if (reads(GlobalId::Ng)) s += "    vec3 Ng = N;\n";
        if (reads(GlobalId::UV)) s += "    vec2 uv = a_uv;\n";
    } else {
        // Phong: the interpolated normal, renormalized and turned toward the viewer (two-sided)
        s += "    vec3 P = v_position;\n"
             "    vec3 N = lobe_normalize(v_normal);\n"
             "    if (!gl_FrontFacing) N = -N;\n"
             "    vec3 V = u_ortho != 0 ? u_view_dir : lobe_normalize(u_eye - P);\n";
        if (reads(GlobalId::Ng)) {
            // The face normal from the derivatives of P (meshes stay indexed: a flat varying would be the
            // provoking vertex's); it points toward the viewer already, the test keeps it so at grazing.
            helpers.use("lobe_cross", 3);
            helpers.use("lobe_dot", 3);
            s += "    vec3 Ng = lobe_normalize(lobe_cross(dFdx(P), dFdy(P)));\n"
                 "    if (lobe_dot(Ng, V) < 0.0) Ng = -Ng;\n";
        }
        if (reads(GlobalId::UV)) s += "    vec2 uv = v_uv;\n";
    }
    if (frame) {
        helpers.use("lobe_tangent_frame");
        s += "    vec3 T;\n    vec3 B;\n";
        s += std::string("    lobe_tangent_frame(N, ") + (per_vertex ? "a_tangent" : "v_tangent") +
             ", T, B);\n";
    }
    return s;
}

} // namespace

LibraryShader emit_library(const Module& m, const EmitOptions& options) {
    Unit u(m, options);
    const bool brdf = m.form == MaterialForm::Brdf;
    LibraryShader out;
    out.entry = u.names.unique(u.prefix + (brdf ? "_brdf" : "_surface"));
    u.name_params(m);
    out.param_uniforms = u.params;

    const Function& f = entry_of(m);
    const Reads reads = scan(f);
    std::string function, doc;
    std::vector<std::string> check_args; // for validation_main
    if (brdf) {
        if (f.arg_count() != 3) throw EmitError("a brdf entry takes (L, V, N)");
        FunctionEnv env = u.env();
        env.args = {"L", "V", "N"};
        env.globals[static_cast<int>(GlobalId::N)] = "N";
        env.globals[static_cast<int>(GlobalId::V)] = "V";
        std::vector<std::string> params = {"vec3 L", "vec3 V", "vec3 N"};
        std::vector<int> ids;
        for (const std::string& p : global_parameters(reads, true, env, &ids)) params.push_back(p);
        check_args.assign(3, "vec3");
        for (int g : ids) check_args.push_back(std::string(glsl_type(kGlobalTypes[g])));
        // the brdf form reads no lights and no ambient (sema): those stay unavailable
        env.globals[static_cast<int>(GlobalId::Ambient)].clear();
        env.globals[static_cast<int>(GlobalId::Environment)].clear();
        env.light_point.clear();
        out.signature = "vec3 " + out.entry + "(" + join(params, ", ") + ")";
        function = emit_function(f, out.signature, env);
        doc =
            "//   f(L, V) in 1/sr for unit vectors L (toward the light), V (toward the eye) and N (the\n"
            "//   shading normal); the renderer multiplies by the light's radiance and max(dot(N, L), 0).\n";
        if (params.size() > 3)
            doc += "//   P, Ng, uv, T, B: the shading globals the material also reads (docs/language.md).\n";
    } else {
        SurfaceFunction sf = surface_function(m, u, out.entry);
        for (int g : sf.inputs) check_args.push_back(std::string(glsl_type(kGlobalTypes[g])));
        out.signature = sf.signature;
        function = sf.text;
        doc = "//   the outgoing radiance at a point, from the shading globals it reads (P, N, Ng, V, uv, T, "
              "B:\n"
              "//   docs/language.md)";
        doc += reads.lighting() ? " and the lighting uniforms below.\n" : ".\n";
    }
    std::string text = preamble(options.target);
    text += banner(m, options.target, "library");
    text += "// Entry point:\n//   " + out.signature + "\n" + doc;
    text += u.params_doc(m);
    text += "\n";
    if (!m.params.empty()) text += u.params_declaration(m) + "\n";
    if (!brdf && reads.lighting()) text += lighting_uniforms(options.target) + "\n";
    const std::string helpers = u.helpers.definitions();
    if (!helpers.empty()) text += helpers + "\n";
    text += function;
    out.text = std::move(text);

    // A fragment main() that calls the entry with values no compiler can fold.
    std::vector<std::string> args;
    for (const std::string& type : check_args)
        args.push_back(type == "vec2" ? "gl_FragCoord.xy" : "gl_FragCoord.xyz");
    out.validation_main = "\nlayout(location = 0) out vec4 lobe_check_color;\nvoid main() {\n"
                          "    lobe_check_color = vec4(" +
                          out.entry + "(" + join(args, ", ") + "), 1.0);\n}\n";
    return out;
}

ProgramShaders emit_program(const Module& m, const EmitOptions& options, Shading shading) {
    if (m.form != MaterialForm::Surface)
        throw EmitError("the program form needs a surface-form module (wrap a brdf with program_module)");
    Unit u(m, options);
    const std::string entry = u.names.unique(u.prefix + "_surface");
    u.name_params(m);
    SurfaceFunction sf = surface_function(m, u, entry);
    const bool flat = shading == Shading::Flat;
    const bool gouraud = shading == Shading::Gouraud || flat; // per vertex (or per face, on every vertex)
    const std::string main_globals = shading_globals(sf, u.helpers, gouraud, flat);
    const std::string helpers = u.helpers.definitions();
    const Target t = options.target;
    const std::string rate = flat      ? "flat shading (the material per face)"
                             : gouraud ? "Gouraud shading (the material per vertex)"
                                       : "Phong shading (the material per fragment)";

    std::string material_part;
    if (!m.params.empty()) material_part += u.params_declaration(m) + "\n";
    material_part += lighting_uniforms(t) + "\n";

    ProgramShaders out;
    out.param_uniforms = u.params;
    std::string& vs = out.vertex;
    vs = preamble(t) + banner(m, t, "vertex shader, " + rate);
    vs += "// The program interface (attributes, uniforms) is described in docs/glsl.md.\n\n";
    vs += attributes(flat) + "\n";
    if (gouraud) vs += u.params_doc(m) + material_part;
    vs += view_uniforms(t) + "\n";
    vs += gouraud ? varyings(t, flat ? "flat out" : "out", kGouraudVaryings)
                  : varyings(t, "out", kPhongVaryings);
    if (gouraud) {
        vs += "\n";
        if (!helpers.empty()) vs += helpers + "\n";
        vs += sf.text + "\nvoid main() {\n" + main_globals + "    v_color = " + call_with(sf) + ";\n";
    } else {
        vs += "\nvoid main() {\n"
              "    v_position = a_position;\n    v_normal = a_normal;\n    v_uv = a_uv;\n    v_tangent = "
              "a_tangent;\n";
    }
    vs += "    // glm's association of mat4 * vec4(p, 1.0): the CPU rasterizer gets the same clip "
          "coordinates\n";
    vs += "    " + clip_position("a_position") + "\n}\n";

    std::string& fs = out.fragment;
    fs = preamble(t) + banner(m, t, "fragment shader, " + rate);
    if (gouraud) {
        fs += "\n" + varyings(t, flat ? "flat in" : "in", kGouraudVaryings);
        fs += "layout(location = 0) out vec4 o_color; // linear RGB, alpha 1\n\n";
        fs += "void main() {\n    o_color = vec4(v_color, 1.0);\n}\n";
        return out;
    }
    fs += "// Entry point: " + sf.signature + "\n" + u.params_doc(m) + "\n";
    fs += material_part;
    fs += view_uniforms(t) + "\n";
    fs += varyings(t, "in", kPhongVaryings);
    fs += "layout(location = 0) out vec4 o_color; // linear RGB, alpha 1\n\n";
    if (!helpers.empty()) fs += helpers + "\n";
    fs +=
        sf.text + "\nvoid main() {\n" + main_globals + "    o_color = vec4(" + call_with(sf) + ", 1.0);\n}\n";
    return out;
}

} // namespace lobe::glsl
