// lobe testgen: test bundles for GL compiler test suites (docs/testing.md, "Test bundles").
//   lobe testgen --seed S --count N -o DIR [--points K] [--target T]...   writes a bundle
//   lobe testgen --check DIR [--target T]... [--strict]                    runs one on the system's GL
#include <CLI/CLI.hpp>
#include <iostream>

#include "runtime/cli/commands.h"
#include "runtime/gl/backend.h"
#include "runtime/testgen/bundle.h"
#include "runtime/testgen/harness.h"

namespace lobe {
namespace {

struct TestgenArgs {
    uint64_t seed = 1;
    int count = 0, points = 16;
    std::string out, check;
    std::vector<std::string> targets;
    bool strict = false;
};

int run_testgen(const TestgenArgs& a) {
    if (a.out.empty() == a.check.empty()) {
        std::cerr << "lobe: error: testgen needs "
                  << (a.out.empty() ? "-o DIR (write a bundle) or --check DIR (run one)"
                                    : "one of -o DIR (write a bundle) and --check DIR (run one), not both")
                  << "\n";
        return kExitUsage;
    }
    if (!a.check.empty()) {
        if (a.count != 0) {
            std::cerr << "lobe: error: --count writes a bundle; --check runs one\n";
            return kExitUsage;
        }
        testgen::CheckOptions o;
        o.targets = a.targets;
        o.strict = a.strict;
        std::string error, output;
        int rc = 1;
        try { // through the GL module (runtime/gl/backend.h), loaded here
            if (!gl::backend().check_bundle(a.check, o, rc, output, error)) rc = 1;
        } catch (const std::runtime_error& e) { // the module cannot be loaded
            error = e.what();
        }
        std::cout << output;
        if (!error.empty()) std::cerr << "lobe: error: " << error << "\n";
        return rc == 2 ? kExitUsage : rc ? kExitErrors : kExitOk;
    }
    if (a.count < 1) {
        std::cerr << "lobe: error: testgen -o needs --count N (1 to " << testgen::kMaxBundleCases << ")\n";
        return kExitUsage;
    }
    testgen::BundleOptions o;
    o.seed = a.seed;
    o.count = a.count;
    o.points = a.points;
    if (!a.targets.empty()) {
        o.targets.clear();
        for (const std::string& t : a.targets) o.targets.push_back(*glsl::parse_target(t));
    }
    std::string error, summary;
    switch (testgen::write_bundle(a.out, o, &error, &summary)) {
    case testgen::BundleStatus::Ok: std::cout << summary << "\n"; return kExitOk;
    case testgen::BundleStatus::BadOutput: std::cerr << "lobe: error: " << error << "\n"; return kExitErrors;
    case testgen::BundleStatus::Internal:
        std::cerr << "lobe: internal error: " << error << "\n";
        return kExitInternal;
    }
    return kExitInternal;
}

} // namespace

void add_testgen_command(CLI::App& app, const CommonOptions&, int& exit_code) {
    static TestgenArgs a;
    auto* cmd = app.add_subcommand("testgen", "Write a test bundle of random materials for GL compilers "
                                              "(GLSL, inputs, expected outputs), or check a GL against one");
    cmd->add_option("--seed", a.seed, "first program's seed (case k has seed S + k)");
    cmd->add_option("--count", a.count, "programs in the bundle")
        ->check(CLI::Range(1, testgen::kMaxBundleCases));
    cmd->add_option("--points", a.points, "shading points per program")
        ->check(CLI::Range(1, testgen::kMaxHarnessPoints));
    cmd->add_option("-o,--output", a.out, "bundle folder to write (must not exist, or be empty)");
    cmd->add_option("--check", a.check, "bundle folder to run on the system's GL and compare")
        ->check(CLI::ExistingDirectory);
    cmd->add_option("--target,-t", a.targets, "glsl450, glsl330 or essl300 (repeatable; default: all)")
        ->check(CLI::IsMember({"glsl450", "glsl330", "essl300"}));
    cmd->add_flag("--strict", a.strict,
                  "with --check: a case with a known driver issue counts as a failure too");
    cmd->callback([&] { exit_code = run_testgen(a); });
}

} // namespace lobe
