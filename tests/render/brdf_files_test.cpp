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

} // namespace
} // namespace lobe
