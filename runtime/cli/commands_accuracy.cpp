#include "runtime/cli/commands_accuracy.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "lang/analysis/local_error.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/compile_helpers.h"

namespace lobe {
namespace {

std::string fixed1(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", x);
    return buf;
}

std::string number(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", x);
    return buf;
}

// A value with 9 significant digits per component: enough to tell floats apart, short enough to read.
std::string value_text(const Constant& c) {
    if (!is_float_based(c.type)) return c.to_string();
    if (c.type == Type::Float) return number(c.v[0]);
    std::string s = "(";
    for (int k = 0; k < width(c.type); ++k) s += (k ? ", " : "") + number(c.v[k]);
    return s + ")";
}

std::string location(const SourceManager& sm, Span s) {
    if (!s.valid()) return "<no location>";
    const LineCol lc = sm.line_col(s.file, s.begin);
    return sm.file(s.file).name + ":" + std::to_string(lc.line) + ":" + std::to_string(lc.col);
}

// The source an op came from: its span's text, or the whole line (trimmed) where the span is an
// operator token (a binary op's location is its operator) or runs over several lines.
std::string source_text(const SourceManager& sm, Span s) {
    if (!s.valid()) return "";
    const LineCol a = sm.line_col(s.file, s.begin), b = sm.line_col(s.file, s.end);
    std::string t(sm.text(s));
    if (t.size() <= 2 || a.line != b.line) {
        t = std::string(sm.line_text(s.file, a.line));
        t.erase(0, t.find_first_not_of(" \t"));
    }
    constexpr size_t kMax = 60;
    if (t.size() > kMax) t = t.substr(0, kMax - 3) + "...";
    return t;
}

std::string worst_where(const Module& m, const LocalErrorReport& rep, const OpLocalError& e) {
    const AccuracySample& s = rep.samples[e.worst_sample];
    std::string kind(sample_kind_text(s.kind));
    if (s.kind != SampleKind::Uniform)
        kind += s.distance == 0 ? " (at the case itself)" : " (" + number(s.distance) + " rad away)";
    return kind + ": " + describe_sample(m, s);
}

std::string worst_values(const OpLocalError& e) {
    std::string ops;
    for (const Constant& c : e.worst_operands) ops += (ops.empty() ? "" : ", ") + value_text(c);
    return "operands " + ops + " -> double " + value_text(e.worst_double) + ", float " +
           value_text(e.worst_float);
}

std::string pad(std::string s, size_t w, bool right = false) {
    if (s.size() >= w) return s;
    return right ? std::string(w - s.size(), ' ') + s : s + std::string(w - s.size(), ' ');
}

// UTF-8 text (·, →) counts its bytes; the table pads only ASCII columns, so that is fine.
void print_table(const SourceManager& sm, const Module& m, const LocalErrorReport& rep, size_t shown) {
    std::cout << m.material << " (" << (m.form == MaterialForm::Brdf ? "brdf" : "surface")
              << " form): local error of " << rep.ops.size() << " float ops at " << rep.samples.size()
              << " shading points, in bits of float's 24; ranked by max, then mean\n";
    if (rep.failed > 0)
        std::cout << "note: " << rep.failed << " shading points failed to evaluate (a loop past its bound)\n";
    size_t wloc = 8, wop = 2;
    for (size_t k = 0; k < shown; ++k) {
        wloc = std::max(wloc, location(sm, rep.ops[k].loc).size());
        wop = std::max(wop, op_name(rep.ops[k].op).size());
    }
    std::cout << "rank   max  mean  " << pad("location", wloc) << "  file    " << pad("op", wop)
              << "  source\n";
    for (size_t k = 0; k < shown; ++k) {
        const OpLocalError& e = rep.ops[k];
        std::cout << pad(std::to_string(k + 1), 4, true) << pad(fixed1(e.max_bits), 6, true)
                  << pad(fixed1(e.mean_bits), 6, true) << "  " << pad(location(sm, e.loc), wloc) << "  "
                  << (e.in_material_file ? "own   " : "stdlib") << "  "
                  << pad(std::string(op_name(e.op)), wop) << "  " << source_text(sm, e.loc) << "\n";
        if (e.max_bits > 0)
            std::cout << "      worst: " << worst_where(m, rep, e) << "\n      " << worst_values(e) << "\n";
    }
    if (shown < rep.ops.size())
        std::cout << "(" << rep.ops.size() - shown << " more ops lose at most "
                  << fixed1(rep.ops[shown].max_bits) << " bits; --top 0 lists every op)\n";
}

nlohmann::ordered_json value_json(const Constant& c) {
    if (!is_float_based(c.type) || c.type == Type::Float) return c.v[0];
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (int k = 0; k < width(c.type); ++k) a.push_back(c.v[k]);
    return a;
}

// The worst evaluation: where (the hard case approached, the cosines, the parameters) and its values.
nlohmann::ordered_json worst_json(const Module& m, const LocalErrorReport& rep, const OpLocalError& e) {
    const AccuracySample& s = rep.samples[e.worst_sample];
    auto dot = [](const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
    nlohmann::ordered_json w;
    w["case"] = std::string(sample_kind_text(s.kind));
    w["distance_rad"] = s.distance;
    w["N.L"] = dot(s.N, s.L);
    w["N.V"] = dot(s.N, s.V);
    w["L.V"] = dot(s.L, s.V);
    w["params"] = nlohmann::ordered_json::object();
    for (size_t k = 0; k < m.params.size() && k < s.inputs.params.size(); ++k)
        w["params"][m.params[k].name] = value_json(s.inputs.params[k]);
    w["operands"] = nlohmann::ordered_json::array();
    for (const Constant& c : e.worst_operands) w["operands"].push_back(value_json(c));
    w["double"] = value_json(e.worst_double);
    w["float"] = value_json(e.worst_float);
    return w;
}

nlohmann::ordered_json to_json(const SourceManager& sm, const Module& m, const LocalErrorReport& rep,
                               size_t shown) {
    nlohmann::ordered_json jm;
    jm["name"] = m.material;
    jm["form"] = m.form == MaterialForm::Brdf ? "brdf" : "surface";
    jm["samples"] = rep.samples.size();
    jm["failed"] = rep.failed;
    jm["measured_ops"] = rep.ops.size();
    jm["ops"] = nlohmann::ordered_json::array();
    for (size_t k = 0; k < shown; ++k) {
        const OpLocalError& e = rep.ops[k];
        nlohmann::ordered_json j;
        j["rank"] = k + 1;
        j["max_bits"] = std::stod(fixed1(e.max_bits));
        j["mean_bits"] = std::stod(fixed1(e.mean_bits));
        j["evaluations"] = e.count;
        j["location"] = location(sm, e.loc);
        j["in_material_file"] = e.in_material_file;
        j["op"] = std::string(op_name(e.op));
        j["source"] = source_text(sm, e.loc);
        if (e.max_bits > 0) j["worst"] = worst_json(m, rep, e);
        jm["ops"].push_back(j);
    }
    return jm;
}

} // namespace

void add_accuracy_options(CLI::App& check, AccuracyOptions& o) {
    CLI::Option* acc = check.add_flag("--accuracy", o.enabled,
                                      "rank the material's float ops by the bits each loses (local error "
                                      "against double, docs/local_error.md)");
    check.add_option("--samples", o.samples, "with --accuracy: shading points to sample (default 4096)")
        ->check(CLI::Range(1, 1 << 20))
        ->needs(acc);
    check.add_option("--seed", o.seed, "with --accuracy: the seed of the sample set (default 1)")->needs(acc);
    check.add_option("--top", o.top, "with --accuracy: ops to list (default 10; 0: all)")
        ->check(CLI::NonNegativeNumber)
        ->needs(acc);
    check.add_flag("--json", o.json, "with --accuracy: print the report as JSON")->needs(acc);
    check.add_option("--material,-m", o.material, "with --accuracy: only this material")->needs(acc);
}

int run_accuracy(const Compilation& comp, const std::string& file, const AccuracyOptions& o) {
    std::vector<const MaterialDecl*> mats;
    if (int r = select_materials(comp, o.material, mats); r != kExitOk) return r;
    nlohmann::ordered_json out;
    out["file"] = file;
    out["materials"] = nlohmann::ordered_json::array();
    if (mats.empty() && !o.json) std::cout << file << ": no material to measure\n";
    for (size_t i = 0; i < mats.size(); ++i) {
        std::string err;
        const Module m = local_error_module(comp.lower(*mats[i], MathPolicy::Double), &err);
        if (!err.empty()) {
            std::cerr << "lobe: internal error: " << err << "\n";
            return kExitInternal;
        }
        LocalErrorOptions lo;
        lo.samples = o.samples;
        lo.seed = o.seed;
        const LocalErrorReport rep = measure_local_error(m, lo);
        const size_t shown = o.top == 0 ? rep.ops.size() : std::min<size_t>(o.top, rep.ops.size());
        if (o.json) {
            out["materials"].push_back(to_json(comp.sources(), m, rep, shown));
        } else {
            if (i > 0) std::cout << "\n";
            print_table(comp.sources(), m, rep, shown);
        }
    }
    if (o.json) std::cout << out.dump(2) << "\n";
    return kExitOk;
}

} // namespace lobe
