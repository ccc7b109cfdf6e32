#include "lang/analysis/value_origin.h"

#include <cmath>
#include <map>
#include <utility>

namespace lobe {

bool has_nonfinite(const Constant& c) {
    if (!is_float_based(c.type)) return false;
    for (int k = 0; k < width(c.type); ++k)
        if (!std::isfinite(c.v[k])) return true;
    return false;
}

bool has_negative(const Constant& c) {
    if (!is_float_based(c.type)) return false;
    for (int k = 0; k < width(c.type); ++k)
        if (c.v[k] < 0) return true;
    return false;
}

namespace {

// One kind of badness followed through the program: origin index per value and per variable.
struct Taint {
    explicit Taint(bool (*b)(const Constant&)) : bad(b) {}
    bool (*bad)(const Constant&);
    std::vector<ValueOrigin> origins;                         // every origin found, in execution order
    std::map<std::pair<const Function*, ValueId>, int> value; // -> index into origins
    std::map<std::pair<const Function*, int>, int> var;
    int ret = -1; // of the last function that returned

    int of(const Function* fn, ValueId v) const {
        auto it = value.find({fn, v});
        return it == value.end() ? -1 : it->second;
    }

    void step(const Function& fn, const Inst& i, std::span<const Constant> args, const Constant* result) {
        const Function* f = &fn;
        if (i.op == Op::Ret) {
            ret = i.args.empty() ? -1 : of(f, i.args[0]);
            return;
        }
        if (!result) return; // control flow
        if (i.op == Op::Store) {
            var[{f, i.imm}] = of(f, i.args[0]);
            return;
        }
        int origin = -1;
        if (i.op == Op::Load) {
            auto it = var.find({f, i.imm});
            origin = it == var.end() ? -1 : it->second;
        } else if (i.op == Op::Call) {
            origin = bad(*result) ? ret : -1;
        } else if (bad(*result)) {
            for (size_t k = 0; k < i.args.size() && origin < 0; ++k)
                if (bad(args[k])) origin = of(f, i.args[k]);
            if (origin < 0) { // this instruction made it bad
                origins.push_back({&i, f, {args.begin(), args.end()}, *result});
                origin = static_cast<int>(origins.size()) - 1;
            }
        }
        if (i.result) value[{f, i.result}] = origin;
    }
};

class Tracer : public EvalObserver {
  public:
    Taint nonfinite{has_nonfinite};
    Taint negative{has_negative};
    void on_inst(const Function& fn, const Inst& inst, std::span<const Constant> args,
                 const Constant* result) override {
        nonfinite.step(fn, inst, args, result);
        negative.step(fn, inst, args, result);
    }
};

} // namespace

OriginTrace trace_value_origin(const Module& m, const EvalInputs& in, MathPolicy p) {
    Tracer t;
    EvalResult r = evaluate(m, in, p, &t);
    OriginTrace out;
    out.ok = r.ok;
    out.error = r.error;
    out.value = r.value;
    if (!r.ok) return out;
    // the entry's last return decides: its origin is the one of the returned value
    if (has_nonfinite(r.value) && t.nonfinite.ret >= 0) out.nonfinite = t.nonfinite.origins[t.nonfinite.ret];
    if (has_negative(r.value) && t.negative.ret >= 0) out.negative = t.negative.origins[t.negative.ret];
    return out;
}

} // namespace lobe
