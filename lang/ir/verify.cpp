#include "lang/ir/verify.h"

#include "lang/ir/print.h"

namespace lobe {
namespace {

const Type kGlobalTypes[] = {
#define GLOBAL(id, name, type, surface_only, doc) Type::type,
#include "lang/globals.def"
};
const Type kLightFieldTypes[] = {
#define LIGHT_FIELD(id, name, type, doc) Type::type,
#include "lang/globals.def"
};

class Verifier {
  public:
    Verifier(const Module& m, const Function& f, std::vector<std::string>& errs)
        : m_(m), f_(f), errs_(errs) {}

    void run() {
        defined_.assign(f_.values.size(), false);
        in_scope_.assign(f_.values.size(), false);
        for (size_t k = 1; k <= f_.arg_count() && k < f_.values.size(); ++k)
            defined_[k] = in_scope_[k] = true;
        if (f_.values.size() < f_.arg_count() + 1) err("fewer values than arguments");
        const auto& insts = f_.body.insts;
        if (insts.empty() || insts.back().op != Op::Ret) err("the body does not end in 'ret'");
        region(f_.body, 0, 0, true);
    }

  private:
    void err(const std::string& msg) { errs_.push_back("@" + f_.name + ": " + msg); }
    Type t(ValueId v) const { return v < f_.values.size() ? f_.values[v] : Type::Error; }

    void region(const Region& r, int loops, int lights, bool is_body) {
        std::vector<ValueId> defined_here;
        for (size_t k = 0; k < r.insts.size(); ++k) {
            const Inst& i = r.insts[k];
            const OpInfo& info = op_info(i.op);
            if ((info.flags & TERM) && k + 1 != r.insts.size())
                err(std::string(info.text) + " is not the last instruction of its region");
            inst(i, loops, lights, is_body && k + 1 == r.insts.size());
            if (i.result) defined_here.push_back(i.result);
        }
        if (!is_body)
            for (ValueId v : defined_here) in_scope_[v] = false; // values do not escape their region
    }

    void inst(const Inst& i, int loops, int lights, bool last_of_body) {
        const OpInfo& info = op_info(i.op);
        std::string name(info.text);
        for (ValueId a : i.args)
            if (a == 0 || a >= f_.values.size() || !in_scope_[a])
                err(name + " uses value %" + std::to_string(a) + " outside its scope");
        if (info.arity >= 0 && static_cast<int>(i.args.size()) != info.arity)
            err(name + " has " + std::to_string(i.args.size()) + " operands, expected " +
                std::to_string(info.arity));
        bool has_result = i.type != Type::Void;
        if (has_result != (i.result != 0)) err(name + " result and type disagree");
        if (i.result) {
            if (i.result >= f_.values.size())
                err(name + " defines an unknown value");
            else if (defined_[i.result])
                err(name + " redefines %" + std::to_string(i.result));
            else if (f_.values[i.result] != i.type)
                err(name + " result type differs from the value table");
        }
        check_types(i, name);
        switch (i.op) {
        case Op::If:
            if (i.regions.size() != 2) err("if needs two regions");
            break;
        case Op::Loop:
            if (i.regions.size() != 2) err("loop needs body and latch regions");
            if (i.imm < 0) err("loop has a negative trip bound");
            break;
        case Op::ForeachLight:
            if (i.regions.size() != 1) err("foreach_light needs one region");
            if (lights > 0) err("nested foreach_light");
            break;
        case Op::Break:
        case Op::Continue:
            if (loops == 0) err(name + " outside of a loop");
            break;
        case Op::Ret:
            if (!last_of_body) err("ret is not the last instruction of the function body");
            if (f_.ret == Type::Void ? !i.args.empty() : (i.args.size() != 1 || t(i.args[0]) != f_.ret))
                err("ret does not match the function's return type");
            break;
        case Op::LightField:
            if (lights == 0) err("light field read outside foreach_light");
            break;
        default:
            if (!i.regions.empty()) err(name + " must not have regions");
        }
        if (i.result) defined_[i.result] = in_scope_[i.result] = true;
        // regions: the latch of a loop is inside the loop too (continue is not allowed there, break is)
        for (size_t r = 0; r < i.regions.size(); ++r) {
            bool is_loop = i.op == Op::Loop || i.op == Op::ForeachLight;
            region(i.regions[r], loops + (is_loop ? 1 : 0), lights + (i.op == Op::ForeachLight ? 1 : 0),
                   false);
        }
    }

    void check_types(const Inst& i, const std::string& name) {
        auto bad = [&](const std::string& why) { err(name + ": " + why); };
        auto arg = [&](size_t k) { return k < i.args.size() ? t(i.args[k]) : Type::Error; };
        auto all_same = [&](Type want) {
            for (size_t k = 0; k < i.args.size(); ++k)
                if (arg(k) != want) return false;
            return true;
        };
        switch (op_info(i.op).rule) {
        case TypeRule::SameF:
            if (!is_float_based(i.type) || !all_same(i.type))
                bad("operands and result must share one float type");
            break;
        case TypeRule::SameN:
            if (!is_numeric(i.type) || !all_same(i.type))
                bad("operands and result must share one numeric type");
            break;
        case TypeRule::SameI:
            if (!is_int_based(i.type) || !all_same(i.type))
                bad("operands and result must share one int type");
            break;
        case TypeRule::Cmp:
            // bool operands only for equal / not_equal (sema never orders bools)
            if (scalar_of(arg(0)) == Type::Error || arg(1) != arg(0) ||
                i.type != vector_of(Type::Bool, width(arg(0))))
                bad("compares two values of one type, giving bool of their width");
            break;
        case TypeRule::Eq:
            if (i.type != Type::Bool || arg(0) != arg(1) || arg(0) == Type::Void)
                bad("compares two values of one type");
            break;
        case TypeRule::Logic:
            if (!is_bool_based(i.type) || !all_same(i.type)) bad("needs bool operands of the result's type");
            break;
        case TypeRule::Reduce:
            if (i.type != Type::Bool || !is_bool_based(arg(0)) || width(arg(0)) < 2) bad("(bvecN) -> bool");
            break;
        case TypeRule::Select:
            if (!(arg(0) == Type::Bool || arg(0) == vector_of(Type::Bool, width(i.type))) ||
                arg(1) != i.type || arg(2) != i.type)
                bad("select(bool or bvecN, T, T) -> T");
            break;
        case TypeRule::Dot:
            if (i.type != Type::Float || !is_float_based(arg(0)) || arg(1) != arg(0)) bad("(G, G) -> float");
            break;
        case TypeRule::Length:
            if (i.type != Type::Float || !is_float_based(arg(0))) bad("(G) -> float");
            break;
        case TypeRule::Cross:
            if (i.type != Type::Vec3 || arg(0) != Type::Vec3 || arg(1) != Type::Vec3)
                bad("(vec3, vec3) -> vec3");
            break;
        case TypeRule::Refract:
            if (!is_float_based(i.type) || arg(0) != i.type || arg(1) != i.type || arg(2) != Type::Float)
                bad("(G, G, float) -> G");
            break;
        case TypeRule::Ldexp:
            if (!is_float_based(i.type) || arg(0) != i.type || arg(1) != vector_of(Type::Int, width(i.type)))
                bad("(G, int of G's width) -> G");
            break;
        case TypeRule::Pred:
            if (!is_float_based(arg(0)) || i.type != vector_of(Type::Bool, width(arg(0))))
                bad("(G) -> bool of G's width");
            break;
        case TypeRule::Special: special(i, bad, arg); break;
        }
    }

    template <class Bad, class Arg> void special(const Inst& i, Bad& bad, Arg& arg) {
        switch (i.op) {
        case Op::Const:
            if (i.konst.type != i.type) bad("constant of the wrong type");
            break;
        case Op::Param:
            if (i.imm < 0 || i.imm >= static_cast<int>(m_.params.size()))
                bad("unknown parameter");
            else if (m_.params[i.imm].type != i.type)
                bad("parameter type mismatch");
            break;
        case Op::Global:
            if (i.imm < 0 || i.imm >= static_cast<int>(std::size(kGlobalTypes)) ||
                kGlobalTypes[i.imm] != i.type)
                bad("bad global");
            break;
        case Op::LightField:
            if (i.imm < 0 || i.imm >= static_cast<int>(std::size(kLightFieldTypes)) ||
                kLightFieldTypes[i.imm] != i.type)
                bad("bad light field");
            break;
        case Op::Load:
        case Op::Store: {
            if (i.imm < 0 || i.imm >= static_cast<int>(f_.vars.size())) {
                bad("unknown variable");
                break;
            }
            Type vt = f_.vars[i.imm].type;
            if (i.op == Op::Load ? i.type != vt : arg(0) != vt) bad("variable type mismatch");
            break;
        }
        case Op::LoadGlobalVar:
        case Op::StoreGlobalVar: {
            if (i.imm < 0 || i.imm >= static_cast<int>(m_.global_vars.size())) {
                bad("unknown global variable");
                break;
            }
            Type vt = m_.global_vars[i.imm].type;
            if (i.op == Op::LoadGlobalVar ? i.type != vt : arg(0) != vt) bad("global variable type mismatch");
            break;
        }
        case Op::Call: {
            if (i.imm < 0 || i.imm >= static_cast<int>(m_.functions.size())) {
                bad("unknown function");
                break;
            }
            const Function& g = m_.functions[i.imm];
            bool ok = g.ret == i.type && g.arg_count() == i.args.size();
            for (size_t k = 0; ok && k < i.args.size(); ++k)
                ok = arg(k) == g.type_of(static_cast<ValueId>(k + 1));
            if (!ok) bad("call does not match @" + g.name);
            break;
        }
        case Op::Convert:
            if (scalar_of(i.type) == Type::Error || scalar_of(arg(0)) == Type::Error ||
                width(i.type) != width(arg(0)))
                bad("converts between bool, int and float types of one width");
            break;
        case Op::Splat:
            if (!is_any_vector(i.type) || arg(0) != scalar_of(i.type)) bad("scalar -> vector of it");
            break;
        case Op::Construct: {
            int n = 0;
            for (size_t k = 0; k < i.args.size(); ++k)
                n += scalar_of(arg(k)) == scalar_of(i.type) ? width(arg(k)) : 100;
            if (!is_any_vector(i.type) || n != width(i.type)) bad("components must add up to the result");
            break;
        }
        case Op::Swizzle: {
            int n = swizzle_count(i.imm);
            bool ok = n >= 1 && n <= 4 && width(arg(0)) >= 1 && i.type == vector_of(scalar_of(arg(0)), n);
            for (int k = 0; ok && k < n; ++k) ok = swizzle_comp(i.imm, k) < width(arg(0));
            if (!ok) bad("bad swizzle");
            break;
        }
        case Op::Insert: {
            int n = swizzle_count(i.imm);
            bool ok = n >= 1 && n <= 4 && width(arg(0)) >= 1 && i.type == arg(0) &&
                      arg(1) == vector_of(scalar_of(arg(0)), n);
            for (int k = 0; ok && k < n; ++k) ok = swizzle_comp(i.imm, k) < width(arg(0));
            if (!ok) bad("bad insert");
            break;
        }
        case Op::ExtractDyn:
            if (!is_any_vector(arg(0)) || arg(1) != Type::Int || i.type != scalar_of(arg(0)))
                bad("(vecN, int) -> its component type");
            break;
        case Op::InsertDyn:
            if (!is_any_vector(arg(0)) || arg(1) != Type::Int || arg(2) != scalar_of(arg(0)) ||
                i.type != arg(0))
                bad("(vecN, int, float) -> vecN");
            break;
        case Op::If:
            if (arg(0) != Type::Bool) bad("condition must be bool");
            break;
        default: break;
        }
    }

    const Module& m_;
    const Function& f_;
    std::vector<std::string>& errs_;
    std::vector<bool> defined_, in_scope_;
};

} // namespace

std::vector<std::string> verify_module(const Module& m) {
    std::vector<std::string> errs;
    if (m.entry < 0 || m.entry >= static_cast<int>(m.functions.size()))
        errs.push_back("entry function index out of range");
    for (int idx : {m.sample_fn, m.pdf_fn})
        if (idx < -1 || idx >= static_cast<int>(m.functions.size()))
            errs.push_back("sampling function index out of range");
    for (const auto& f : m.functions) Verifier(m, f, errs).run();
    return errs;
}

} // namespace lobe
