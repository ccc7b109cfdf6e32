// The fuzz targets over lobe source give each input only the stdlib files it can reach
// (tests/fuzz/fuzz_front_end.h, `stdlib_for`). That is sound only if no file left out could change
// the result: every .lobe and .brdf file of the repository compiles to the same IR, error for error,
// with the subset as with the whole stdlib.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "lang/ir/print.h"
#include "tests/fuzz/fuzz_front_end.h"

namespace lobe {
namespace {

std::string read_file(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The load's verdict, its diagnostics and the IR of every user material, as one text.
std::string compile_all(const SourceInput& file, const std::vector<SourceInput>& stdlib) {
    Compilation c;
    const bool ok = c.load({file}, stdlib);
    std::ostringstream out;
    out << (ok ? "ok\n" : "errors\n");
    c.diagnostics().render(out);
    if (ok)
        for (const MaterialDecl* m : c.user_materials()) out << print_module(c.lower(*m));
    return out.str();
}

TEST(FuzzStdlibSubset, EveryRepositoryFileCompilesAlikeWithTheFilesItReaches) {
    std::vector<SourceInput> whole;
    for (const auto& e : stdlib_sources()) whole.push_back({e.name, e.text});
    const std::filesystem::path root = LOBE_SOURCE_DIR;
    int files = 0, smaller = 0;
    for (const char* dir : {"examples", "tests"})
        for (const auto& entry : std::filesystem::recursive_directory_iterator(root / dir)) {
            const std::string ext = entry.path().extension().string();
            if (!entry.is_regular_file() || (ext != ".lobe" && ext != ".brdf")) continue;
            const SourceInput file{entry.path().lexically_relative(root).string(), read_file(entry.path())};
            const std::vector<SourceInput> subset = fuzz::stdlib_for(file.text);
            EXPECT_EQ(compile_all(file, subset), compile_all(file, whole)) << file.name;
            ++files;
            smaller += subset.size() < whole.size();
        }
    EXPECT_GT(files, 50);
    EXPECT_GT(smaller, files / 2); // the subset is smaller for most files, or the speed-up is gone
}

TEST(FuzzStdlibSubset, AFileGetsTheFilesItsNamesNeed) {
    // A name of microfacet.lobe brings the files microfacet.lobe names something of.
    const std::vector<SourceInput> s = fuzz::stdlib_for("float f() { return ggx_d(0.5, 0.2); }");
    std::vector<std::string> names;
    for (const SourceInput& f : s) names.push_back(f.name);
    EXPECT_NE(std::find(names.begin(), names.end(), "stdlib/microfacet.lobe"), names.end());
    EXPECT_NE(std::find(names.begin(), names.end(), "stdlib/common.lobe"), names.end());
    EXPECT_TRUE(fuzz::stdlib_for("material m { color brdf(vec3 L, vec3 V, vec3 N) { return L; } }").empty());
}

} // namespace
} // namespace lobe
