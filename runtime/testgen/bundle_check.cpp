// `lobe testgen --check DIR`: a bundle run on the system's GL (bundle.h; docs/testing.md, "Test bundles").
#include "runtime/testgen/bundle.h"

#include "runtime/gl/context.h"
#include "runtime/gl/draw.h"
#include "runtime/gl/shader_program.h"
#include "runtime/testgen/harness.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;
using nlohmann::json;

namespace lobe::testgen {
namespace {

// A malformed bundle: the message names the file and what is wrong.
struct BadBundle : std::runtime_error {
    using std::runtime_error::runtime_error;
};

std::string read_file(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw BadBundle(p.string() + ": cannot read it");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

json read_json(const fs::path& p) {
    try {
        return json::parse(read_file(p));
    } catch (const json::exception& e) {
        throw BadBundle(p.string() + ": not JSON: " + e.what());
    }
}

const json& at(const json& j, const char* key, const fs::path& file) {
    if (!j.is_object() || !j.contains(key)) throw BadBundle(file.string() + ": missing \"" + key + "\"");
    return j[key];
}

// A number, or "nan", "inf", "-inf" (json_text.h).
double number(const json& j, const fs::path& file) {
    if (j.is_number()) return j.get<double>();
    if (j.is_string()) {
        const std::string s = j.get<std::string>();
        if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
        if (s == "inf") return std::numeric_limits<double>::infinity();
        if (s == "-inf") return -std::numeric_limits<double>::infinity();
    }
    throw BadBundle(file.string() + ": not a number: " + j.dump());
}

gl::Uniform uniform_of(const json& u, const fs::path& file) {
    const std::string name = at(u, "name", file).get<std::string>(),
                      type = at(u, "type", file).get<std::string>();
    const json& values = at(u, "values", file);
    static const std::pair<const char*, gl::UniformType> types[] = {
        {"float", gl::UniformType::Float}, {"vec2", gl::UniformType::Vec2}, {"vec3", gl::UniformType::Vec3},
        {"vec4", gl::UniformType::Vec4},   {"int", gl::UniformType::Int},   {"bool", gl::UniformType::Bool}};
    for (const auto& [n, t] : types) {
        if (type != n) continue;
        if (values.empty() || values.size() % size_t(gl::component_count(t)) != 0)
            throw BadBundle(file.string() + ": uniform " + name + ": wrong number of values");
        if (gl::is_integer(t)) {
            std::vector<int32_t> v;
            for (const json& x : values)
                v.push_back(x.is_boolean() ? int32_t(x.get<bool>()) : x.get<int32_t>());
            return gl::Uniform::array(name, t, v);
        }
        std::vector<float> v;
        for (const json& x : values) v.push_back(float(number(x, file)));
        return gl::Uniform::array(name, t, v);
    }
    throw BadBundle(file.string() + ": uniform " + name + ": unknown type " + type);
}

std::string show(double x) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.9g", x);
    return buf;
}

struct Tally {
    int runs = 0, passed = 0, failed = 0, known = 0;
    long long checked = 0, skipped = 0;
    double worst = 0;     // the largest |GL - expected| / tolerance of a passing output (0: all exact)
    std::string worst_at; // "CASE TARGET point K output C"
};

constexpr int kLinesPerRun = 5; // failing outputs printed per case and target; the rest counted

// One case on one target; returns false when an output is out of tolerance or the program does not run.
bool run_case(const fs::path& dir, const json& c, const std::string& target, const std::string& name,
              std::ostream& out, Tally& t) {
    const fs::path file = dir / "case.json";
    const json& sh = at(at(c, "shaders", file), target.c_str(), file);
    const std::string vs = read_file(dir / at(sh, "vertex", file).get<std::string>());
    const std::string fs_text = read_file(dir / at(sh, "fragment", file).get<std::string>());
    const std::string where = "FAIL " + name + " " + target;
    gl::ShaderProgram program = gl::ShaderProgram::from_source(vs, fs_text);
    if (!program.ok()) {
        out << where << ": the GL implementation rejects the program:\n" << program.log() << "\n";
        return false;
    }
    std::vector<gl::Uniform> uniforms;
    for (const json& u : at(c, "uniforms", file)) uniforms.push_back(uniform_of(u, file));
    const json& expected = at(c, "expected", file);
    const int width = int(expected.size());
    if (width < 1 || width > kMaxHarnessPoints)
        throw BadBundle(file.string() + ": \"expected\": 1 to 64 points");
    const gl::Mesh mesh = harness_mesh();
    gl::DrawOptions opt;
    opt.width = width;
    opt.height = 1;
    opt.depth_test = false;
    opt.allow_trimmed_arrays = true; // the light arrays are given at their declared length
    const gl::DrawResult r = gl::draw(program, {&mesh, 1}, uniforms, opt);
    if (!r.ok) {
        out << where << ": draw: " << r.error << "\n";
        return false;
    }
    int bad = 0;
    for (int k = 0; k < width; ++k) {
        const json& pt = expected[size_t(k)];
        if (!pt.is_array() || pt.size() != 3)
            throw BadBundle(file.string() + ": \"expected\"[" + std::to_string(k) + "]: 3 outputs");
        for (int ch = 0; ch < 3; ++ch) {
            const json& e = pt[size_t(ch)];
            if (e.contains("skip")) {
                ++t.skipped;
                continue;
            }
            ++t.checked;
            const double want = number(at(e, "value", file), file),
                         tol = number(at(e, "tolerance", file), file);
            const double have = r.rgb[3 * size_t(k) + size_t(ch)];
            // equal to the expected value rounded to float: passes whatever the tolerance (an expected value
            // below float's range is 0 there)
            const bool exact = have == want || double(float(want)) == have;
            const bool ok =
                exact || (std::isfinite(have) && std::isfinite(want) && std::fabs(have - want) <= tol);
            if (ok) {
                const double ratio = !exact && tol > 0 ? std::fabs(have - want) / tol : 0.0;
                if (ratio > t.worst)
                    t.worst = ratio,
                    t.worst_at = name + " " + target + " point " + std::to_string(k) + " output " + "rgb"[ch];
                continue;
            }
            if (bad++ < kLinesPerRun)
                out << where << " point " << k << " output "
                    << "rgb"[ch] << ": got " << show(have) << ", expected " << show(want) << " within "
                    << show(tol) << " (off by " << show(std::fabs(have - want)) << ")\n";
        }
    }
    if (bad > kLinesPerRun) out << where << ": " << bad - kLinesPerRun << " more outputs out of tolerance\n";
    return bad == 0;
}

int check(const std::string& root, const CheckOptions& o, std::ostream& out) {
    const fs::path manifest_path = fs::path(root) / "manifest.json";
    const json manifest = read_json(manifest_path);
    const json& format = at(manifest, "format", manifest_path);
    if (!format.is_string() || format.get<std::string>() != kBundleFormat)
        throw BadBundle(manifest_path.string() + ": format " + format.dump() + ", expected \"" +
                        kBundleFormat + "\"");
    std::vector<std::string> have;
    for (const json& t : at(manifest, "targets", manifest_path)) have.push_back(t.get<std::string>());
    std::vector<std::string> targets = o.targets.empty() ? have : o.targets;
    for (const std::string& t : targets)
        if (std::find(have.begin(), have.end(), t) == have.end()) {
            std::string list;
            for (const std::string& h : have) list += (list.empty() ? "" : ", ") + h;
            out.flush();
            std::fprintf(stderr, "lobe: error: --target %s: the bundle has %s\n", t.c_str(), list.c_str());
            return 2;
        }
    std::string gl_error;
    if (!gl::Context::get(&gl_error)) throw std::runtime_error("no OpenGL context (EGL): " + gl_error);
    Tally t;
    const json& cases = at(manifest, "cases", manifest_path);
    for (const json& cj : cases) {
        const std::string name = cj.get<std::string>();
        if (name.empty() || name.find('/') != std::string::npos || name[0] == '.')
            throw BadBundle(manifest_path.string() + ": bad case name " + cj.dump());
        const fs::path dir = fs::path(root) / name;
        const json c = read_json(dir / "case.json");
        const bool known = !at(c, "known_issues", dir / "case.json").empty();
        for (const std::string& target : targets) {
            ++t.runs;
            if (run_case(dir, c, target, name, out, t))
                ++t.passed;
            else if (known && !o.strict) {
                ++t.known;
                out << "     (" << name << " has a known issue: " << c["known_issues"][0].get<std::string>()
                    << "; not counted without --strict)\n";
            } else
                ++t.failed;
        }
    }
    out << "lobe testgen --check: " << cases.size() << " cases × " << targets.size()
        << " targets: " << t.passed << " passed, " << t.failed << " failed, " << t.known
        << " known failures; " << t.checked << " outputs checked, " << t.skipped << " skipped by rule\n";
    if (t.worst > 0)
        out << "lobe testgen --check: the largest passing error is " << show(t.worst) << " of its tolerance ("
            << t.worst_at << ")\n";
    return t.failed ? 1 : 0;
}

} // namespace

int check_bundle(const std::string& dir, const CheckOptions& o, std::ostream& out, std::string* error) {
    try {
        return check(dir, o, out);
    } catch (const std::exception& e) { // BadBundle, a JSON type error, no GL
        *error = e.what();
        return 1;
    }
}

} // namespace lobe::testgen
