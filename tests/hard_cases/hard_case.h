// The hard-case suite (docs/hard_cases.md): one case file per numerical hazard under
// tests/hard_cases/cases/, each a small scene (with its material and mesh files beside it) and the
// properties its render must keep on every back end. This header is the data model, the loader, the
// runner and the doc writer's interface.
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lang/ir/policy.h"

namespace lobe::hard_cases {

// The back ends every case runs on: the CPU renderer in each arithmetic policy, llvmpipe in the two
// policies `--backend gl` has.
enum class Backend { CpuExact, CpuFast, CpuDouble, GlExact, GlFast };
inline constexpr std::array<Backend, 5> kBackends = {Backend::CpuExact, Backend::CpuFast, Backend::CpuDouble,
                                                     Backend::GlExact, Backend::GlFast};
const char* backend_name(Backend b);  // "cpu_exact", ... (the keys of known_failure / limitation)
const char* backend_title(Backend b); // "CPU exact", ... (the doc's column heads)
std::optional<Backend> backend_from_name(const std::string& name);
inline bool is_gl(Backend b) {
    return b == Backend::GlExact || b == Backend::GlFast;
}
MathPolicy policy_of(Backend b);
Backend cpu_backend_of(MathPolicy m); // the CPU back end of a policy (what same_on_gl compares against)

// A pixel whose expected value is known analytically.
struct PixelValue {
    int x = 0, y = 0; // y: row from the top
    std::array<double, 3> rgb{};
    double tol = 0;
};

// The closed set of properties (docs/hard_cases.md explains each). A case lists the ones it must keep;
// `finite` and `nonnegative` hold implicitly unless the case expects `reported` or `error`.
struct Expectations {
    bool finite = false;
    bool nonnegative = false;
    struct MatchesDouble {
        double abs = 0, rel = 0;
        std::string why; // where the tolerance comes from
    };
    std::optional<MatchesDouble> matches_double;
    bool same_on_gl = false;
    std::vector<PixelValue> values;
    std::optional<double> min, max;   // `bounded`: every component within [min, max]
    std::optional<std::string> error; // ECMAScript regex the failure message must match
    bool reported = false;
    std::string reported_material; // when set, that material's counts in particular
};

// An expected failure on a back end: a lobe bug still open (`known_failure`) or a documented driver
// limitation (`limitation`). The runner expects the failure and fails when the case starts passing, or
// when `fails` is given and the properties that fail are no longer exactly those (the failure changed).
struct ExpectedFailure {
    enum Kind { KnownFailure, Limitation } kind = KnownFailure;
    std::string why;
    std::vector<std::string> fails; // property names, sorted; empty: any failure
};

struct HardCase {
    std::string name; // file stem
    std::filesystem::path file;
    std::string hazard; // one line: the doc table's "hazard" column
    std::string doc;    // what the hazard is and why it matters
    nlohmann::json scene;
    std::optional<bool> specialize; // RenderOptions::specialize (default: the renderer's)
    Expectations expect;
    std::map<Backend, ExpectedFailure> expected_failures;
    std::string property_list() const; // "finite, matches_double(1e-6)" for the doc
};

// Throws std::runtime_error naming the file and the key for anything not in the closed format.
HardCase load_case(const std::filesystem::path& file);
std::vector<HardCase> load_all_cases(const std::filesystem::path& dir); // sorted by name
std::filesystem::path cases_dir(); // LOBE_SOURCE_DIR/tests/hard_cases/cases

struct PixelCounts {
    uint64_t nan = 0, inf = 0, negative = 0; // pixels with a NaN / an infinite / a negative (< 0) component
    bool clean() const { return nan == 0 && inf == 0 && negative == 0; }
};

// A render on one back end, or the error it threw.
struct Render {
    bool ok = false;
    std::string error; // exception message + diagnostics
    int width = 0, height = 0;
    std::vector<float> rgb;
    PixelCounts counts;
    // CPU renderer: the samples RenderStats::numerics counts NaN, Inf or negative (every material's,
    // or the one `reported` names); 0 on GL, which counts none
    uint64_t reported_bad = 0;
    std::string diag; // what the renderer wrote to its diagnostics stream
};
Render render_case(const HardCase& c, Backend b);

enum class Status { Pass, Fail, KnownFailure, Limitation, UnexpectedPass };
// "pass", "FAIL", "known failure", "limitation", "UNEXPECTED PASS"
const char* status_word(Status s);
inline bool status_ok(Status s) {
    return s != Status::Fail && s != Status::UnexpectedPass;
}

struct BackendResult {
    Backend backend{};
    Render render;
    std::optional<double> max_error;   // vs the CPU double render (nullopt: no comparison possible)
    std::vector<std::string> failures; // property violations (empty: the properties hold)
    Status status = Status::Pass;
};

struct CaseResult {
    const HardCase* hard_case = nullptr;
    std::vector<BackendResult> backends; // in kBackends order
    bool ok() const;
};

// Runs the case on every back end (renders the double reference once).
CaseResult run_case(const HardCase& c);

// docs/hard_cases.md from a run of every case; and the statuses a doc records, per case and back end.
std::string write_doc(const std::vector<CaseResult>& results);
std::map<std::string, std::vector<std::string>> doc_statuses(const std::string& markdown);

} // namespace lobe::hard_cases
