#include "lang/analysis/numerics_report.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <algorithm>

#include "lang/pipeline.h"

namespace lobe {
namespace {

using range::AbsVal;
using range::Itv;
using NdotL = NumericsAssumptions::NdotL;

enum class Hazard { Inf, NaN, Neg };
constexpr Hazard kHazards[] = {Hazard::Inf, Hazard::NaN, Hazard::Neg};

bool has(const AbsVal& v, Hazard h) {
    return h == Hazard::Inf ? v.may_inf() : h == Hazard::NaN ? v.may_nan() : v.may_neg();
}
const Inst* origin_of(const Origins& o, Hazard h) {
    return h == Hazard::Inf ? o.inf : h == Hazard::NaN ? o.nan : o.neg;
}
bool clean(const NumericsResult& r, bool sign_matters = true) {
    return r.analysed && !has(r.output, Hazard::Inf) && !has(r.output, Hazard::NaN) &&
           !(sign_matters && has(r.output, Hazard::Neg));
}

std::string op_text(Op op) {
    switch (op) {
    case Op::Add: return "+";
    case Op::Sub: return "-";
    case Op::Mul: return "*";
    case Op::Div: return "/";
    case Op::Neg: return "unary -";
    default: return std::string(op_name(op));
    }
}

// Float (or int) values in order as integers, so that a bisection finds a threshold exactly.
struct Ordinals {
    bool is_int, is_double;
    int64_t of(double x) const {
        if (is_int) return static_cast<int64_t>(x);
        if (is_double) {
            int64_t i = std::bit_cast<int64_t>(x);
            return i >= 0 ? i : INT64_MIN - i;
        }
        int32_t i = std::bit_cast<int32_t>(static_cast<float>(x));
        return i >= 0 ? i : static_cast<int64_t>(INT32_MIN) - i;
    }
    double at(int64_t o) const {
        if (is_int) return static_cast<double>(o);
        if (is_double) return std::bit_cast<double>(o >= 0 ? o : INT64_MIN - o);
        return std::bit_cast<float>(static_cast<int32_t>(o >= 0 ? o : static_cast<int64_t>(INT32_MIN) - o));
    }
};

class Checker {
  public:
    Checker(const Module& m, const NumericsOptions& opts) : m_(m), opts_(opts), math_(m.math) {}

    NumericsCheck run() {
        NumericsCheck out;
        out.material = m_.material;
        const bool brdf = m_.form == MaterialForm::Brdf;
        NumericsAssumptions a;
        a.light_max = opts_.light_max;
        a.position = opts_.position;
        a.params.resize(m_.params.size());
        if (brdf) a.n_dot_l = NdotL::NonNegative;
        // first without N·V >= 0 (the phong rate's interpolated normals may face slightly away)
        NumericsResult r = analyze(a, true, kProofBudget);
        if (!r.analysed) {
            out.analysed = false;
            return out;
        }
        if (!clean(r)) {
            NumericsAssumptions b = a;
            b.n_dot_v = true;
            NumericsResult rb = analyze(b, true, kProofBudget);
            a = b, r = std::move(rb);
        }
        out.output = r.output;
        out.proven = clean(r);
        report(out, r, a, true, "");
        if (brdf) { // the renderer evaluates the brdf for lights below the horizon too, times 0
            NumericsAssumptions below = a;
            below.n_dot_l = NdotL::Negative;
            NumericsResult rb = analyze(below, false, kProofBudget);
            if (!clean(rb, false)) out.proven = false;
            report(out, rb, below, false,
                   " for a light below the horizon (N·L < 0), where the renderer multiplies the brdf by "
                   "max(N·L, 0) = 0 and Inf·0 is NaN");
        }
        out.assumptions = assumptions_text(a, r);
        return out;
    }

  private:
    static constexpr int kProofBudget = 400, kBlameBudget = 24; // analyses per question

    // The analysis over the parameter box; where it is not clean, the box is split in two along a
    // scalar parameter, and so on while the budget lasts: the join of the pieces' results (the
    // pieces cover the box, so the join is as sound as one analysis, and often much tighter).
    NumericsResult analyze(const NumericsAssumptions& a, bool sign_matters, int budget) const {
        NumericsResult r = analyze_numerics(m_, a);
        return split(a, std::move(r), sign_matters, --budget, 0);
    }

    NumericsResult split(const NumericsAssumptions& a, NumericsResult r, bool sign, int& budget,
                         int depth) const {
        if (!r.analysed || clean(r, sign) || budget <= 0 || depth >= 40) return r;
        struct Cut {
            size_t param;
            NumericsAssumptions half[2];
            NumericsResult res[2];
            int score = -1;
            double width = range::kInf;
        };
        std::optional<Cut> best;
        for (size_t k = 0; k < m_.params.size() && budget >= 2; ++k) {
            const IrParam& p = m_.params[k];
            if (!(p.type == Type::Float || p.type == Type::Int) || !uses(k)) continue;
            const Itv full = a.params[k] ? *a.params[k] : param_value(math_, p, std::nullopt).c[0];
            if (full.empty() || full.lo == full.hi || !std::isfinite(full.hi - full.lo)) continue;
            double mid = p.type == Type::Int ? std::floor((full.lo + full.hi) / 2)
                                             : math_.round_down((full.lo + full.hi) / 2);
            if (mid <= full.lo && p.type != Type::Int) continue;
            Cut c;
            c.param = k;
            const Itv parts[2] = {Itv::of(full.lo, mid),
                                  Itv::of(p.type == Type::Int ? mid + 1 : mid, full.hi)};
            c.score = 0;
            c.width = 0;
            for (int h = 0; h < 2; ++h) {
                c.half[h] = a;
                c.half[h].params[k] = parts[h];
                c.res[h] = analyze_numerics(m_, c.half[h]);
                --budget;
                c.score += clean(c.res[h], sign);
                const Itv hull = c.res[h].output.hull();
                c.width += hull.empty() ? 0 : std::min(hull.hi - hull.lo, 1e300);
            }
            if (!best || c.score > best->score || (c.score == best->score && c.width < best->width))
                best = std::move(c);
        }
        if (!best) return r;
        NumericsResult out;
        for (int h = 0; h < 2; ++h) {
            NumericsResult piece = split(best->half[h], std::move(best->res[h]), sign, budget, depth + 1);
            out = h == 0 ? std::move(piece) : merge(std::move(out), piece, sign);
        }
        return out;
    }

    // The join of two pieces' results; the origins of the first piece that is not clean.
    // The join of two pieces' outputs; origins and values (what the warnings quote) of the first
    // piece that is not clean, so that a warning's operand ranges are those that cause it.
    static NumericsResult merge(NumericsResult a, const NumericsResult& b, bool sign) {
        if (clean(a, sign) && !clean(b, sign)) a.output_origins = b.output_origins, a.values = b.values;
        a.output = range::join(a.output, b.output);
        for (int k : b.unranged_params)
            if (std::find(a.unranged_params.begin(), a.unranged_params.end(), k) == a.unranged_params.end())
                a.unranged_params.push_back(k);
        a.analysed = a.analysed && b.analysed;
        return a;
    }

    std::string assumptions_text(const NumericsAssumptions& a, const NumericsResult& r) const {
        std::string s;
        if (opts_.prepared)
            s = "scene " + opts_.scene_name + ": its lights, parameters and surfaces; N, V unit";
        else if (m_.form == MaterialForm::Brdf)
            s = "L, V, N unit; N·L ≥ 0";
        else
            s = "N, V unit; one light, colour in [0, " + format_number(a.light_max, false) +
                "]; ambient, environment in [0, " + format_number(a.light_max, false) + "]";
        if (a.n_dot_v) s += "; N·V ≥ 0";
        s += "; params in their ranges";
        std::string open;
        for (int k : r.unranged_params) open += (open.empty() ? "" : ", ") + m_.params[k].name;
        if (!open.empty()) s += " (no range: " + open + ")";
        return s;
    }

    std::string range_of(const NumericsResult& r, ValueId v) const {
        return v < r.values.size() ? range::to_string(r.values[v]) : "?";
    }

    std::string describe(const Inst& i, const NumericsResult& r, Hazard h) const {
        if (i.op == Op::Param) {
            const IrParam& p = m_.params[i.imm];
            if (!(p.lo && p.hi))
                return "parameter '" + p.name + "' declares no range, so it may be any float (±inf included)";
            return "parameter '" + p.name + "' may be negative: its range is [" + p.lo->to_string() + ", " +
                   p.hi->to_string() + "]";
        }
        if (i.op == Op::LightField) return "light.distance is +inf for a directional light";
        const char* verb = h == Hazard::Inf   ? "may overflow to Inf"
                           : h == Hazard::NaN ? "may be NaN"
                                              : "may be negative";
        std::string s = "'" + op_text(i.op) + "' " + verb + ": ";
        if (i.args.empty()) return s + "it is " + range_of(r, i.result);
        s += i.args.size() == 1 ? "of " : "with operands ";
        for (size_t k = 0; k < i.args.size(); ++k)
            s += (k == 0 ? "" : k + 1 == i.args.size() ? " and " : ", ") + range_of(r, i.args[k]);
        return s + " it gives " + range_of(r, i.result);
    }

    // The parameters whose values lead to the hazard: restricting one to part of its range removes
    // it. Each is reported with the part that keeps it (found by bisection over the float values).
    std::string blame(const NumericsAssumptions& base, Hazard h, const Inst* origin) const {
        std::string out;
        for (size_t k = 0; k < m_.params.size(); ++k) {
            const IrParam& p = m_.params[k];
            if (p.type == Type::Bool ||
                (origin && origin->op == Op::Param && origin->imm == static_cast<int>(k)))
                continue;
            const Itv full = base.params[k] ? *base.params[k] : param_value(math_, p, std::nullopt).c[0];
            if (full.empty() || full.lo == full.hi || !uses(k)) continue;
            auto bad = [&](double lo, double hi) {
                NumericsAssumptions a = base;
                a.params[k] = Itv::of(lo, hi);
                return has(analyze(a, h == Hazard::Neg, kBlameBudget).output, h);
            };
            const Ordinals ord{p.type == Type::Int, math_.is_double};
            const int64_t olo = ord.of(full.lo), ohi = ord.of(full.hi), omid = olo + (ohi - olo) / 2;
            const bool low_bad = bad(full.lo, ord.at(omid)), high_bad = bad(ord.at(omid), full.hi);
            if (low_bad == high_bad) continue; // both halves (not this parameter alone) or neither
            // the threshold: [lo, t] clean and [lo, t + 1] bad (or mirrored)
            int64_t good = omid, badv = high_bad ? ohi : olo;
            while (std::llabs(badv - good) > 1) {
                const int64_t mid = good + (badv - good) / 2;
                const bool b = high_bad ? bad(full.lo, ord.at(mid)) : bad(ord.at(mid), full.hi);
                (b ? badv : good) = mid;
            }
            const double lo = high_bad ? ord.at(badv) : full.lo, hi = high_bad ? full.hi : ord.at(badv);
            out += (out.empty() ? "" : "; ") + p.name + " in " + range::to_string(Itv::of(lo, hi));
        }
        return out;
    }

    bool uses(size_t param) const {
        bool used = false;
        for_each_inst(m_.functions[m_.entry].body, [&](const Inst& i) {
            used = used || (i.op == Op::Param && i.imm == static_cast<int>(param));
        });
        return used;
    }

    void report(NumericsCheck& out, const NumericsResult& r, const NumericsAssumptions& a, bool sign_matters,
                const std::string& when) {
        std::optional<size_t> inf_warning;
        for (Hazard h : kHazards) {
            if (!has(r.output, h) || (h == Hazard::Neg && !sign_matters)) continue;
            const Inst* o = origin_of(r.output_origins, h);
            if (o && !reported_.insert({o, h}).second) continue; // the same origin, already said (N·L >= 0)
            if (h == Hazard::NaN && inf_warning && o && nan_from_inf(r, *o)) { // 0 · Inf, inf - inf: a note
                Diagnostics::note(out.warnings[*inf_warning], o->loc.valid() ? o->loc : m_.loc,
                                  "where it reaches this '" + op_text(o->op) + "', it makes NaN");
                continue;
            }
            if (h == Hazard::Inf) inf_warning = out.warnings.size();
            Diagnostic d;
            d.severity = Severity::Warning;
            d.span = o && o->loc.valid() ? o->loc : m_.loc;
            d.message =
                (o ? describe(*o, r, h) : std::string("the output may be Inf, NaN or negative")) + when;
            // an op the pipeline built (reflection equation, lights) carries the material's name or nothing
            if (o && (!o->loc.valid() || (o->loc.file == m_.loc.file && o->loc.begin == m_.loc.begin)))
                d.message =
                    "in the renderer's part of the shader (reflection equation, lights): " + d.message;
            const std::string what = h == Hazard::Inf ? "Inf" : h == Hazard::NaN ? "NaN" : "negative";
            Diagnostics::note(d, {},
                              "so the output of '" + m_.material + "' may be " + what + ": it is " +
                                  range::to_string(r.output));
            const std::string inputs = blame(a, h, o);
            if (!inputs.empty()) Diagnostics::note(d, {}, "inputs that lead to it: " + inputs);
            for (int k : r.unranged_params)
                Diagnostics::note(
                    d, m_.params[k].loc,
                    "parameter '" + m_.params[k].name +
                        "' declares no range: the analysis assumes any float (write `in [lo, hi]`)");
            out.warnings.push_back(std::move(d));
        }
    }

    // The NaN starts at an op one of whose operands may be infinite (0 · Inf, Inf - Inf, ...).
    static bool nan_from_inf(const NumericsResult& r, const Inst& o) {
        for (ValueId a : o.args)
            if (a < r.values.size() && r.values[a].may_inf()) return true;
        return false;
    }

    const Module& m_;
    const NumericsOptions& opts_;
    range::Math math_;
    std::set<std::pair<const Inst*, Hazard>> reported_;
};

} // namespace

std::string NumericsCheck::summary() const {
    if (!analysed) return material + ": not analysed (the module still has calls)";
    const std::string out = range::to_string(output);
    if (proven)
        return material + ": output proven finite and non-negative, " + out + " (" + assumptions + ")";
    return material + ": not proven finite and non-negative (" + std::to_string(warnings.size()) +
           (warnings.size() == 1 ? " warning" : " warnings") + "; output " + out + "; " + assumptions + ")";
}

NumericsCheck check_numerics(const Module& m, const NumericsOptions& opts) {
    if (opts.prepared) return Checker(m, opts).run();
    std::string err;
    Module lib = library_module(m, &err); // -O2: inlined, what the back ends run
    if (!err.empty()) {
        NumericsCheck out;
        out.material = m.material;
        out.analysed = false;
        return out;
    }
    return Checker(lib, opts).run();
}

} // namespace lobe
