#include "lang/analysis/local_error.h"

#include <algorithm>
#include <limits>
#include <cmath>
#include <map>
#include <tuple>

#include "lang/ir/op_table.h"
#include "lang/passes/passes.h"

namespace lobe {
namespace {

// The spacing of floats at magnitude x: 2^(e - 23) for x in [2^e, 2^(e+1)), 2^-149 below the normals.
double float_ulp(double x) {
    if (x < std::numeric_limits<float>::min()) return std::ldexp(1.0, -149);
    return std::ldexp(1.0, std::ilogb(x) - 23);
}

// Where the worst evaluation of one source op so far happened, and the running totals.
struct Totals {
    Op op = Op::Const;
    Type type = Type::Void;
    Span loc;
    long long count = 0;
    double sum = 0, max = -1;
    int worst_sample = -1;
    std::vector<Constant> worst_operands;
    Constant worst_double, worst_float;
};

using Key = std::tuple<uint32_t, uint32_t, uint32_t, Op>; // file, begin, end, op

class Recorder : public EvalObserver {
  public:
    std::map<Key, Totals> totals;
    int sample = 0;

    void on_inst(const Function&, const Inst& inst, std::span<const Constant> args,
                 const Constant* result) override {
        if (!result || !measures_local_error(inst.op, inst.type)) return;
        Constant computed;
        const double bits = op_bits_lost(inst, args, *result, &computed);
        auto [it, fresh] = totals.try_emplace(Key{inst.loc.file, inst.loc.begin, inst.loc.end, inst.op});
        Totals& t = it->second;
        if (fresh) t.op = inst.op, t.type = inst.type, t.loc = inst.loc;
        ++t.count;
        t.sum += bits;
        if (bits > t.max) { // the first sample that reaches the maximum: deterministic
            t.max = bits;
            t.worst_sample = sample;
            t.worst_operands.assign(args.begin(), args.end());
            t.worst_double = *result;
            t.worst_float = computed;
        }
    }
};

} // namespace

double bits_lost(std::span<const double> exact, std::span<const float> computed) {
    double err = 0, scale = 0;
    for (size_t k = 0; k < exact.size(); ++k) {
        const double x = exact[k];
        const float f = computed[k];
        if (std::isnan(x)) {
            if (!std::isnan(f)) return kFloatBits;
        } else if (std::isinf(x)) {
            if (f != x) return kFloatBits;
        } else {
            const float r = static_cast<float>(x);
            if (!std::isfinite(f) || !std::isfinite(r)) return kFloatBits; // non-finite float, or overflow
            err = std::max(err, std::fabs(static_cast<double>(f) - r));
            scale = std::max(scale, std::fabs(static_cast<double>(r)));
        }
    }
    if (err == 0) return 0;
    // a relative error of 100 % or more: not one bit is right (below the normals, where float holds
    // fewer bits, the ulps say it: 0 for the smallest subnormal is 1 ulp)
    if (err >= scale && scale >= std::numeric_limits<float>::min()) return kFloatBits;
    return std::min(kFloatBits, std::log2(1 + err / float_ulp(scale)));
}

double bits_lost(double exact, float computed) {
    return bits_lost(std::span<const double>(&exact, 1), std::span<const float>(&computed, 1));
}

bool measures_local_error(Op op, Type result) {
    if (!is_float_based(result)) return false;
    const Shape shape = visit_op(op, [](auto s) { return decltype(s)::shape; });
    switch (shape) {
    case Shape::Arith1:
    case Shape::Arith2:
    case Shape::Cw1:
    case Shape::Cw2:
    case Shape::Cw3:
    case Shape::Lib1:
    case Shape::Lib2:
    case Shape::Vec:
    case Shape::Ldexp:
    case Shape::Convert: return true;
    default: return false;
    }
}

double op_bits_lost(const Inst& inst, std::span<const Constant> args, const Constant& result,
                    Constant* computed) {
    std::vector<Constant> rounded(args.begin(), args.end());
    for (Constant& c : rounded) c = round_to(c, MathPolicy::Exact);
    const Constant f = eval_pure_op(inst.op, inst.imm, inst.type, rounded, MathPolicy::Exact);
    const int n = width(inst.type);
    float fv[4];
    for (int k = 0; k < n; ++k) fv[k] = static_cast<float>(f.v[k]);
    if (computed) *computed = f;
    return bits_lost(std::span<const double>(result.v.data(), n), std::span<const float>(fv, n));
}

bool ranks_before(const OpLocalError& a, const OpLocalError& b) {
    if (a.max_bits != b.max_bits) return a.max_bits > b.max_bits;
    if (a.mean_bits != b.mean_bits) return a.mean_bits > b.mean_bits;
    return std::tie(a.loc.file, a.loc.begin, a.loc.end, a.op) <
           std::tie(b.loc.file, b.loc.begin, b.loc.end, b.op);
}

LocalErrorReport measure_local_error(const Module& m, const LocalErrorOptions& opts) {
    return measure_local_error(m, accuracy_samples(m, opts.samples, opts.seed));
}

LocalErrorReport measure_local_error(const Module& m, std::vector<AccuracySample> samples) {
    LocalErrorReport rep;
    rep.samples = std::move(samples);
    Recorder rec;
    for (size_t i = 0; i < rep.samples.size(); ++i) {
        rec.sample = static_cast<int>(i);
        if (!evaluate(m, rep.samples[i].inputs, MathPolicy::Double, &rec).ok) ++rep.failed;
    }
    for (auto& [key, t] : rec.totals) {
        OpLocalError e;
        e.op = t.op;
        e.type = t.type;
        e.loc = t.loc;
        e.in_material_file = t.loc.file == m.loc.file;
        e.count = t.count;
        e.max_bits = t.max;
        e.mean_bits = t.sum / static_cast<double>(t.count);
        e.worst_sample = t.worst_sample;
        e.worst_operands = std::move(t.worst_operands);
        e.worst_double = t.worst_double;
        e.worst_float = t.worst_float;
        rep.ops.push_back(std::move(e));
    }
    std::sort(rep.ops.begin(), rep.ops.end(), ranks_before);
    return rep;
}

Module local_error_module(Module lowered, std::string* error) {
    lowered.math = MathPolicy::Double; // the folder folds in double: the reference's own values
    std::string err = run_passes(lowered, optimization_pipeline(2), true);
    if (!err.empty() && error) *error = err;
    return lowered;
}

} // namespace lobe
