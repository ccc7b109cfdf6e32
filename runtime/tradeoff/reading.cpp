#include "runtime/tradeoff/reading.h"

#include "runtime/tradeoff/fit.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace lobe::tradeoff {

namespace {

std::string fmt(const char* f, double v) {
    char buf[48];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

std::string ratio(double r) {
    return fmt(r < 10 ? "%.2g×" : "%.0f×", r);
}

std::string fit_text(const char* what, const PowerFit& f) {
    if (!f.ok()) return std::string(what) + ": too few points to fit";
    return std::string(what) + " ∝ N^" + fmt("%.2f", f.slope) + " (r² " + fmt("%.2f", f.r2) + ")";
}

bool positive_number(const std::string& s, double& v) {
    if (s.empty()) return false;
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && std::isfinite(v) && v > 0;
}

} // namespace

std::string numeric_reading(std::string_view knob, const std::vector<double>& n,
                            const std::vector<double>& time_ms, const std::vector<double>& error) {
    PowerFit e = fit_power_law(n, error), t = fit_power_law(n, time_ms);
    std::string s = std::string(knob) + ": " + fit_text("error", e) + ", " + fit_text("time", t);
    if (e.ok() && t.ok()) {
        // a slope this flat halves the error only at absurd N: the knob is not what limits the error
        if (e.slope < -0.05)
            s += "; " + ratio(std::pow(2.0, -t.slope / e.slope)) + " time per halving of error";
        else
            s += "; error does not fall with N (another knob limits it)";
    }
    return s;
}

std::string categorical_reading(std::string_view knob, const std::vector<Option>& options, size_t baseline) {
    if (baseline >= options.size()) throw std::invalid_argument("categorical_reading: baseline out of range");
    const Option& base = options[baseline];
    std::string s = std::string(knob) + ":";
    bool first = true;
    for (size_t i = 0; i < options.size(); ++i) {
        if (i == baseline) continue;
        const Option& o = options[i];
        s += first ? " " : "; ";
        first = false;
        s += o.value + " is ";
        if (!(o.time_ms > 0 && base.time_ms > 0 && std::isfinite(o.time_ms) && std::isfinite(base.time_ms)))
            s += "of unknown speed against " + base.value;
        else if (o.time_ms < base.time_ms)
            s += ratio(base.time_ms / o.time_ms) + " faster than " + base.value;
        else if (o.time_ms > base.time_ms)
            s += ratio(o.time_ms / base.time_ms) + " slower than " + base.value;
        else
            s += "as fast as " + base.value;
        if (o.error == 0)
            s += std::string(", error 0") + (o.is_reference ? " (reference)" : "");
        else if (base.error > 0 && std::isfinite(base.error))
            s += o.error == base.error ? " at the same error"
                                       : " at " + ratio(o.error / base.error) + " its error";
        else
            s += ", error " + format_number(o.error);
    }
    if (first) s += " only " + base.value + " was run";
    return s;
}

std::string knob_reading(const Table& table, const Series& series) {
    std::vector<const Row*> rows;
    for (size_t i : series.rows) {
        if (i >= table.rows.size()) throw std::invalid_argument("knob_reading: row index out of range");
        rows.push_back(&table.rows[i]);
    }
    const std::string& knob = series.knob.empty() ? series.name : series.knob;
    std::vector<double> n, time, error;
    bool numeric = !rows.empty();
    for (const Row* r : rows) {
        auto it = r->knobs.find(knob);
        double v = 0;
        numeric = numeric && it != r->knobs.end() && positive_number(it->second, v);
        n.push_back(v);
        time.push_back(r->time_ms);
        error.push_back(r->rmse);
    }
    if (numeric) return numeric_reading(series.name, n, time, error);
    std::vector<Option> options;
    for (const Row* r : rows) {
        auto it = r->knobs.find(knob);
        options.push_back(
            {it == r->knobs.end() ? r->config : it->second, r->time_ms, r->rmse, r->is_reference});
    }
    if (options.empty()) return series.name + ": no rows";
    return categorical_reading(series.name, options, 0);
}

} // namespace lobe::tradeoff
