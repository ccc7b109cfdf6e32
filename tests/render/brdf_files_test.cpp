// BRDF Explorer files as shaders (docs/brdf.md): every .brdf of the repository renders, and the
// material `lobe import-brdf` writes for it renders bit-identically on the CPU.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "lang/brdf_import.h"
#include "runtime/render/scene_renderer.h"
#include "tests/render/brdf_files.h"

namespace lobe {
namespace {

std::string imported_text(const std::filesystem::path& brdf) {
    std::ifstream in(brdf);
    std::ostringstream s;
    s << in.rdbuf();
    SourceManager sm;
    Diagnostics diags(sm);
    auto imported = import_brdf(sm, sm.add(brdf.string(), s.str()), diags);
    EXPECT_TRUE(imported) << diags.render_to_string();
    return imported ? imported->text : "";
}

RenderResult render_with(const std::string& shader, std::ostream& diag) {
    Scene s = parse_scene(brdf_test_scene(shader), LOBE_SOURCE_DIR, "brdf.json");
    return render_scene(s, "brdf.json", {}, diag);
}

TEST(BrdfFiles, TheImportedMaterialRendersBitIdentically) {
    const auto dir = std::filesystem::temp_directory_path() / ("lobe_brdf_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    int n = 0;
    for (const auto& f : repository_brdf_files()) {
        SCOPED_TRACE(f.string());
        const auto lobe_file = dir / (f.stem().string() + ".lobe");
        std::ofstream(lobe_file) << imported_text(f);
        std::ostringstream d1, d2;
        RenderResult a = render_with(f.string(), d1), b = render_with(lobe_file.string(), d2);
        ASSERT_EQ(a.image.rgb.size(), b.image.rgb.size());
        EXPECT_TRUE(a.image.rgb == b.image.rgb);
        double sum = 0;
        for (float v : a.image.rgb) sum += v;
        EXPECT_GT(sum, 1.0); // something was drawn
        ++n;
    }
    EXPECT_GE(n, 8);
    std::filesystem::remove_all(dir);
}

// Parameter numbers are checked by a scan: std::regex (the first version) recursed once per
// character and a 2-million-digit default overflowed the stack (a crash, found reading the code).
TEST(BrdfFiles, ParameterNumbersOfAnyLengthAreCheckedWithoutRecursion) {
    auto import = [](const std::string& param_line, std::string* error) {
        const std::string text = "analytic\n::begin parameters\n" + param_line +
                                 "\n::end parameters\n::begin shader\n"
                                 "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return vec3(a); }\n"
                                 "::end shader\n";
        SourceManager sm;
        Diagnostics diags(sm);
        const bool ok = import_brdf(sm, sm.add("t.brdf", text), diags).has_value();
        *error = diags.render_to_string();
        return ok;
    };
    std::string error;
    EXPECT_TRUE(import("float a 0 1 0." + std::string(2000000, '5'), &error)) << error;
    for (const char* good :
         {"float a 0 1 .5", "float a 0 9 5.", "float a -1 +1 2.5e-1", "float a 0 1E1 1e+0"})
        EXPECT_TRUE(import(good, &error)) << good << ": " << error;
    for (const char* bad : {"float a 0 1 1.2.3", "float a 0 1 .", "float a 0 1 1e", "float a 0 1 0x1p-1",
                            "float a 0 1 e5", "float a 0 1 +-1"})
        EXPECT_FALSE(import(bad, &error)) << bad;
}

} // namespace
} // namespace lobe
