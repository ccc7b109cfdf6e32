// Running a case: its scene on every back end, the pixels counted on the framebuffer floats, and each
// property checked against the render (and the CPU double render, the reference).
#include <algorithm>
#include <array>
#include <cmath>
#include <regex>
#include <sstream>

#include "runtime/image/compare.h"
#include "runtime/render/gl_render.h"
#include "runtime/render/scene_renderer.h"
#include "tests/hard_cases/hard_case.h"

namespace lobe::hard_cases {

namespace {

PixelCounts count_pixels(const std::vector<float>& rgb) {
    PixelCounts c;
    for (size_t i = 0; i + 2 < rgb.size(); i += 3) {
        bool nan = false, inf = false, neg = false;
        for (size_t k = 0; k < 3; ++k) {
            const float v = rgb[i + k];
            nan |= std::isnan(v);
            inf |= std::isinf(v);
            neg |= v < 0.0f;
        }
        c.nan += nan;
        c.inf += inf;
        c.negative += neg;
    }
    return c;
}

std::string show(double v) {
    std::ostringstream s;
    s.precision(9);
    s << v;
    return s.str();
}

// |a - b|, with two equal non-finite values as 0 and one non-finite value against anything else as inf.
double difference(float a, float b) {
    if (std::isfinite(a) && std::isfinite(b)) return std::fabs(double(a) - double(b));
    if ((std::isnan(a) && std::isnan(b)) || a == b) return 0;
    return INFINITY;
}

std::optional<double> max_error_vs(const Render& r, const Render& ref) {
    if (!r.ok || !ref.ok || r.rgb.size() != ref.rgb.size()) return std::nullopt;
    double m = 0;
    for (size_t i = 0; i < r.rgb.size(); ++i) m = std::max(m, difference(r.rgb[i], ref.rgb[i]));
    return m;
}

std::string where(const Render& r, size_t i) {
    const size_t p = i / 3;
    return "pixel (" + std::to_string(p % size_t(r.width)) + ", " + std::to_string(p / size_t(r.width)) +
           ") channel " + std::to_string(i % 3);
}

void check_matches_double(const Expectations::MatchesDouble& md, const Render& r, const Render& ref,
                          std::vector<std::string>& out) {
    if (!ref.ok) return out.push_back("matches_double: the double reference failed: " + ref.error);
    size_t worst = 0;
    double worst_excess = -1;
    uint64_t bad = 0;
    for (size_t i = 0; i < r.rgb.size(); ++i) {
        const double d = difference(r.rgb[i], ref.rgb[i]);
        const double allowed =
            md.abs + (std::isfinite(ref.rgb[i]) ? md.rel * std::fabs(double(ref.rgb[i])) : 0.0);
        if (!(d <= allowed)) {
            ++bad;
            const double excess = std::isfinite(d) ? d - allowed : INFINITY;
            if (excess > worst_excess) worst_excess = excess, worst = i;
        }
    }
    if (bad)
        out.push_back("matches_double: " + std::to_string(bad) + " values beyond the tolerance; worst at " +
                      where(r, worst) + ": " + show(r.rgb[worst]) + " vs " + show(ref.rgb[worst]));
}

// The GL image against the CPU image of the same policy: the same non-finite values in the same places
// and, for the rest, OSL's idiff thresholds (compare.h).
void check_same_on_gl(const Render& gl, const Render& cpu, std::vector<std::string>& out) {
    if (!cpu.ok) return out.push_back("same_on_gl: the CPU render failed: " + cpu.error);
    ImageData a{cpu.width, cpu.height, cpu.rgb}, b{gl.width, gl.height, gl.rgb};
    for (size_t i = 0; i < a.rgb.size(); ++i) {
        const bool fa = std::isfinite(a.rgb[i]), fb = std::isfinite(b.rgb[i]);
        if (fa != fb || (!fa && difference(a.rgb[i], b.rgb[i]) != 0))
            return out.push_back("same_on_gl: non-finite values differ, first at " + where(gl, i) + ": CPU " +
                                 show(a.rgb[i]) + ", GL " + show(b.rgb[i]));
        if (!fa) a.rgb[i] = b.rgb[i] = 0;
    }
    CompareResult c = compare_images(a, b);
    if (!c.pass) out.push_back("same_on_gl: " + c.summary());
}

void check_values(const Expectations& e, const Render& r, std::vector<std::string>& out) {
    for (const PixelValue& p : e.values) {
        const std::string at = "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")";
        if (p.x < 0 || p.y < 0 || p.x >= r.width || p.y >= r.height) {
            out.push_back("value: pixel " + at + " is outside the image");
            continue;
        }
        const float* v = &r.rgb[3 * (size_t(p.y) * size_t(r.width) + size_t(p.x))];
        for (int k = 0; k < 3; ++k)
            if (!(std::fabs(double(v[k]) - p.rgb[k]) <= p.tol)) {
                out.push_back("value: pixel " + at + " is (" + show(v[0]) + ", " + show(v[1]) + ", " +
                              show(v[2]) + "), expected (" + show(p.rgb[0]) + ", " + show(p.rgb[1]) + ", " +
                              show(p.rgb[2]) + ") ± " + show(p.tol));
                break;
            }
    }
}

void check_bounded(const Expectations& e, const Render& r, std::vector<std::string>& out) {
    for (size_t i = 0; i < r.rgb.size(); ++i) {
        const double v = r.rgb[i];
        if ((e.min && !(v >= *e.min)) || (e.max && !(v <= *e.max)))
            return out.push_back("bounded: " + where(r, i) + " is " + show(v));
    }
}

// `reported`: lobe's per-material counts (RenderStats::numerics) are non-zero exactly when the image
// has a NaN, Inf or negative pixel. The GL back end counts nothing per material (`lobe render --backend
// gl` warns from the pixels it drew): there the CPU render of the same policy must report what the GL
// image shows.
void check_reported(const Expectations& e, const Render& r, const Render& reporter,
                    std::vector<std::string>& out) {
    const bool bad_image = !r.counts.clean();
    const bool said = reporter.reported_bad > 0;
    if (bad_image && !said)
        out.push_back("reported: " + std::to_string(r.counts.nan) + " NaN, " + std::to_string(r.counts.inf) +
                      " Inf, " + std::to_string(r.counts.negative) +
                      " negative pixels, and lobe reported none" +
                      (e.reported_material.empty() ? "" : " for material '" + e.reported_material + "'"));
    if (!bad_image && said)
        out.push_back("reported: lobe reported " + std::to_string(reporter.reported_bad) +
                      " bad samples but the image is finite and non-negative");
}

// A render that shows only the background proves nothing about the material.
bool drew_something(const HardCase& c, const Render& r) {
    std::array<float, 3> bg{0, 0, 0};
    const auto image = c.scene.find("image");
    if (image != c.scene.end() && image->contains("background"))
        for (int k = 0; k < 3; ++k) bg[k] = (*image)["background"][k].get<float>();
    for (size_t i = 0; i < r.rgb.size(); ++i)
        if (!(r.rgb[i] == bg[i % 3])) return true;
    return false;
}

std::vector<std::string> check(const HardCase& c, Backend b, const Render& r, const Render& ref,
                               const Render& cpu_same_policy) {
    const Expectations& e = c.expect;
    std::vector<std::string> out;
    if (e.error) {
        if (r.ok)
            out.push_back("error: rendered, expected an error matching /" + *e.error + "/");
        else if (!std::regex_search(r.error, std::regex(*e.error)))
            out.push_back("error: the message does not match /" + *e.error + "/: " + r.error);
        return out;
    }
    if (!r.ok) return {"render: failed: " + r.error};
    if (!drew_something(c, r)) out.push_back("drawn: every pixel is the background (the case tests nothing)");
    if (e.finite && (r.counts.nan || r.counts.inf))
        out.push_back("finite: " + std::to_string(r.counts.nan) + " NaN and " + std::to_string(r.counts.inf) +
                      " Inf pixels");
    if (e.nonnegative && r.counts.negative)
        out.push_back("nonnegative: " + std::to_string(r.counts.negative) + " negative pixels");
    // and lobe does not warn either (a bad sample the box filter hid, a bad vertex off screen)
    if (e.finite && e.nonnegative && !is_gl(b) && r.counts.clean() && r.reported_bad > 0)
        out.push_back("finite: the image is clean but lobe reported " + std::to_string(r.reported_bad) +
                      " bad samples");
    if (e.matches_double) check_matches_double(*e.matches_double, r, ref, out);
    if (e.same_on_gl && is_gl(b)) check_same_on_gl(r, cpu_same_policy, out);
    check_values(e, r, out);
    if (e.min || e.max) check_bounded(e, r, out);
    if (e.reported) check_reported(e, r, is_gl(b) ? cpu_same_policy : r, out);
    return out;
}

// The property names of failure messages ("matches_double: ..." -> "matches_double"), sorted, unique.
std::vector<std::string> failing_properties(const std::vector<std::string>& failures) {
    std::vector<std::string> p;
    for (const std::string& f : failures) p.push_back(f.substr(0, f.find(':')));
    std::sort(p.begin(), p.end());
    p.erase(std::unique(p.begin(), p.end()), p.end());
    return p;
}

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
}

// Samples lobe reported NaN, Inf or negative: over every material, or only `material`'s.
uint64_t reported_bad_samples(const RenderStats& stats, const std::string& material) {
    uint64_t n = 0;
    for (const MaterialNumerics& m : stats.numerics)
        if (material.empty() || m.material == material) n += m.nan + m.inf + m.negative;
    return n;
}

} // namespace

Render render_case(const HardCase& c, Backend b) {
    Render out;
    std::ostringstream diag;
    try {
        Scene scene = parse_scene(c.scene.dump(), cases_dir(), c.name + ".json");
        RenderOptions o;
        o.math = policy_of(b);
        o.threads = 1; // ctest runs the cases in parallel
        if (c.specialize) o.specialize = *c.specialize;
        raster::Framebuffer image;
        if (is_gl(b)) {
            GlRenderResult g = render_scene_gl(scene, c.name + ".json", o, diag);
            image = std::move(g.image); // no per-material counts: check_reported uses the CPU's
        } else {
            RenderResult cpu = render_scene(scene, c.name + ".json", o, diag);
            image = std::move(cpu.image);
            out.reported_bad = reported_bad_samples(cpu.stats, c.expect.reported_material);
        }
        out.ok = true;
        out.width = image.width;
        out.height = image.height;
        out.rgb.assign(image.rgb.begin(), image.rgb.end());
        out.counts = count_pixels(out.rgb);
    } catch (const std::exception& e) {
        out.error = e.what();
        if (!diag.str().empty()) out.error += "\n" + diag.str();
    }
    out.diag = diag.str();
    return out;
}

bool CaseResult::ok() const {
    for (const BackendResult& b : backends)
        if (!status_ok(b.status)) return false;
    return true;
}

const char* status_word(Status s) {
    switch (s) {
    case Status::Pass: return "pass";
    case Status::Fail: return "FAIL";
    case Status::KnownFailure: return "known failure";
    case Status::Limitation: return "limitation";
    case Status::UnexpectedPass: return "UNEXPECTED PASS";
    }
    return "?";
}

CaseResult run_case(const HardCase& c) {
    CaseResult res;
    res.hard_case = &c;
    std::map<Backend, Render> renders;
    for (Backend b : kBackends) renders[b] = render_case(c, b);
    const Render& ref = renders.at(Backend::CpuDouble);
    for (Backend b : kBackends) {
        BackendResult br;
        br.backend = b;
        br.render = renders.at(b);
        br.max_error = max_error_vs(br.render, ref);
        br.failures = check(c, b, br.render, ref, renders.at(cpu_backend_of(policy_of(b))));
        auto expected = c.expected_failures.find(b);
        if (expected == c.expected_failures.end())
            br.status = br.failures.empty() ? Status::Pass : Status::Fail;
        else if (br.failures.empty())
            br.status = Status::UnexpectedPass;
        else if (!expected->second.fails.empty() &&
                 failing_properties(br.failures) != expected->second.fails) {
            br.status = Status::Fail;
            br.failures.push_back("expected failure: it was " + join(expected->second.fails) + ", now " +
                                  join(failing_properties(br.failures)));
        } else
            br.status = expected->second.kind == ExpectedFailure::Limitation ? Status::Limitation
                                                                             : Status::KnownFailure;
        res.backends.push_back(std::move(br));
    }
    return res;
}

} // namespace lobe::hard_cases
