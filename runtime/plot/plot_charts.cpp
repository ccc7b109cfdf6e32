#include "runtime/plot/plot_charts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lobe::plot {
namespace {

std::string number(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
}

// A step of 1, 2 or 5 × 10^k giving about `n` intervals over [0, hi].
double nice_step(double hi, int n) {
    const double raw = hi / n, p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0})
        if (m * p >= raw) return m * p;
    return 10 * p;
}

double finite_max(const std::vector<glm::dvec3>& v) {
    double m = 0;
    for (const glm::dvec3& c : v)
        for (int k = 0; k < 3; ++k)
            if (std::isfinite(c[k])) m = std::max(m, c[k]);
    return m;
}

bool grey(const std::vector<glm::dvec3>& v) {
    return std::all_of(v.begin(), v.end(), [](const glm::dvec3& c) { return c.x == c.y && c.y == c.z; });
}

// One line per channel, or one black line named `grey_name` when the channels agree everywhere.
// `at(k, c)` is the point of sample k in channel c.
template <class At>
std::vector<ChartLine> channel_lines(const std::vector<glm::dvec3>& v, const std::string& grey_name, At at) {
    std::vector<ChartLine> out;
    const bool one = grey(v);
    const char* names[] = {"R", "G", "B"};
    const Rgb colours[] = {{0.85, 0.1, 0.1}, {0.1, 0.6, 0.1}, {0.1, 0.25, 0.9}};
    for (int c = 0; c < (one ? 1 : 3); ++c) {
        ChartLine l;
        l.name = one ? grey_name : names[c];
        l.colour = one ? Rgb{0, 0, 0} : colours[c];
        for (size_t k = 0; k < v.size(); ++k) l.points.push_back(at(k, c));
        out.push_back(std::move(l));
    }
    return out;
}

ChartLine ray(double theta_deg, double r, const std::string& name, Rgb colour) {
    const double t = theta_deg * M_PI / 180;
    return {name, colour, 1.2, true, {{0, 0}, {r * std::sin(t), r * std::cos(t)}}};
}

} // namespace

std::string params_summary(const BrdfSetup& b) {
    std::string out;
    for (size_t i = 0; i < b.module.params.size() && i < b.params.size(); ++i) {
        const Constant& c = b.params[i];
        std::string v;
        const int n = width(c.type);
        for (int k = 0; k < n; ++k)
            v += (k ? ", " : "") +
                 (c.type == Type::Bool ? std::string(c.v[0] ? "true" : "false") : number(c.v[k]));
        out += (out.empty() ? "" : ", ") + b.module.params[i].name + " = " + (n > 1 ? "(" + v + ")" : v);
    }
    return out.empty() ? "no parameters" : out;
}

Chart polar_chart(const BrdfSetup& b, const PolarData& d, const PolarStyle& style) {
    Chart c;
    const double fmax = finite_max(d.f);
    // radius of a value, and the rings
    double top = 1, step = 0.25;
    std::vector<std::pair<double, std::string>> rings; // radius, label
    if (style.log_radius) {
        top = std::pow(10.0, std::ceil(std::log10(fmax > 0 ? fmax : 1.0)));
        for (int k = 0; k < style.decades; ++k)
            rings.push_back({1.0 - double(k) / style.decades, number(top * std::pow(10.0, -k))});
    } else {
        step = nice_step(fmax > 0 ? fmax : 1.0, 4);
        top = step * std::ceil((fmax > 0 ? fmax : 1.0) / step);
        for (double r = step; r <= top * (1 + 1e-9); r += step) rings.push_back({r / top, number(r)});
    }
    const double decades = style.decades;
    auto radius = [&](double f) -> double {
        if (!std::isfinite(f)) return NAN;
        if (!style.log_radius) return f / top;
        if (f <= 0) return 0.0;
        return std::max(0.0, 1.0 + std::log10(f / top) / decades);
    };
    for (const auto& [r, label] : rings) {
        ChartLine ring{"", {0.82, 0.82, 0.82}, 0.8, false, {}};
        for (int k = -90; k <= 90; k += 2)
            ring.points.push_back({r * std::sin(k * M_PI / 180), r * std::cos(k * M_PI / 180)});
        c.guides.push_back(std::move(ring));
        c.notes.push_back({r, -0.045, label});
    }
    c.guides.push_back({"", {0.5, 0.5, 0.5}, 1.0, false, {{-1.05, 0}, {1.05, 0}}}); // the surface
    c.guides.push_back(ray(0, 1.05, "normal N", {0.45, 0.45, 0.45}));
    c.guides.push_back(ray(-d.theta_i, 1.05, "to the light L", {0.9, 0.55, 0.0}));
    c.guides.push_back(ray(d.theta_i, 1.05, "mirror direction", {0.55, 0.2, 0.7}));
    for (int a : {-60, -30, 30, 60})
        c.notes.push_back(
            {1.1 * std::sin(a * M_PI / 180), 1.1 * std::cos(a * M_PI / 180), number(std::abs(a)) + "°"});
    const std::string what = d.times_cos ? "f · cos θo" : "f";
    c.curves = channel_lines(d.f, what, [&](size_t k, int ch) {
        const double r = radius(d.f[k][ch]), t = d.theta_o[k] * M_PI / 180;
        return std::array<double, 2>{r * std::sin(t), r * std::cos(t)};
    });
    c.x_min = -1.2, c.x_max = 1.2, c.y_min = -0.1, c.y_max = 1.2;
    c.equal_aspect = true;
    c.frame = false;
    c.height = 480; // the half-disc is twice as wide as high: less paper below it
    c.title = b.module.material + ": the lobe in the plane of incidence, θi = " + number(d.theta_i) + "°";
    c.subtitle = params_summary(b) + "; φ = " + number(b.phi_deg) + "°";
    c.x_label = std::string("radius: ") + what + " (1/sr), " +
                (style.log_radius ? "log, " + number(style.decades) + " decades" : "linear");
    return c;
}

Chart albedo_chart(const BrdfSetup& b, const AlbedoData& d) {
    Chart c;
    const double top = std::max(1.1, 1.05 * finite_max(d.rho));
    const double step = nice_step(top, 5);
    c.x_min = 0, c.x_max = 90, c.y_min = 0, c.y_max = step * std::ceil(top / step);
    for (int t = 0; t <= 90; t += 15) c.x_ticks.push_back({double(t), number(t) + "°"});
    for (double y = 0; y <= c.y_max * (1 + 1e-9); y += step) c.y_ticks.push_back({y, number(y)});
    c.guides.push_back({"white furnace ρ = 1", {0.4, 0.4, 0.4}, 1.2, true, {{0, 1}, {90, 1}}});
    c.curves = channel_lines(d.rho, "ρ", [&](size_t k, int ch) {
        return std::array<double, 2>{d.theta_v[k], d.rho[k][ch]};
    });
    char err[32];
    std::snprintf(err, sizeof err, "%.1e", d.max_error());
    c.title = b.module.material + ": directional albedo";
    c.subtitle = params_summary(b) + "; " + std::string(env_scheme_name(d.scheme)) + " rule, " +
                 number(d.directions) + " directions, error ≤ " + err;
    c.x_label = "θv (view angle from N)";
    c.y_label = "ρ(θv) = ∫ f(L, V) cos θL dωL";
    return c;
}

Chart sphere_chart(const BrdfSetup& b, ChartImage image, const std::string& lighting) {
    Chart c;
    c.frame = false;
    c.width = std::max(image.width + 40, 480);
    c.height = image.height + 62 + 24;
    c.image = std::move(image);
    c.title = b.module.material + ": lit sphere";
    c.subtitle = params_summary(b) + "; " + lighting;
    return c;
}

} // namespace lobe::plot
