#include "lang/ir/eval.h"

#include <stdexcept>

namespace lobe {
namespace {

const Type kGlobalTypes[] = {
#define GLOBAL(id, name, type, surface_only, doc) Type::type,
#include "lang/globals.def"
};

enum class Flow { Next, Break, Continue, Return };

struct Frame {
    std::vector<Constant> values;
    std::vector<Constant> vars;
    Constant ret;
};

class Evaluator {
  public:
    Evaluator(const Module& m, const EvalInputs& in, MathPolicy p, EvalObserver* obs)
        : m_(m), in_(in), p_(p), obs_(obs) {}

    Constant call(const Function& f, const std::vector<Constant>& args) {
        if (++depth_ > 64) throw std::runtime_error("call depth exceeded (recursion?)");
        Frame fr;
        fr.values.resize(f.values.size());
        for (size_t k = 0; k < f.arg_count(); ++k)
            fr.values[k + 1] =
                k < args.size() ? args[k] : Constant::zero(f.type_of(static_cast<ValueId>(k + 1)));
        for (const auto& v : f.vars) fr.vars.push_back(Constant::zero(v.type));
        const Function* outer = fn_;
        fn_ = &f;
        run(f.body, fr);
        fn_ = outer;
        --depth_;
        return fr.ret;
    }

  private:
    Flow run(const Region& r, Frame& fr) {
        for (const Inst& i : r.insts) {
            Flow fl = step(i, fr);
            if (fl != Flow::Next) return fl;
        }
        return Flow::Next;
    }

    Flow step(const Inst& i, Frame& fr) {
        Flow fl = exec(i, fr);
        if (obs_) {
            std::vector<Constant> args;
            for (ValueId a : i.args) args.push_back(fr.values[a]);
            const Constant* res = i.op == Op::Store ? &fr.vars[i.imm]
                                  : i.result        ? &fr.values[i.result]
                                                    : nullptr;
            obs_->on_inst(*fn_, i, args, res);
        }
        return fl;
    }

    Flow exec(const Inst& i, Frame& fr) {
        auto arg = [&](size_t k) -> const Constant& { return fr.values[i.args[k]]; };
        switch (i.op) {
        case Op::Const: fr.values[i.result] = i.konst; return Flow::Next;
        case Op::Param:
            fr.values[i.result] = round_to(
                static_cast<size_t>(i.imm) < in_.params.size() ? in_.params[i.imm] : m_.params[i.imm].def,
                p_);
            return Flow::Next;
        case Op::Global: {
            Constant g = in_.globals[i.imm];
            fr.values[i.result] =
                g.type == kGlobalTypes[i.imm] ? round_to(g, p_) : Constant::zero(kGlobalTypes[i.imm]);
            return Flow::Next;
        }
        case Op::LightField: {
            if (!light_) throw std::runtime_error("light field read outside a light loop");
            const Constant& c = i.imm == 0 ? light_->L : i.imm == 1 ? light_->color : light_->distance;
            fr.values[i.result] = round_to(c, p_);
            return Flow::Next;
        }
        case Op::Load: fr.values[i.result] = fr.vars[i.imm]; return Flow::Next;
        case Op::Store: fr.vars[i.imm] = arg(0); return Flow::Next;
        case Op::LoadGlobalVar: fr.values[i.result] = global_var(i.imm); return Flow::Next;
        case Op::StoreGlobalVar: global_var(i.imm) = arg(0); return Flow::Next;
        case Op::Call: {
            std::vector<Constant> args;
            for (size_t k = 0; k < i.args.size(); ++k) args.push_back(arg(k));
            fr.values[i.result ? i.result : 0] = call(m_.functions[i.imm], args);
            return Flow::Next;
        }
        case Op::If: return run(i.regions[arg(0).v[0] != 0 ? 0 : 1], fr);
        case Op::Loop:
            // the body completes at most imm times; entry imm + 1 must leave through `break`
            for (long long trip = 0;; ++trip) {
                if (trip > i.imm)
                    throw std::runtime_error("loop ran past its bound of " + std::to_string(i.imm));
                Flow fl = run(i.regions[0], fr);
                if (fl == Flow::Break) break;
                if (fl == Flow::Return) return fl;
                if (run(i.regions[1], fr) == Flow::Break) break;
            }
            return Flow::Next;
        case Op::ForeachLight:
            for (const EvalLight& l : in_.lights) {
                light_ = &l;
                Flow fl = run(i.regions[0], fr);
                light_ = nullptr;
                if (fl == Flow::Break) break;
                if (fl == Flow::Return) return fl;
            }
            return Flow::Next;
        case Op::Break: return Flow::Break;
        case Op::Continue: return Flow::Continue;
        case Op::Ret:
            if (!i.args.empty()) fr.ret = arg(0);
            return Flow::Return;
        default: {
            std::vector<Constant> args;
            for (size_t k = 0; k < i.args.size(); ++k) args.push_back(arg(k));
            fr.values[i.result] = eval_pure_op(i.op, i.imm, i.type, args, p_);
            return Flow::Next;
        }
        }
    }

    // one copy per evaluation, shared by every call (the entry stores the initial values first)
    Constant& global_var(int k) {
        if (gvars_.empty())
            for (const Var& v : m_.global_vars) gvars_.push_back(Constant::zero(v.type));
        return gvars_.at(static_cast<size_t>(k));
    }

    const Module& m_;
    const EvalInputs& in_;
    std::vector<Constant> gvars_;
    MathPolicy p_;
    EvalObserver* obs_;
    const Function* fn_ = nullptr;
    const EvalLight* light_ = nullptr;
    int depth_ = 0;
};

} // namespace

EvalResult evaluate(const Module& m, const EvalInputs& in, MathPolicy p, EvalObserver* observer) {
    EvalResult r;
    try {
        std::vector<Constant> args;
        for (const auto& a : in.args) args.push_back(round_to(a, p));
        r.value = Evaluator(m, in, p, observer).call(m.functions[m.entry], args);
        r.ok = true;
    } catch (const std::exception& e) {
        r.error = e.what();
    }
    return r;
}

} // namespace lobe
