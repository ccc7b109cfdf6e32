// Checked construction of IR by hand (the brdf-form wrapper, tests): every helper derives the
// result type from its operands the way the op table's type rule says, so what it builds passes
// the verifier.
#pragma once
#include <functional>
#include <stdexcept>

#include "lang/ir/ir.h"

namespace lobe {

class Builder {
  public:
    explicit Builder(Function& f, MathPolicy literals = MathPolicy::Exact)
        : f_(f), cur_(&f.body), literals_(literals) {}
    Builder(Function& f, Region& r) : f_(f), cur_(&r) {}

    ValueId konst(const Constant& c) {
        Inst i = make(Op::Const, c.type, {});
        i.konst = c;
        return push(std::move(i));
    }
    // a float constant, rounded as the policy the module will run in computes (float or double)
    ValueId f(double x) {
        return konst(
            Constant::f(literals_ == MathPolicy::Double ? x : static_cast<double>(static_cast<float>(x))));
    }
    ValueId vec3(double x, double y, double z) {
        return konst({Type::Vec3, {float(x), float(y), float(z), 0}});
    }
    ValueId global(GlobalId g, Type t) { return push(make(Op::Global, t, {}, static_cast<int>(g))); }
    ValueId light(LightFieldId l, Type t) { return push(make(Op::LightField, t, {}, static_cast<int>(l))); }
    ValueId call(int func, Type ret, std::vector<ValueId> args) {
        return push(make(Op::Call, ret, std::move(args), func));
    }
    // Componentwise or unary/binary op whose result has the type of its first operand.
    ValueId op(Op o, std::vector<ValueId> args) {
        Type t = f_.type_of(args.at(0));
        const OpInfo& info = op_info(o);
        if (info.rule == TypeRule::Dot || info.rule == TypeRule::Length) t = Type::Float;
        if (info.rule == TypeRule::Cmp || info.rule == TypeRule::Eq || info.rule == TypeRule::Logic ||
            info.rule == TypeRule::Pred)
            t = Type::Bool;
        if (info.rule == TypeRule::Select) t = f_.type_of(args.at(1));
        return push(make(o, t, std::move(args)));
    }
    ValueId splat(ValueId s, Type t) { return push(make(Op::Splat, t, {s})); }
    ValueId construct(Type t, std::vector<ValueId> parts) {
        return push(make(Op::Construct, t, std::move(parts)));
    }
    ValueId convert(ValueId v, Type t) { return push(make(Op::Convert, t, {v})); }
    ValueId swizzle(ValueId v, int code) { // code: make_swizzle (ir/ops.h)
        return push(make(Op::Swizzle, vec_type(swizzle_count(code)), {v}, code));
    }
    int var(const std::string& name, Type t) {
        f_.vars.push_back({name, t});
        return static_cast<int>(f_.vars.size() - 1);
    }
    ValueId load(int var) { return push(make(Op::Load, f_.vars.at(var).type, {}, var)); }
    void store(int var, ValueId v) { push(make(Op::Store, Type::Void, {v}, var)); }
    void ret(ValueId v) { push(make(Op::Ret, Type::Void, {v})); }
    void brk() { push(make(Op::Break, Type::Void, {})); }

    // Control flow: the callbacks build the nested regions.
    void if_(ValueId cond, const std::function<void()>& then_b, const std::function<void()>& else_b = {}) {
        Inst i = make(Op::If, Type::Void, {cond});
        i.regions.resize(2);
        nested(i.regions[0], then_b);
        if (else_b) nested(i.regions[1], else_b);
        push(std::move(i));
    }
    void foreach_light(const std::function<void()>& body) {
        Inst i = make(Op::ForeachLight, Type::Void, {});
        i.regions.resize(1);
        nested(i.regions[0], body);
        push(std::move(i));
    }
    void loop(int max_trips, const std::function<void()>& body, const std::function<void()>& latch) {
        Inst i = make(Op::Loop, Type::Void, {}, max_trips);
        i.regions.resize(2);
        nested(i.regions[0], body);
        nested(i.regions[1], latch);
        push(std::move(i));
    }

    Function& function() { return f_; }

  private:
    Inst make(Op o, Type t, std::vector<ValueId> args, int imm = 0) {
        Inst i;
        i.op = o;
        i.type = t;
        i.args = std::move(args);
        i.imm = imm;
        return i;
    }
    ValueId push(Inst i) {
        if (i.type != Type::Void) i.result = f_.new_value(i.type);
        cur_->insts.push_back(std::move(i));
        return cur_->insts.back().result;
    }
    void nested(Region& r, const std::function<void()>& body) {
        Region* saved = cur_;
        cur_ = &r;
        if (body) body();
        cur_ = saved;
    }

    Function& f_;
    Region* cur_;
    MathPolicy literals_ = MathPolicy::Exact;
};

} // namespace lobe
