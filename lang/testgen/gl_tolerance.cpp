#include "lang/testgen/gl_tolerance.h"

#include <cmath>
#include <limits>
#include <vector>

namespace lobe::testgen {
namespace {

struct OpAllowance {
    Op op;
    int ulps; // the largest documented distance over the hard cases and the ordinary-range sweeps
};
constexpr OpAllowance kOpAllowances[] = {
    {Op::Exp, 9},
    {Op::Exp2, 9},
    {Op::Log, 960},
    {Op::Log2, 960},
    {Op::Sin, 2},
    {Op::Cos, 2},
    {Op::Tan, 2},
    {Op::Pow, 26},
    {Op::Asin, 350},
    {Op::Acos, 350},
    {Op::Atan, 350},
    {Op::Atan2, 400},
    // the helpers of helpers_hyperbolic_rounding.cpp, through llvmpipe's exp and log
    // (tests/gl/emit_builtin_sweep_test.cpp measures them)
    {Op::Sinh, 64},
    {Op::Cosh, 64},
    {Op::Tanh, 8},
    {Op::Asinh, 8},
    {Op::Acosh, 8},
    {Op::Atanh, 8},
};

bool denormal(double x) {
    const float f = float(x);
    return f != 0.0f && std::fabs(f) < std::numeric_limits<float>::min();
}

// Ops whose GLSL helper computes products or quotients of its operands before the result.
bool is_composite(Op op) {
    switch (op) {
    case Op::Mod:
    case Op::Smoothstep:
    case Op::Normalize:
    case Op::Length:
    case Op::Distance:
    case Op::Dot:
    case Op::Reflect:
    case Op::Refract:
    case Op::Mix:
    case Op::Cross:
    case Op::Faceforward:
    case Op::Atan2:
    case Op::Fma:
    case Op::Tanh: // sinh / cosh
    case Op::Pow: return true;
    default: return false;
    }
}

// Ops that jump: a result may change by a whole step when an operand moves by an ulp.
bool is_discontinuous(Op op) {
    switch (op) {
    case Op::Floor:
    case Op::Ceil:
    case Op::Trunc:
    case Op::Round:
    case Op::RoundEven:
    case Op::Fract:
    case Op::Mod:
    case Op::Step:
    case Op::Sign:
    case Op::Convert:
    case Op::Lt:
    case Op::Le:
    case Op::Gt:
    case Op::Ge:
    case Op::Eq:
    case Op::Ne:
    case Op::EqualCw:
    case Op::NotEqualCw:
    case Op::InverseSqrt: // 0 for x <= 0
    case Op::Log:         // log(smallest normal) for x <= 0
    case Op::Log2:
    case Op::Div: return true; // 0 for a non-finite quotient
    default: return false;
    }
}

// The distance of x from the nearest point where op jumps (integers for floor, ceil, fract, int(x);
// the other operand for comparisons and step; 0 for sign), or infinity when not known.
double jump_distance(const Inst& inst, std::span<const Constant> args, int k) {
    const Op op = inst.op;
    auto comp = [&](size_t a) { return args[a].v[size_t(width(args[a].type) == 1 ? 0 : k)]; };
    switch (op) {
    case Op::Convert:
        if (inst.type == Type::Bool) return std::fabs(comp(0)); // bool(x): x != 0
        [[fallthrough]];
    case Op::Floor:
    case Op::Ceil:
    case Op::Trunc:
    case Op::Fract: {
        const double x = comp(0);
        return std::fabs(x - std::nearbyint(x));
    }
    case Op::Round: // at the halfway points
    case Op::RoundEven: {
        const double x = comp(0);
        return std::fabs(x - std::floor(x) - 0.5);
    }
    case Op::Sign:
    case Op::InverseSqrt:
    case Op::Log:
    case Op::Log2: return std::fabs(comp(0));
    case Op::Div: return std::fabs(comp(1));
    case Op::Mod: {
        const double q = comp(0) / comp(1);
        return std::isfinite(q) ? std::fabs(q - std::nearbyint(q)) * std::fabs(comp(1)) : 0.0;
    }
    default: // comparisons, step, min, max, clamp: any two operands close together
        if (args.size() < 2) return INFINITY;
        double d = INFINITY;
        for (size_t a = 0; a < args.size(); ++a)
            for (size_t b = a + 1; b < args.size(); ++b) d = std::min(d, std::fabs(comp(a) - comp(b)));
        return d;
    }
}

} // namespace

int gl_op_allowance(Op op) {
    for (const OpAllowance& a : kOpAllowances)
        if (a.op == op) return a.ulps;
    return 0;
}

void Watch::on_inst(const Function&, const Inst& inst, std::span<const Constant> args,
                    const Constant* result) {
    // after an approximate op, an operand within its error of a jump may land on the other side
    const bool same_operands = inst.args.size() == 2 && inst.args[0] == inst.args[1]; // x < x
    if (ulps > 0 && !exempt && is_discontinuous(inst.op) && !args.empty() && is_float_based(args[0].type) &&
        !same_operands) {
        const double rel = ulps * kPropagation * 0x1p-23;
        for (int k = 0; k < width(args[0].type) && !exempt; ++k) {
            double mag = 0;
            for (const Constant& a : args)
                if (is_float_based(a.type))
                    mag = std::max(mag, std::fabs(a.v[size_t(width(a.type) == 1 ? 0 : k)]));
            if (jump_distance(inst, args, k) <= kTranscendentalAbs + rel * mag)
                exempt = true, why = "near a jump after an approximation";
        }
    }
    ulps = std::max(ulps, gl_op_allowance(inst.op));
    auto check = [&](const Constant& c) {
        if (!is_float_based(c.type)) return;
        for (int k = 0; k < width(c.type); ++k)
            if (denormal(c.v[size_t(k)]) && !exempt) exempt = true, why = "denormal";
    };
    for (const Constant& a : args) check(a);
    if (result) check(*result);
    if (result && is_float_based(result->type))
        for (int k = 0; k < width(result->type); ++k)
            if (std::isnan(result->v[size_t(k)]) && !exempt) exempt = true, why = "NaN on the way";
    if (!exempt && args.size() >= 1 && is_composite(inst.op)) {
        std::vector<double> xs;
        for (const Constant& a : args)
            if (is_float_based(a.type))
                for (int k = 0; k < width(a.type); ++k) xs.push_back(a.v[size_t(k)]);
        for (double x : xs)
            for (double y : xs)
                if (std::isinf(x))
                    exempt = true, why = "inf inside an op";
                else if (denormal(x * y) || (y != 0 && denormal(x / y)))
                    exempt = true, why = "denormal inside an op";
    }
    if (inst.op == Op::Mul || inst.op == Op::Div || is_composite(inst.op)) {
        auto extreme = [](const Constant& c) {
            if (!is_float_based(c.type)) return false;
            for (int k = 0; k < width(c.type); ++k) {
                const double x = std::fabs(c.v[size_t(k)]);
                if (std::isfinite(x) && (x >= kExtremeProduct || (x != 0 && x <= 1.0 / kExtremeProduct)))
                    return true;
            }
            return false;
        };
        for (const Constant& a : args) extreme_product = extreme_product || extreme(a);
        if (result) extreme_product = extreme_product || extreme(*result);
    }
    if (inst.op == Op::Pow && args.size() == 2)
        for (int k = 0; k < width(args[0].type); ++k) {
            const double x = args[0].v[size_t(k)], y = args[1].v[size_t(width(args[1].type) == 1 ? 0 : k)];
            if (x >= 0.5 && x <= 2.0 && std::isfinite(y))
                pow_rel = std::max(pow_rel, 0.6931471805599453 * std::fabs(y) * 0x1p-21);
        }
    if ((inst.op == Op::Add || inst.op == Op::Sub) && result && args.size() == 2 &&
        is_float_based(result->type)) {
        auto comp = [](const Constant& c, int k) { return c.v[size_t(width(c.type) == 1 ? 0 : k)]; };
        for (int k = 0; k < width(result->type); ++k) {
            const double x = comp(args[0], k), y = comp(args[1], k), r = result->v[size_t(k)];
            if (std::isfinite(r) && ((y != 0 && r == x) || (x != 0 && r == (inst.op == Op::Sub ? -y : y))))
                absorbed_sum = true;
        }
    }
    if ((inst.op == Op::Sin || inst.op == Op::Cos || inst.op == Op::Tan) && !args.empty())
        for (int k = 0; k < width(args[0].type); ++k)
            if (std::fabs(args[0].v[size_t(k)]) >= kTrigExemptArg && !exempt)
                exempt = true, why = "trig of a huge argument";
}

namespace {

// Known llvmpipe bugs (Mesa 22.3.6), reported; the emitted GLSL is right. A disagreement in a program
// that has the shape is counted apart ("llvmpipe bug: ..."), unless Checks::mask_llvmpipe_bugs is off
// (the regression replay). tests/difftest/regressions/llvmpipe_*.lobe reproduce them.
//  - a uniform vector swizzled into a local and indexed at run time (`t = u.zyx; t[i]`) reads u[i]: the
//    swizzle is dropped (past the member's end, the next member's value).
void collect_defs(const Region& r, std::vector<const Inst*>& def) {
    for (const Inst& in : r.insts) {
        if (in.result && in.result < def.size()) def[in.result] = &in;
        for (const Region& sub : in.regions) collect_defs(sub, def);
    }
}
bool indexes_swizzled_uniform(const Region& r, const std::vector<const Inst*>& def) {
    for (const Inst& in : r.insts) {
        if ((in.op == Op::ExtractDyn || in.op == Op::InsertDyn) && !in.args.empty()) {
            const Inst* v = in.args[0] < def.size() ? def[in.args[0]] : nullptr;
            const Inst* src = v && v->op == Op::Swizzle && !v->args.empty() && v->args[0] < def.size()
                                  ? def[v->args[0]]
                                  : nullptr;
            if (src && src->op == Op::Param) return true;
        }
        for (const Region& sub : in.regions)
            if (indexes_swizzled_uniform(sub, def)) return true;
    }
    return false;
}
} // namespace

const char* known_llvmpipe_bug(const Module& m) {
    const Function& f = m.functions[size_t(m.entry)];
    std::vector<const Inst*> def(f.values.size(), nullptr);
    collect_defs(f.body, def);
    if (indexes_swizzled_uniform(f.body, def)) return "llvmpipe bug: swizzled uniform indexed at run time";
    return nullptr;
}

Allowance allowance_at(const Watch& w) {
    Allowance a;
    a.ulps = std::max(kBaseUlps, w.ulps);
    a.rel = (a.ulps * 0x1p-23 + w.pow_rel) * kPropagation;
    a.abs = w.ulps > 0 ? kTranscendentalAbs : 0.0;
    return a;
}

bool ill_conditioned(double f, double d) {
    if (std::isnan(f)) return true;
    return std::isnan(d) || std::isinf(d) != std::isinf(f) ||
           std::fabs(f - d) > kIllConditioned * std::fabs(f);
}

} // namespace lobe::testgen
