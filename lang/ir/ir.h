// The IR: typed values numbered per function, one instruction each, structured control flow
// (if / loop / foreach_light own nested regions). Mutable locals are variables accessed with
// load/store; the promote pass forwards stores to loads so the folder sees through them.
// A value may be used anywhere after its definition in the same region or in regions nested
// there (structured dominance). docs/ir.md describes the text form printed by ir/print.h.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lang/constant.h"
#include "lang/ir/ops.h"
#include "lang/ir/policy.h"
#include "lang/source.h"

namespace lobe {

using ValueId = uint32_t; // 0 = no value

struct Region;

struct Inst {
    Op op = Op::Const;
    Type type = Type::Void; // result type (Void when there is no result)
    ValueId result = 0;
    std::vector<ValueId> args;
    int32_t imm = 0;             // param/global/field/var/function index, swizzle code, loop trip bound
    Constant konst;              // Const only
    std::vector<Region> regions; // If: then, else; Loop: body, latch; ForeachLight: body
    Span loc;
};

struct Region {
    std::vector<Inst> insts;
};

struct Var {
    std::string name;
    Type type;
};

struct Function {
    std::string name;
    Type ret = Type::Void;
    std::vector<std::string> arg_names; // argument k is value k + 1
    std::vector<Type> values;           // type of each value; [0] unused
    std::vector<Var> vars;
    Region body;
    Span loc;

    size_t arg_count() const { return arg_names.size(); }
    ValueId new_value(Type t) {
        values.push_back(t);
        return static_cast<ValueId>(values.size() - 1);
    }
    Type type_of(ValueId v) const { return values[v]; }
};

struct IrParam {
    std::string name;
    Type type;
    Constant def;
    std::optional<Constant> lo, hi;
    std::string doc;
    Span loc;
    bool is_color = false; // declared as `color` (an alias of vec3): tools may offer a colour picker
};

enum class MaterialForm : uint8_t { Brdf, Surface };

struct Module {
    std::string material;
    MaterialForm form = MaterialForm::Brdf;
    std::vector<IrParam> params;
    std::vector<Function> functions; // functions[entry] is brdf/surface; calls name others by index
    int entry = 0;
    // The brdf form's optional importance sampling (docs/language.md): functions[sample_fn] is
    // `vec3 sample_brdf(vec2 u, vec3 V, vec3 N)`, functions[pdf_fn] `float pdf_brdf(vec3 L, vec3 V,
    // vec3 N)`; -1 when the material declares none. The environment integral's `lobe` scheme calls them.
    int sample_fn = -1, pdf_fn = -1;
    // Non-const file- and material-scope globals the functions read and write (gload / gstore #k).
    // Every entry function (brdf, surface, sample_brdf, pdf_brdf) starts by storing their initial
    // values, so each evaluation starts afresh; the inline pass turns them into the entry's locals.
    std::vector<Var> global_vars;
    Span loc;
    // The arithmetic the module is to be executed in (lang/ir/policy.h): the folder folds in it and
    // the back ends run it. Set by the material pipeline (lang/pipeline.h).
    MathPolicy math = MathPolicy::Exact;
};

// Walks every instruction of a region tree in program order (pre-order), with the nesting depth.
template <class F> void for_each_inst(Region& r, F&& f) {
    for (auto& inst : r.insts) {
        f(inst);
        for (auto& sub : inst.regions) for_each_inst(sub, f);
    }
}
template <class F> void for_each_inst(const Region& r, F&& f) {
    for (const auto& inst : r.insts) {
        f(inst);
        for (const auto& sub : inst.regions) for_each_inst(sub, f);
    }
}

// Copies `src` into `dst` as code of `into`: every result gets a new value of `into`, operands are
// mapped through `vmap` (indexed by the source's value ids; filled as results are copied) and
// variables are shifted by `var_base`. `hook` may take over an instruction (return true: it has
// set vmap for the result itself and nothing is copied).
using CloneHook = std::function<bool(const Inst&, Region& dst, std::vector<ValueId>& vmap)>;
void clone_region(Function& into, const Region& src, Region& dst, std::vector<ValueId>& vmap,
                  int var_base = 0, const CloneHook& hook = {});

// Counts the uses of every value of `fn`.
std::vector<uint32_t> count_uses(const Function& fn);
// Replaces operands according to `map` (map[v] != 0 means v -> map[v]); chains are followed.
void replace_uses(Function& fn, std::vector<ValueId>& map);

} // namespace lobe
