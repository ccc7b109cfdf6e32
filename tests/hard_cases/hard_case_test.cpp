// The hard-case suite as tests: one CTest test per case file (hard_case.<name>), each rendering its
// scene on every back end and checking its properties; a test that docs/hard_cases.md is current; and
// the loader's refusals. `hard_case_tests --write-doc PATH` runs every case and writes the doc instead.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unistd.h>

#include "runtime/scene/scene.h"
#include "tests/hard_cases/hard_case.h"

namespace lobe::hard_cases {
namespace {

std::vector<std::string> case_names() {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(cases_dir()))
        if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::string report(const CaseResult& r) {
    std::ostringstream s;
    for (const BackendResult& b : r.backends) {
        s << "  " << backend_name(b.backend) << ": " << status_word(b.status);
        if (b.render.ok)
            s << " (" << b.render.counts.nan << " NaN, " << b.render.counts.inf << " Inf, "
              << b.render.counts.negative << " negative pixels"
              << (b.max_error ? ", max error vs double " + std::to_string(*b.max_error) : "") << ")";
        s << "\n";
        for (const std::string& f : b.failures) s << "    " << f << "\n";
    }
    return s.str();
}

// One test per case file, registered at start-up (cases.NAME; CTest: hard_case.cases.NAME).
class CaseTest : public testing::Test {
  public:
    explicit CaseTest(std::string name) : name_(std::move(name)) {}
    void TestBody() override {
        HardCase c = load_case(cases_dir() / (name_ + ".json"));
        CaseResult r = run_case(c);
        for (const BackendResult& b : r.backends)
            EXPECT_TRUE(status_ok(b.status))
                << c.name << " on " << backend_name(b.backend) << ": " << status_word(b.status)
                << (b.status == Status::UnexpectedPass ? " (marked as an expected failure: remove the mark)"
                                                       : "")
                << "\n"
                << report(r);
    }

  private:
    std::string name_;
};

TEST(HardCaseSuite, HasTheCasesTheIssueAsksFor) {
    EXPECT_GE(case_names().size(), 40u);
}

// The committed doc names every case, with the status of a run of it on every back end.
TEST(HardCaseSuite, DocIsCurrent) {
    std::ifstream in(std::filesystem::path(LOBE_SOURCE_DIR) / "docs" / "hard_cases.md");
    ASSERT_TRUE(in) << "docs/hard_cases.md is missing: run `make hard-cases`";
    std::stringstream text;
    text << in.rdbuf();
    auto recorded = doc_statuses(text.str());
    std::vector<HardCase> cases = load_all_cases(cases_dir());
    EXPECT_EQ(recorded.size(), cases.size()) << "docs/hard_cases.md is out of date: run `make hard-cases`";
    for (const HardCase& c : cases) {
        auto it = recorded.find(c.name);
        if (it == recorded.end()) {
            ADD_FAILURE() << "docs/hard_cases.md does not name " << c.name << ": run `make hard-cases`";
            continue;
        }
        CaseResult r = run_case(c);
        for (size_t i = 0; i < kBackends.size(); ++i)
            EXPECT_EQ(it->second.at(i), status_word(r.backends[i].status))
                << c.name << " on " << backend_name(kBackends[i])
                << ": docs/hard_cases.md is out of date: run `make hard-cases`";
    }
}

// The case format is closed: a misspelt property or back end is an error naming the file and the key.
TEST(HardCaseSuite, CaseFilesAreChecked) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("lobe_hard_cases_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    auto refused = [&](const std::string& text) -> std::string {
        std::ofstream(dir / "bad.json") << text;
        try {
            load_case(dir / "bad.json");
        } catch (const std::runtime_error& e) {
            return e.what();
        }
        return "";
    };
    const std::string head = R"("hazard": "h", "doc": "d", "scene": {}, )";
    EXPECT_EQ(refused("{" + head + R"("expect": {"finit": true}})"),
              "bad.json: /expect/finit: unknown key (expected one of: finite, nonnegative, matches_double, "
              "same_on_gl, values, bounded, error, reported)");
    EXPECT_EQ(
        refused("{" + head + R"("expect": {}, "known_failure": {"gl": "x"}})"),
        "bad.json: /known_failure/gl: unknown back end (cpu_exact, cpu_fast, cpu_double, gl_exact, gl_fast)");
    EXPECT_EQ(refused("{" + head + R"("expect": {"matches_double": {"abs": 1e-6}}})"),
              "bad.json: /expect/matches_double: needs 'why': where the tolerance comes from");
    EXPECT_EQ(refused("{" + head + R"("expect": {"reported": true, "finite": true}})"),
              "bad.json: /expect: 'reported' allows non-finite or negative pixels: it excludes 'finite' and "
              "'nonnegative'");
    EXPECT_EQ(refused(R"({"hazard": "h", "doc": "d", "scene": {"math": "fast"}, "expect": {}})"),
              "bad.json: /scene/math: the runner sets the policy per back end");
    EXPECT_EQ(refused("{" + head + R"("expect": {"matches_double": {"abs": 0, "abs": 1, "why": "w"}}})"),
              "bad.json: duplicate key 'abs'");
    // no property named: finite and nonnegative hold implicitly
    EXPECT_EQ(refused("{" + head + R"("expect": {}})"), "");
    HardCase c = load_case(dir / "bad.json");
    EXPECT_TRUE(c.expect.finite && c.expect.nonnegative);
    std::filesystem::remove_all(dir);
}

} // namespace
} // namespace lobe::hard_cases

int main(int argc, char** argv) {
    using namespace lobe::hard_cases;
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "--print-scene") == 0) { // the case's scene, paths absolute
            HardCase c = load_case(cases_dir() / (std::string(argv[i + 1]) + ".json"));
            std::cout << lobe::scene_to_json(lobe::parse_scene(c.scene.dump(), cases_dir(), c.name + ".json"))
                             .dump(2)
                      << "\n";
            return 0;
        }
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "--write-doc") == 0) {
            std::vector<HardCase> cases = load_all_cases(cases_dir());
            std::vector<CaseResult> results;
            results.reserve(cases.size());
            bool ok = true;
            for (const HardCase& c : cases) {
                results.push_back(run_case(c));
                std::cout << (results.back().ok() ? "ok    " : "FAIL  ") << c.name << "\n";
                if (!results.back().ok()) std::cout << report(results.back());
                ok &= results.back().ok();
            }
            std::ofstream(argv[i + 1]) << write_doc(results);
            std::cout << "wrote " << argv[i + 1] << " (" << cases.size() << " cases)\n";
            return ok ? 0 : 1;
        }
    for (const std::string& name : case_names())
        testing::RegisterTest("cases", name.c_str(), nullptr, nullptr, __FILE__, __LINE__,
                              [name]() -> testing::Test* { return new CaseTest(name); });
    testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
