// Every stdlib and example material, for every target, in every form (library; program with Phong and
// Gouraud shading): glslang validates each shader, Mesa compiles it (and links the programs), and the
// glsl450 programs give SPIR-V that SPIRV-Tools (in-process and spirv-val) accepts and Mesa links.
#include "lang/pipeline.h"
#include "lang/glsl/check.h"
#include "lang/glsl/emit.h"
#include "lang/glsl/spirv_check.h"
#include "lang/glsl/validate.h"
#include "runtime/gl/shader_program.h"
#include "tests/gl/emit_util.h"
#include "tests/gl/gl_test_util.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace lobe::test {
namespace {

using glsl::Stage;
using glsl::Target;
constexpr Target kTargets[] = {Target::Glsl450, Target::Glsl330, Target::Essl300};

struct Material {
    std::string file, name;
    Module lowered;
};

std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every material of stdlib/*.lobe and examples/materials/*.lobe.
std::vector<Material> all_materials() {
    std::vector<Material> out;
    std::vector<std::filesystem::path> files;
    for (const char* dir : {"stdlib", "examples/materials"})
        for (const auto& e :
             std::filesystem::directory_iterator(std::filesystem::path(LOBE_SOURCE_DIR) / dir))
            if (e.path().extension() == ".lobe") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
        Compilation comp;
        EXPECT_TRUE(comp.load({{f.filename().string(), read_text(f)}}, stdlib_inputs())) << f;
        for (const MaterialDecl* m : comp.user_materials())
            out.push_back({f.filename().string(), m->name, comp.lower(*m)});
    }
    return out;
}

int spirv_val(const std::vector<uint32_t>& words, const std::string& name) {
    const std::string path =
        (std::filesystem::temp_directory_path() / ("lobe_emit_" + name + ".spv")).string();
    {
        std::ofstream out(path, std::ios::binary);
        out.write(reinterpret_cast<const char*>(words.data()), std::streamsize(words.size() * 4));
    }
    const std::string cmd =
        std::string(LOBE_SPIRV_VAL) + " --target-env opengl4.5 " + path + " > /dev/null 2>&1";
    const int rc = std::system(cmd.c_str());
    std::filesystem::remove(path);
    return rc;
}

TEST(GlEmitValidate, EveryMaterialEveryTargetEveryForm) {
    ASSERT_TRUE(gl::test::require_context());
    ASSERT_TRUE(std::string(LOBE_SPIRV_VAL).size() > 0) << "spirv-val not found (package spirv-tools)";
    const std::vector<Material> mats = all_materials();
    ASSERT_GE(mats.size(), 11u); // 6 stdlib + 5 examples
    int shaders = 0, spirv = 0;
    for (const Material& mat : mats) {
        std::string error;
        const Module lib_module = library_module(mat.lowered, &error);
        const Module prog_module = program_module(mat.lowered, {true, true, 16}, &error);
        ASSERT_TRUE(error.empty()) << error;
        for (Target t : kTargets) {
            const std::string where =
                mat.name + " (" + mat.file + ") for " + std::string(glsl::target_name(t));
            SCOPED_TRACE(where);
            // library: with a main() that calls the entry point
            const glsl::LibraryShader lib = glsl::emit_library(lib_module, {t, {}});
            const std::string lib_source = lib.text + lib.validation_main;
            glsl::ShaderCheck c = glsl::check_shader(lib_source, Stage::Fragment, t, mat.name + ".glsl");
            EXPECT_TRUE(c.ok) << c.report;
            std::string log;
            EXPECT_TRUE(gl::ShaderProgram::compiles(gl::ShaderStage::Fragment, lib_source, &log))
                << log << lib_source;
            ++shaders;
            for (glsl::Shading shading : {glsl::Shading::Phong, glsl::Shading::Gouraud}) {
                const glsl::ProgramShaders p = glsl::emit_program(prog_module, {t, {}}, shading);
                for (auto [stage, text] :
                     {std::pair{Stage::Vertex, &p.vertex}, std::pair{Stage::Fragment, &p.fragment}}) {
                    glsl::ShaderCheck pc = glsl::check_shader(*text, stage, t, mat.name);
                    EXPECT_TRUE(pc.ok) << pc.report;
                    ++shaders;
                }
                const gl::ShaderProgram linked = gl::ShaderProgram::from_source(p.vertex, p.fragment);
                EXPECT_TRUE(linked.ok()) << linked.log() << "\n" << p.vertex << p.fragment;
                if (t != Target::Glsl450) continue;
                std::vector<uint32_t> words[2];
                for (auto [k, stage, text] :
                     {std::tuple{0, Stage::Vertex, &p.vertex}, std::tuple{1, Stage::Fragment, &p.fragment}}) {
                    glsl::SpirvResult spv = glsl::to_spirv(*text, stage, t, mat.name);
                    ASSERT_TRUE(spv.ok) << spv.log;
                    EXPECT_TRUE(glsl::validate_spirv(spv.words).ok);
                    EXPECT_EQ(spirv_val(spv.words, mat.name + std::to_string(k)), 0);
                    words[k] = std::move(spv.words);
                    ++spirv;
                }
                const gl::ShaderProgram from_spirv = gl::ShaderProgram::from_spirv(words[0], words[1]);
                EXPECT_TRUE(from_spirv.ok()) << from_spirv.log();
            }
        }
    }
    std::printf("validated %d GLSL shaders (glslang + Mesa) and %d SPIR-V modules for %zu materials\n",
                shaders, spirv, mats.size());
}

// The same module gives the same bytes (names, helper order, temporaries), for every target and form.
TEST(GlEmitValidate, OutputIsDeterministic) {
    for (const Material& mat : all_materials()) {
        std::string error;
        const Module lib_module = library_module(mat.lowered, &error);
        const Module prog_module = program_module(mat.lowered, {true, true, 16}, &error);
        for (Target t : kTargets) {
            EXPECT_EQ(glsl::emit_library(lib_module, {t, {}}).text,
                      glsl::emit_library(lib_module, {t, {}}).text);
            const glsl::ProgramShaders a = glsl::emit_program(prog_module, {t, {}});
            const glsl::ProgramShaders b = glsl::emit_program(prog_module, {t, {}});
            EXPECT_EQ(a.vertex, b.vertex);
            EXPECT_EQ(a.fragment, b.fragment);
        }
    }
}

} // namespace
} // namespace lobe::test
