// Reading the case files: a closed format (unknown keys and wrong types are errors naming the file and
// the key), so a misspelt property can never pass silently.
#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "tests/hard_cases/hard_case.h"

namespace lobe::hard_cases {

const char* backend_name(Backend b) {
    switch (b) {
    case Backend::CpuExact: return "cpu_exact";
    case Backend::CpuFast: return "cpu_fast";
    case Backend::CpuDouble: return "cpu_double";
    case Backend::GlExact: return "gl_exact";
    case Backend::GlFast: return "gl_fast";
    }
    return "?";
}

const char* backend_title(Backend b) {
    switch (b) {
    case Backend::CpuExact: return "CPU exact";
    case Backend::CpuFast: return "CPU fast";
    case Backend::CpuDouble: return "CPU double";
    case Backend::GlExact: return "llvmpipe exact";
    case Backend::GlFast: return "llvmpipe fast";
    }
    return "?";
}

std::optional<Backend> backend_from_name(const std::string& name) {
    for (Backend b : kBackends)
        if (name == backend_name(b)) return b;
    return std::nullopt;
}

MathPolicy policy_of(Backend b) {
    switch (b) {
    case Backend::CpuFast:
    case Backend::GlFast: return MathPolicy::Fast;
    case Backend::CpuDouble: return MathPolicy::Double;
    default: return MathPolicy::Exact;
    }
}

Backend cpu_backend_of(MathPolicy m) {
    return m == MathPolicy::Fast     ? Backend::CpuFast
           : m == MathPolicy::Double ? Backend::CpuDouble
                                     : Backend::CpuExact;
}

std::filesystem::path cases_dir() {
    return std::filesystem::path(LOBE_SOURCE_DIR) / "tests" / "hard_cases" / "cases";
}

namespace {

using nlohmann::json;

struct Reader {
    std::string file;
    [[noreturn]] void fail(const std::string& where, const std::string& what) const {
        throw std::runtime_error(file + ": " + where + ": " + what);
    }
    void only_keys(const json& j, const std::string& where, std::initializer_list<const char*> keys) const {
        if (!j.is_object()) fail(where, "must be an object");
        for (const auto& [k, v] : j.items()) {
            (void)v;
            if (std::none_of(keys.begin(), keys.end(), [&, &k = k](const char* a) { return k == a; })) {
                std::string list;
                for (const char* a : keys) list += std::string(list.empty() ? "" : ", ") + a;
                fail(where + "/" + k, "unknown key (expected one of: " + list + ")");
            }
        }
    }
    double number(const json& j, const std::string& where) const {
        if (!j.is_number()) fail(where, "must be a number");
        return j.get<double>();
    }
    std::string string(const json& j, const std::string& where) const {
        if (!j.is_string() || j.get<std::string>().empty()) fail(where, "must be a non-empty string");
        return j.get<std::string>();
    }
    bool flag(const json& j, const std::string& where) const {
        if (!j.is_boolean()) fail(where, "must be true or false");
        return j.get<bool>();
    }
};

Expectations read_expect(const Reader& r, const json& j) {
    r.only_keys(
        j, "/expect",
        {"finite", "nonnegative", "matches_double", "same_on_gl", "values", "bounded", "error", "reported"});
    Expectations e;
    if (j.contains("finite")) e.finite = r.flag(j["finite"], "/expect/finite");
    if (j.contains("nonnegative")) e.nonnegative = r.flag(j["nonnegative"], "/expect/nonnegative");
    if (j.contains("same_on_gl")) e.same_on_gl = r.flag(j["same_on_gl"], "/expect/same_on_gl");
    if (j.contains("matches_double")) {
        const json& m = j["matches_double"];
        r.only_keys(m, "/expect/matches_double", {"abs", "rel", "why"});
        Expectations::MatchesDouble md;
        if (m.contains("abs")) md.abs = r.number(m["abs"], "/expect/matches_double/abs");
        if (m.contains("rel")) md.rel = r.number(m["rel"], "/expect/matches_double/rel");
        if (!m.contains("why"))
            r.fail("/expect/matches_double", "needs 'why': where the tolerance comes from");
        md.why = r.string(m["why"], "/expect/matches_double/why");
        if (md.abs < 0 || md.rel < 0) r.fail("/expect/matches_double", "tolerances must be >= 0");
        e.matches_double = md;
    }
    if (j.contains("values")) {
        if (!j["values"].is_array() || j["values"].empty())
            r.fail("/expect/values", "must be a non-empty array");
        for (size_t i = 0; i < j["values"].size(); ++i) {
            const json& v = j["values"][i];
            const std::string where = "/expect/values/" + std::to_string(i);
            r.only_keys(v, where, {"pixel", "rgb", "tol"});
            PixelValue p;
            if (!v.contains("pixel") || !v["pixel"].is_array() || v["pixel"].size() != 2)
                r.fail(where + "/pixel", "must be [x, y]");
            p.x = int(r.number(v["pixel"][0], where + "/pixel/0"));
            p.y = int(r.number(v["pixel"][1], where + "/pixel/1"));
            if (!v.contains("rgb") || !v["rgb"].is_array() || v["rgb"].size() != 3)
                r.fail(where + "/rgb", "must be [r, g, b]");
            for (int k = 0; k < 3; ++k) p.rgb[k] = r.number(v["rgb"][k], where + "/rgb");
            if (!v.contains("tol")) r.fail(where, "needs 'tol'");
            p.tol = r.number(v["tol"], where + "/tol");
            e.values.push_back(p);
        }
    }
    if (j.contains("bounded")) {
        const json& b = j["bounded"];
        r.only_keys(b, "/expect/bounded", {"min", "max"});
        if (b.contains("min")) e.min = r.number(b["min"], "/expect/bounded/min");
        if (b.contains("max")) e.max = r.number(b["max"], "/expect/bounded/max");
        if (!e.min && !e.max) r.fail("/expect/bounded", "needs min or max");
    }
    if (j.contains("error")) e.error = r.string(j["error"], "/expect/error");
    if (j.contains("reported")) {
        const json& rep = j["reported"];
        if (rep.is_object()) {
            r.only_keys(rep, "/expect/reported", {"material"});
            e.reported = true;
            if (rep.contains("material"))
                e.reported_material = r.string(rep["material"], "/expect/reported/material");
        } else {
            e.reported = r.flag(rep, "/expect/reported");
        }
    }
    if (e.error && (e.finite || e.nonnegative || e.matches_double || e.same_on_gl || !e.values.empty() ||
                    e.min || e.max || e.reported))
        r.fail("/expect", "'error' excludes every other property (nothing is rendered)");
    if (e.reported && (e.finite || e.nonnegative))
        r.fail("/expect",
               "'reported' allows non-finite or negative pixels: it excludes 'finite' and 'nonnegative'");
    if (!e.error && !e.reported)
        e.finite = e.nonnegative = true; // implicit: a legal input gives a clean image
    return e;
}

void read_failures(const Reader& r, const json& j, const char* key, ExpectedFailure::Kind kind, HardCase& c) {
    if (!j.contains(key)) return;
    const json& f = j[key];
    const std::string where = std::string("/") + key;
    auto entry = [&](const json& v, const std::string& at) {
        ExpectedFailure e;
        e.kind = kind;
        if (v.is_object()) {
            r.only_keys(v, at, {"why", "fails"});
            if (!v.contains("why")) r.fail(at, "needs 'why'");
            e.why = r.string(v["why"], at + "/why");
            if (v.contains("fails")) {
                if (!v["fails"].is_array() || v["fails"].empty())
                    r.fail(at + "/fails", "must be a non-empty array");
                for (const json& p : v["fails"]) e.fails.push_back(r.string(p, at + "/fails"));
                std::sort(e.fails.begin(), e.fails.end());
            }
        } else {
            e.why = r.string(v, at);
        }
        return e;
    };
    auto add = [&](Backend b, ExpectedFailure e) {
        if (c.expected_failures.count(b))
            r.fail(where, std::string("back end ") + backend_name(b) + " listed twice");
        c.expected_failures[b] = std::move(e);
    };
    if (f.is_string()) {
        for (Backend b : kBackends) add(b, entry(f, where));
        return;
    }
    if (!f.is_object() || f.empty()) r.fail(where, "must be a reason or an object: back end -> reason");
    for (const auto& [k, v] : f.items()) {
        std::optional<Backend> b = backend_from_name(k);
        if (!b)
            r.fail(where + "/" + k, "unknown back end (cpu_exact, cpu_fast, cpu_double, gl_exact, gl_fast)");
        add(*b, entry(v, where + "/" + k));
    }
}

std::string short_number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

} // namespace

std::string HardCase::property_list() const {
    std::vector<std::string> p;
    const Expectations& e = expect;
    if (e.error) p.push_back("error");
    if (e.reported) p.push_back("reported");
    if (e.finite) p.push_back("finite");
    if (e.nonnegative) p.push_back("nonnegative");
    if (e.matches_double) {
        std::string t;
        if (e.matches_double->abs > 0) t = short_number(e.matches_double->abs);
        if (e.matches_double->rel > 0)
            t += (t.empty() ? "" : " + ") + short_number(e.matches_double->rel) + " rel";
        p.push_back("matches_double(" + (t.empty() ? "0" : t) + ")");
    }
    if (e.same_on_gl) p.push_back("same_on_gl");
    if (!e.values.empty()) p.push_back("value ×" + std::to_string(e.values.size()));
    if (e.min || e.max)
        p.push_back("bounded[" + (e.min ? short_number(*e.min) : "-∞") + ", " +
                    (e.max ? short_number(*e.max) : "∞") + "]");
    std::string out;
    for (const std::string& s : p) out += (out.empty() ? "" : ", ") + s;
    return out;
}

HardCase load_case(const std::filesystem::path& file) {
    Reader r{file.filename().string()};
    std::ifstream in(file);
    if (!in) throw std::runtime_error(r.file + ": cannot be read");
    std::stringstream text;
    text << in.rdbuf();
    json j;
    // JSON keeps the last of two equal keys: a case that says a thing twice is an error
    std::vector<std::set<std::string>> keys;
    auto no_duplicates = [&](int, json::parse_event_t event, json& parsed) {
        if (event == json::parse_event_t::object_start) keys.emplace_back();
        if (event == json::parse_event_t::object_end) keys.pop_back();
        if (event == json::parse_event_t::key && !keys.back().insert(parsed.get<std::string>()).second)
            throw std::runtime_error(r.file + ": duplicate key '" + parsed.get<std::string>() + "'");
        return true;
    };
    try {
        j = json::parse(text.str(), no_duplicates, true, /*ignore_comments=*/true);
    } catch (const json::parse_error& e) {
        throw std::runtime_error(r.file + ": " + e.what());
    }
    r.only_keys(j, "", {"hazard", "doc", "scene", "render", "expect", "known_failure", "limitation"});
    HardCase c;
    c.name = file.stem().string();
    c.file = file;
    for (const char* k : {"hazard", "doc", "scene", "expect"})
        if (!j.contains(k)) r.fail(std::string("/") + k, "missing");
    c.hazard = r.string(j["hazard"], "/hazard");
    c.doc = r.string(j["doc"], "/doc");
    if (!j["scene"].is_object()) r.fail("/scene", "must be a scene object (docs/scene.md)");
    if (j["scene"].contains("math")) r.fail("/scene/math", "the runner sets the policy per back end");
    c.scene = j["scene"];
    if (j.contains("render")) {
        r.only_keys(j["render"], "/render", {"specialize"});
        if (j["render"].contains("specialize"))
            c.specialize = r.flag(j["render"]["specialize"], "/render/specialize");
    }
    c.expect = read_expect(r, j["expect"]);
    read_failures(r, j, "known_failure", ExpectedFailure::KnownFailure, c);
    read_failures(r, j, "limitation", ExpectedFailure::Limitation, c);
    return c;
}

std::vector<HardCase> load_all_cases(const std::filesystem::path& dir) {
    std::vector<HardCase> cases;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.path().extension() == ".json") cases.push_back(load_case(e.path()));
    std::sort(cases.begin(), cases.end(),
              [](const HardCase& a, const HardCase& b) { return a.name < b.name; });
    return cases;
}

} // namespace lobe::hard_cases
