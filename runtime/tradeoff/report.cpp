#include "runtime/tradeoff/report.h"

#include "runtime/tradeoff/pareto.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace lobe::tradeoff {

namespace {

void check_knobs(const Row& row) {
    for (const auto& [name, value] : row.knobs)
        if (std::find(knob_names.begin(), knob_names.end(), name) == knob_names.end())
            throw std::invalid_argument("tradeoff report: row '" + row.config + "' has unknown knob '" +
                                        name + "'");
}

std::string knob_value(const Row& row, std::string_view knob) {
    auto it = row.knobs.find(std::string(knob));
    return it == row.knobs.end() ? std::string() : it->second;
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) {
        if (c == '"') q += '"';
        q += c;
    }
    return q + '"';
}

std::string md_cell(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '|')
            out += "\\|";
        else if (c == '\n' || c == '\r')
            out += ' ';
        else
            out += c;
    }
    return out;
}

std::vector<double> numbers(const Row& r) {
    return {r.time_ms, r.rmse, r.max_abs, r.psnr, r.ssim};
}

} // namespace

void mark_front(Table& table) {
    const double nan = std::numeric_limits<double>::quiet_NaN(); // never on the front
    std::vector<Cost> costs;
    for (const Row& r : table.rows)
        costs.push_back(r.is_reference ? Cost{nan, nan} : Cost{r.time_ms, r.rmse});
    std::vector<bool> front = pareto_front(costs);
    for (size_t i = 0; i < table.rows.size(); ++i) table.rows[i].on_front = front[i];
}

std::string format_number(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

std::string write_csv(const Table& table) {
    std::string out = "config";
    for (std::string_view k : knob_names) out += "," + std::string(k);
    out += ",time_ms,rmse,max_abs,psnr,ssim\n";
    for (const Row& r : table.rows) {
        check_knobs(r);
        out += csv_field(r.config);
        for (std::string_view k : knob_names) out += "," + csv_field(knob_value(r, k));
        for (double v : numbers(r)) out += "," + format_number(v);
        out += "\n";
    }
    return out;
}

std::string write_markdown(const Table& table, const std::vector<std::string>& readings) {
    std::string out = "| front | config |";
    for (std::string_view k : knob_names) out += " " + std::string(k) + " |";
    out += " time_ms | rmse | max_abs | psnr | ssim |\n|:-:|---|";
    for (size_t i = 0; i < knob_names.size(); ++i) out += "---|";
    out += "--:|--:|--:|--:|--:|\n";
    for (const Row& r : table.rows) {
        check_knobs(r);
        out += std::string("| ") + (r.on_front ? "✓" : "") + " | " +
               md_cell(r.config + (r.is_reference ? " (reference)" : "")) + " |";
        for (std::string_view k : knob_names) out += " " + md_cell(knob_value(r, k)) + " |";
        for (double v : numbers(r)) out += " " + format_number(v) + " |";
        out += "\n";
    }
    if (!readings.empty()) {
        out += "\n";
        for (const std::string& s : readings) out += "- " + s + "\n";
    }
    return out;
}

} // namespace lobe::tradeoff
