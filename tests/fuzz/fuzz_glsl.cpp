// libFuzzer target: any bytes as a lobe source file; for each material the front end accepts, the
// GLSL that `lobe compile` writes (library form, and the program form's vertex and fragment shaders)
// for glsl450, glsl330 or essl300 (by the input's size), each checked by glslang in-process. An accepted
// program whose GLSL glslang rejects, or that the emitter cannot write, is a finding (issue 11): lobe
// promises GLSL that is always valid. A material beyond the loop budget is refused, as by `lobe compile`.
#include <stdexcept>

#include "lang/glsl/check.h"
#include "lang/glsl/emit.h"
#include "lang/pipeline.h"
#include "tests/fuzz/fuzz_front_end.h"

namespace {

using namespace lobe;

void check(const std::string& text, glsl::Stage stage, glsl::Target target, const std::string& what) {
    glsl::ShaderCheck c = glsl::check_shader(text, stage, target, what);
    if (!c.ok) fuzz::finding("glslang rejects the " + what + ":\n" + c.report);
}

void compile_material(const Compilation& comp, const MaterialDecl& mat, size_t size) {
    const Module lowered = comp.lower(mat);
    std::string err;
    const Module lib = library_module(lowered, &err);
    if (!err.empty()) fuzz::finding("library_module: " + err);
    const Module prog = program_module(lowered, ReflectionOptions{}, &err);
    if (!err.empty()) fuzz::finding("program_module: " + err);
    try {
        check_loop_budget(prog, mat.name);
    } catch (const std::runtime_error&) {
        return; // `lobe compile` refuses it with this error
    }
    // one target per input, by its size (glslang is most of the time an input takes)
    const glsl::Target targets[] = {glsl::Target::Glsl450, glsl::Target::Glsl330, glsl::Target::Essl300};
    for (glsl::Target target : {targets[size % 3]}) {
        glsl::EmitOptions opts;
        opts.target = target;
        const std::string t(glsl::target_name(target));
        try {
            glsl::LibraryShader l = glsl::emit_library(lib, opts);
            check(l.text + l.validation_main, glsl::Stage::Fragment, target,
                  t + " library of '" + mat.name + "'");
            glsl::ProgramShaders p = glsl::emit_program(prog, opts);
            check(p.vertex, glsl::Stage::Vertex, target, t + " vertex shader of '" + mat.name + "'");
            check(p.fragment, glsl::Stage::Fragment, target, t + " fragment shader of '" + mat.name + "'");
        } catch (const glsl::EmitError& e) {
            fuzz::finding("cannot emit " + t + " for '" + mat.name + "': " + e.what());
        }
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::unique_ptr<Compilation> comp = fuzz::compile(data, size);
    if (!comp) return 0;
    for (const MaterialDecl* m : comp->user_materials()) compile_material(*comp, *m, size);
    return 0;
}
