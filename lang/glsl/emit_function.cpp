#include "lang/glsl/emit_function.h"

#include "lang/glsl/interface.h"
#include "lang/glsl/literal.h"

#include <algorithm>
#include <cctype>
#include <set>

namespace lobe::glsl {

std::string_view glsl_type(Type t) {
    return type_name(t); // bool int float vec2 vec3 vec4: the GLSL names
}

namespace {

const char* kGlobalNames[] = {
#define GLOBAL(id, name, type, surface_only, doc) name,
#include "lang/globals.def"
};

// A longer single-use expression gets its own temporary: one statement stays readable.
constexpr size_t kMaxInlineLength = 72;

struct Expr {
    std::string text;
    bool atom = true; // needs no parentheses as an operand (name, literal >= 0, call, constructor, swizzle)
};

struct Site {
    const Region* region = nullptr;
    size_t index = 0;
};

struct LoopFrame {
    bool light = false;
    const Region* latch = nullptr;
    bool in_latch = false;
};

bool stores_to(const Inst& inst, const std::set<int>& vars) {
    if (inst.op == Op::Store && vars.count(inst.imm)) return true;
    for (const Region& r : inst.regions)
        for (const Inst& i : r.insts)
            if (stores_to(i, vars)) return true;
    return false;
}

bool ends_with_terminator(const Region& r) {
    return !r.insts.empty() && (op_info(r.insts.back().op).flags & TERM);
}

class Emitter {
  public:
    Emitter(const Function& fn, const FunctionEnv& env) : f_(fn), env_(env), names_(*env.names) {}

    std::string run(const std::string& signature) {
        const size_t n = f_.values.size();
        expr_.assign(n, {});
        inline_.assign(n, false);
        deps_.assign(n, {});
        def_.assign(n, {});
        use_.assign(n, {});
        uses_ = count_uses(f_);
        sites(f_.body);
        decide(f_.body);
        for (size_t k = 0; k < f_.arg_count(); ++k) expr_[k + 1] = {env_.args.at(k), true};

        out_ = signature + " {\n";
        depth_ = 1;
        for (const Var& v : f_.vars) {
            std::string name = names_.unique("l_" + v.name);
            vars_.push_back(name);
            line(qualifier(v.type) + std::string(glsl_type(v.type)) + " " + name + " = " + zero(v.type) + ";",
                 {});
        }
        region(f_.body);
        out_ += "}\n";
        return out_;
    }

  private:
    // ---- where each value is defined and used ----
    void sites(const Region& r) {
        for (size_t k = 0; k < r.insts.size(); ++k) {
            const Inst& i = r.insts[k];
            if (i.result) def_[i.result] = {&r, k};
            for (ValueId a : i.args) use_[a] = {&r, k};
            for (const Region& sub : i.regions) sites(sub);
        }
    }

    static bool always_inline(Op op) {
        return op == Op::Const || op == Op::Param || op == Op::Global || op == Op::LightField;
    }

    // Inline a value into its use when that cannot change what it reads: pure ops and loads used once,
    // later in the same region, with no store in between to a variable the inlined text loads.
    void decide(const Region& r) {
        for (size_t k = 0; k < r.insts.size(); ++k) {
            const Inst& i = r.insts[k];
            for (const Region& sub : i.regions) decide(sub);
            const ValueId v = i.result;
            if (!v || always_inline(i.op)) continue;
            if (!(op_is_pure(i.op) || i.op == Op::Load) || i.op == Op::InsertDyn) continue;
            if (uses_[v] != 1 || use_[v].region != &r) continue;
            const Inst& user = r.insts[use_[v].index];
            // these write an operand more than once, or index it
            if (user.op == Op::Insert || user.op == Op::ExtractDyn) continue;
            // `precise` reaches a float computation only through float values: one that feeds a bool
            // or an int (a comparison, a conversion) keeps a precise temporary, or Mesa rewrites
            // (p - 1.0 >= p) as (-1.0 >= 0.0) (difftest: regressions/precise_stops_at_a_comparison.lobe)
            if (!env_.precise.empty() && i.op != Op::Load && is_float_based(i.type) &&
                user.type != Type::Void && !is_float_based(user.type))
                continue;
            std::set<int> deps;
            if (i.op == Op::Load) deps.insert(i.imm);
            for (ValueId a : i.args)
                if (inline_[a]) deps.insert(deps_[a].begin(), deps_[a].end());
            bool clobbered = false;
            for (size_t j = k + 1; j < use_[v].index && !clobbered; ++j)
                clobbered = stores_to(r.insts[j], deps);
            if (clobbered) continue;
            inline_[v] = true;
            deps_[v] = std::move(deps);
        }
    }

    // ---- output ----
    void line(const std::string& text, Span loc) {
        std::string s(4 * static_cast<size_t>(depth_), ' ');
        s += text;
        if (env_.locate && loc.valid()) {
            std::string where = env_.locate(loc);
            if (!where.empty() && where != last_where_) {
                s += "  // " + where;
                last_where_ = where;
            }
        }
        out_ += s + "\n";
    }

    static std::string zero(Type t) {
        switch (t) {
        case Type::Bool: return "false";
        case Type::Int: return "0";
        case Type::Float: return "0.0";
        default: {
            const Type s = scalar_of(t);
            return std::string(glsl_type(t)) + (s == Type::Bool  ? "(false)"
                                                : s == Type::Int ? "(0)"
                                                                 : "(0.0)");
        }
        }
    }

    const std::string& arg(ValueId v) const { return expr_.at(v).text; }
    std::string operand(ValueId v) const {
        const Expr& e = expr_.at(v);
        return e.atom ? e.text : "(" + e.text + ")";
    }
    Type type_of(ValueId v) const { return f_.type_of(v); }

    Expr expression(const Inst& i) {
        const OpGlsl& g = op_glsl(i.op);
        const Type t0 = i.args.empty() ? i.type : type_of(i.args[0]);
        if (width(t0) > 1)
            if (std::string_view f = op_glsl_vector(i.op); !f.empty()) return call(f, i.args);
        switch (g.form) {
        case OpForm::Prefix: return {std::string(g.text) + operand(i.args[0]), false};
        case OpForm::Infix:
            return {operand(i.args[0]) + " " + std::string(g.text) + " " + operand(i.args[1]), false};
        case OpForm::Scale:
            return {operand(i.args[0]) + " * " + float_literal(static_cast<float>(g.factor)), false};
        case OpForm::Call: {
            const bool ints = is_int_based(t0);
            std::string_view name = ints ? g.int_text : g.text;
            if (env_.math == MathPolicy::Fast && !ints)
                if (std::string_view native = op_glsl_fast(i.op); !native.empty()) name = native;
            if (name.empty())
                throw EmitError("op " + std::string(op_name(i.op)) + " on " + std::string(type_name(t0)));
            if (!helper_has_overload(name, t0)) return per_component(name, i.type, i.args);
            env_.helpers->use(name, ints ? 1 : width(t0));
            return call(name, i.args);
        }
        case OpForm::Special: break;
        }
        switch (i.op) {
        case Op::Const: {
            std::string s = constant_text(i.konst);
            return {s, s[0] != '-'};
        }
        case Op::Param: return {env_.params.at(static_cast<size_t>(i.imm)), true};
        case Op::Global: {
            const std::string& g = env_.globals.at(static_cast<size_t>(i.imm));
            if (g.empty())
                throw EmitError(std::string("the shading global '") + kGlobalNames[i.imm] +
                                "' is not available in this form");
            return {g, true};
        }
        case Op::LightField: {
            if (loops_.empty() || !std::any_of(loops_.begin(), loops_.end(), [](auto& l) { return l.light; }))
                throw EmitError("a light field read outside a light loop");
            static const char* kFields[] = {"lobe_light.L", "lobe_light.color", "lobe_light.dist"};
            return {kFields[i.imm], true};
        }
        case Op::Load: return {vars_.at(static_cast<size_t>(i.imm)), true};
        case Op::Select:
            if (width(t0) > 1) // a bvecN selector: GLSL's mix(x, y, a) takes y where a is true
                return {"mix(" + arg(i.args[2]) + ", " + arg(i.args[1]) + ", " + arg(i.args[0]) + ")", true};
            return {operand(i.args[0]) + " ? " + operand(i.args[1]) + " : " + operand(i.args[2]), false};
        case Op::Convert: {
            const Type from = scalar_of(t0), to = scalar_of(i.type);
            const int n = width(i.type);
            if (from == to) return expr_.at(i.args[0]);
            if (to == Type::Int && from == Type::Float) {
                if (n > 1) return per_component("lobe_to_int", i.type, i.args);
                env_.helpers->use("lobe_to_int");
                return {"lobe_to_int(" + arg(i.args[0]) + ")", true};
            }
            if (to == Type::Bool) {
                const char* zero = from == Type::Float ? "0.0" : "0";
                if (n > 1)
                    return {"notEqual(" + arg(i.args[0]) + ", " + std::string(glsl_type(t0)) + "(" + zero +
                                "))",
                            true};
                return {operand(i.args[0]) + " != " + zero, false};
            }
            return {std::string(glsl_type(i.type)) + "(" + arg(i.args[0]) + ")", true};
        }
        case Op::Splat: return {std::string(glsl_type(i.type)) + "(" + arg(i.args[0]) + ")", true};
        case Op::Construct: {
            std::string s = std::string(glsl_type(i.type)) + "(";
            for (size_t k = 0; k < i.args.size(); ++k) s += (k ? ", " : "") + arg(i.args[k]);
            return {s + ")", true};
        }
        case Op::Swizzle: return {operand(i.args[0]) + "." + swizzle_text(i.imm), true};
        case Op::Insert: {
            // vec with the components named by imm replaced: a constructor of the kept and new components
            const int n = width(i.type), k = swizzle_count(i.imm);
            const bool vector_value = width(type_of(i.args[1])) > 1;
            std::vector<std::string> c(static_cast<size_t>(n));
            for (int j = 0; j < n; ++j) c[j] = operand(i.args[0]) + "." + "xyzw"[j];
            for (int j = 0; j < k; ++j)
                c[swizzle_comp(i.imm, j)] =
                    vector_value ? operand(i.args[1]) + "." + "xyzw"[j] : arg(i.args[1]);
            std::string s = std::string(glsl_type(i.type)) + "(";
            for (int j = 0; j < n; ++j) s += (j ? ", " : "") + c[j];
            return {s + ")", true};
        }
        case Op::ExtractDyn:
            return {operand(i.args[0]) + "[clamp(" + arg(i.args[1]) + ", 0, " +
                        std::to_string(width(t0) - 1) + ")]",
                    true};
        default: throw EmitError("cannot write op " + std::string(op_name(i.op)) + " as an expression");
        }
    }

    Expr call(std::string_view name, const std::vector<ValueId>& args) const {
        std::string s = std::string(name) + "(";
        for (size_t k = 0; k < args.size(); ++k) s += (k ? ", " : "") + arg(args[k]);
        return {s + ")", true};
    }
    // T(name(a.x, b.x), name(a.y, b.y), ...): a scalar helper applied per component (scalar operands
    // are passed whole)
    Expr per_component(std::string_view name, Type t, const std::vector<ValueId>& args) {
        env_.helpers->use(name, 1);
        // a vector operand is read once per component: one that is not a name gets a temporary first
        for (ValueId v : args)
            if (width(type_of(v)) > 1 && !is_name(v) && !is_constant(v)) {
                const std::string tmp = names_.unique("t" + std::to_string(++temps_));
                line(qualifier(type_of(v)) + std::string(glsl_type(type_of(v))) + " " + tmp + " = " + arg(v) +
                         ";",
                     {});
                expr_[v] = {tmp, true};
            }
        std::string s = std::string(glsl_type(t)) + "(";
        for (int c = 0; c < width(t); ++c) {
            s += (c ? ", " : "") + std::string(name) + "(";
            for (size_t k = 0; k < args.size(); ++k) s += (k ? ", " : "") + component(args[k], c);
            s += ")";
        }
        return {s + ")", true};
    }

    void value(const Inst& i) {
        const ValueId v = i.result;
        if (i.op == Op::InsertDyn) {
            // v with v[clamp(i)] = x: a copy, then an indexed store
            const std::string t = names_.unique("t" + std::to_string(++temps_));
            line(std::string(glsl_type(i.type)) + " " + t + " = " + arg(i.args[0]) + ";", i.loc);
            line(t + "[clamp(" + arg(i.args[1]) + ", 0, " + std::to_string(width(i.type) - 1) +
                     ")] = " + arg(i.args[2]) + ";",
                 i.loc);
            expr_[v] = {t, true};
            return;
        }
        Expr e = expression(i);
        if (always_inline(i.op) || (inline_[v] && e.text.size() <= kMaxInlineLength)) {
            expr_[v] = std::move(e);
            return;
        }
        const std::string t = names_.unique("t" + std::to_string(++temps_));
        line(qualifier(i.type) + std::string(glsl_type(i.type)) + " " + t + " = " + e.text + ";", i.loc);
        expr_[v] = {t, true};
    }

    // Component c of v as an operand: v itself for a scalar, the literal for a constant, else v.x ...
    std::string component(ValueId v, int c) const {
        if (width(type_of(v)) == 1) return arg(v);
        if (is_constant(v)) {
            const Constant& k = def_.at(v).region->insts[def_.at(v).index].konst;
            return constant_text(Constant{scalar_of(k.type), {k.v[c], 0, 0, 0}});
        }
        return operand(v) + "." + "xyzw"[c];
    }
    bool is_constant(ValueId v) const {
        const Site& d = def_.at(v);
        return d.region && d.region->insts[d.index].op == Op::Const;
    }

    // The value is a name or a literal: no arithmetic for `precise` to protect.
    bool is_name(ValueId v) const {
        const std::string& t = expr_[v].text;
        return !t.empty() && std::all_of(t.begin(), t.end(), [](char c) {
            return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
        });
    }

    std::string qualifier(Type t) const { return is_float_based(t) ? env_.precise : std::string(); }

    void region(const Region& r) {
        for (const Inst& i : r.insts) statement(i);
    }

    void nested(const Region& r) {
        ++depth_;
        region(r);
        --depth_;
    }

    void statement(const Inst& i) {
        switch (i.op) {
        case Op::Store:
            line(vars_.at(static_cast<size_t>(i.imm)) + " = " + arg(i.args[0]) + ";", i.loc);
            return;
        case Op::Call: throw EmitError("a call is left in the IR (run the inline pass first)");
        case Op::If: {
            const bool then_empty = i.regions[0].insts.empty(), else_empty = i.regions[1].insts.empty();
            if (then_empty && else_empty) return;
            if (then_empty) {
                line("if (!" + operand(i.args[0]) + ") {", i.loc);
                nested(i.regions[1]);
            } else {
                line("if (" + arg(i.args[0]) + ") {", i.loc);
                nested(i.regions[0]);
                if (!else_empty) {
                    line("} else {", {});
                    nested(i.regions[1]);
                }
            }
            line("}", {});
            return;
        }
        case Op::Loop: {
            // The body completes at most imm times; its entry imm + 1 leaves through `break`.
            const std::string trip = names_.unique("trip" + std::to_string(++trips_));
            line("for (int " + trip + " = 0; " + trip + " <= " + std::to_string(i.imm) + "; ++" + trip +
                     ") {",
                 i.loc);
            loops_.push_back({false, &i.regions[1], false});
            ++depth_;
            region(i.regions[0]);
            if (!ends_with_terminator(i.regions[0])) latch();
            --depth_;
            loops_.pop_back();
            line("}", {});
            return;
        }
        case Op::ForeachLight: {
            if (env_.light_point.empty()) throw EmitError("a light loop, but this form has no lights");
            env_.helpers->use("lobe_sample_light");
            line("for (int lobe_li = 0; lobe_li < " + std::to_string(kMaxLights) + "; ++lobe_li) {", i.loc);
            ++depth_;
            line("if (lobe_li >= u_light_count) break;", {});
            line("lobe_LightSample lobe_light = lobe_sample_light(lobe_li, " + env_.light_point + ");", {});
            --depth_;
            loops_.push_back({true, nullptr, false});
            nested(i.regions[0]);
            loops_.pop_back();
            line("}", {});
            return;
        }
        case Op::Break: line("break;", i.loc); return;
        case Op::Continue:
            if (!loops_.empty() && !loops_.back().light && !loops_.back().in_latch) latch();
            line("continue;", i.loc);
            return;
        case Op::Ret: {
            if (i.args.empty()) {
                line("return;", i.loc);
                return;
            }
            const Type t = f_.type_of(i.args[0]);
            if (qualifier(t).empty() || is_name(i.args[0])) {
                line("return " + arg(i.args[0]) + ";", i.loc);
                return;
            }
            // through a precise temporary: an expression in `return` is not qualified
            const std::string r = names_.unique("t" + std::to_string(++temps_));
            line(qualifier(t) + std::string(glsl_type(t)) + " " + r + " = " + arg(i.args[0]) + ";", i.loc);
            line("return " + r + ";", i.loc);
            return;
        }
        default: value(i); return;
        }
    }

    // The latch of the innermost loop, written where control reaches it (end of body, each continue).
    void latch() {
        LoopFrame& frame = loops_.back();
        frame.in_latch = true;
        region(*frame.latch);
        frame.in_latch = false;
    }

    const Function& f_;
    const FunctionEnv& env_;
    NameTable names_;
    std::vector<Expr> expr_;
    std::vector<bool> inline_;
    std::vector<std::set<int>> deps_;
    std::vector<Site> def_, use_;
    std::vector<uint32_t> uses_;
    std::vector<std::string> vars_;
    std::vector<LoopFrame> loops_;
    std::string out_, last_where_;
    int depth_ = 0, temps_ = 0, trips_ = 0;
};

} // namespace

std::string emit_function(const Function& fn, const std::string& signature, const FunctionEnv& env) {
    return Emitter(fn, env).run(signature);
}

} // namespace lobe::glsl
