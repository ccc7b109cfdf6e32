// Helpers shared by the front-end unit tests.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "lang/driver.h"
#include "stdlib/stdlib_sources.h"

namespace lobe::test {

inline std::vector<SourceInput> stdlib_inputs() {
    std::vector<SourceInput> out;
    for (const auto& s : stdlib_sources()) out.push_back({s.name, s.text});
    return out;
}

// Compiles `source` (as file "test.lobe") with the stdlib; fails the test on errors.
inline std::unique_ptr<Compilation> compile_ok(const std::string& source, bool with_stdlib = true) {
    auto c = std::make_unique<Compilation>();
    bool ok = c->load({{"test.lobe", source}}, with_stdlib ? stdlib_inputs() : std::vector<SourceInput>{});
    EXPECT_TRUE(ok) << c->diagnostics().render_to_string();
    return c;
}

// Compiles and returns the rendered diagnostics (errors expected).
inline std::string diagnostics_of(const std::string& source) {
    Compilation c;
    c.load({{"test.lobe", source}}, stdlib_inputs());
    return c.diagnostics().render_to_string();
}

inline Module lower_first(const Compilation& c) {
    auto mats = c.user_materials();
    EXPECT_FALSE(mats.empty());
    return c.lower(*mats.at(0));
}

inline std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace lobe::test
