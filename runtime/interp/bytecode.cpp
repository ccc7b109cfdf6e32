#include "runtime/interp/bytecode.h"

#include <algorithm>
#include <bit>
#include <map>
#include <sstream>
#include <stdexcept>

#include "lang/ir/print.h"

namespace lobe::interp {
namespace {

// A virtual slot: one component's storage before physical slots are assigned.
struct VSlot {
    enum Kind : uint8_t { Temp, Permanent } kind = Temp;
    uint32_t def = 0;      // position of the defining instruction
    uint32_t last_use = 0; // position of the last use (extended over loops)
};

// One component of a constant: its scalar type and exact value (the Frame converts it to lanes).
std::pair<Type, double> const_comp(const Constant& c, int k) {
    switch (scalar_of(c.type)) {
    case Type::Bool: return {Type::Bool, c.v[k] != 0 ? 1.0 : 0.0};
    case Type::Int: return {Type::Int, c.v[k]};
    default: return {Type::Float, c.v[k]};
    }
}

class Compiler {
  public:
    Compiler(const Module& m, const std::vector<Constant>& params)
        : m_(m), f_(m.functions[m.entry]), params_(params) {}

    Bytecode run() {
        for_each_inst(f_.body, [](const Inst& i) {
            if (i.op == Op::Call || i.op == Op::LoadGlobalVar || i.op == Op::StoreGlobalVar)
                throw std::runtime_error("interpreter: run the inline pass first (calls remain)");
        });
        comps_.assign(f_.values.size(), {});
        for (auto& c : comps_) c.fill(kNone);
        if (f_.arg_count() > 0)
            throw std::runtime_error(
                "interpreter: the entry function must take no arguments (wrap brdf first)");
        var_slots_.resize(f_.vars.size());
        for (size_t v = 0; v < f_.vars.size(); ++v)
            for (int c = 0; c < width(f_.vars[v].type); ++c) var_slots_[v][c] = permanent();
        analyze(f_.body);
        assign_slots();
        emit(f_.body, 0);
        p_.slot_count = static_cast<int>(next_phys_);
        return std::move(p_);
    }

  private:
    static constexpr uint32_t kNone = 0xFFFFFFFF;
    using Comps = std::array<uint32_t, 4>;

    uint32_t temp(uint32_t pos) {
        vslots_.push_back({VSlot::Temp, pos, pos});
        return static_cast<uint32_t>(vslots_.size() - 1);
    }
    uint32_t permanent() {
        vslots_.push_back({VSlot::Permanent, 0, 0});
        return static_cast<uint32_t>(vslots_.size() - 1);
    }
    uint32_t constant_slot(std::pair<Type, double> c) { // one slot per distinct (type, bits)
        const std::pair<Type, uint64_t> key{c.first, std::bit_cast<uint64_t>(c.second)};
        auto it = const_vslots_.find(key);
        if (it != const_vslots_.end()) return it->second;
        uint32_t v = permanent();
        const_vslots_[key] = v;
        const_values_[v] = c;
        return v;
    }
    void use(ValueId v, uint32_t pos) {
        for (uint32_t s : comps_[v])
            if (s != kNone) extend(s, pos);
    }
    void extend(uint32_t s, uint32_t pos) {
        VSlot& vs = vslots_[s];
        if (vs.kind != VSlot::Temp) return;
        uint32_t last = pos;
        for (const auto& [start, end] : loops_) // outermost first
            if (start > vs.def) {
                last = std::max(last, end);
                break;
            }
        vs.last_use = std::max(vs.last_use, last);
    }

    // Pass 1: positions, virtual slots, liveness.
    void analyze(const Region& r) {
        for (const Inst& i : r.insts) {
            uint32_t pos = pos_++;
            positions_.push_back(&i);
            if (i.op == Op::Loop || i.op == Op::ForeachLight) {
                uint32_t end_pos = pos + count_insts(i);
                loops_.push_back({pos, end_pos});
            }
            if (i.op == Op::ForeachLight) { // lights are evaluated at P
                auto& g = global_vslots_[static_cast<int>(GlobalId::P)];
                for (int c = 0; c < 3; ++c)
                    if (g[c] == kNone) g[c] = permanent();
            }
            for (ValueId a : i.args) use(a, pos);
            define(i, pos);
            for (const auto& sub : i.regions) analyze(sub);
            if (i.op == Op::Loop || i.op == Op::ForeachLight) loops_.pop_back();
        }
    }
    static uint32_t count_insts(const Inst& i) {
        uint32_t n = 0;
        for (const auto& sub : i.regions) for_each_inst(sub, [&](const Inst&) { ++n; });
        return n;
    }

    void define(const Inst& i, uint32_t pos) {
        if (!i.result) return;
        Comps& out = comps_[i.result];
        const int w = width(i.type);
        auto src = [&](size_t k) -> const Comps& { return comps_[i.args[k]]; };
        switch (i.op) {
        case Op::Const:
            for (int c = 0; c < w; ++c) out[c] = constant_slot(const_comp(i.konst, c));
            return;
        case Op::Param: {
            Constant v = static_cast<size_t>(i.imm) < params_.size() ? params_[i.imm] : m_.params[i.imm].def;
            v = round_to(v, MathPolicy::Exact);
            for (int c = 0; c < w; ++c) out[c] = constant_slot(const_comp(v, c));
            return;
        }
        case Op::Global: {
            auto& g = global_vslots_[i.imm];
            for (int c = 0; c < w; ++c) {
                if (g[c] == kNone) g[c] = permanent();
                out[c] = g[c];
            }
            return;
        }
        case Op::LightField: {
            auto& l = light_vslots_[i.imm];
            for (int c = 0; c < w; ++c) {
                if (l[c] == kNone) l[c] = permanent();
                out[c] = l[c];
            }
            return;
        }
        case Op::Swizzle:
            for (int c = 0; c < swizzle_count(i.imm); ++c) out[c] = src(0)[swizzle_comp(i.imm, c)];
            return;
        case Op::Splat:
            for (int c = 0; c < w; ++c) out[c] = src(0)[0];
            return;
        case Op::Construct: {
            int c = 0;
            for (size_t k = 0; k < i.args.size(); ++k)
                for (int j = 0; j < width(f_.type_of(i.args[k])); ++j) out[c++] = src(k)[j];
            return;
        }
        case Op::Insert:
            out = src(0);
            for (int c = 0; c < swizzle_count(i.imm); ++c) out[swizzle_comp(i.imm, c)] = src(1)[c];
            return;
        default:
            for (int c = 0; c < w; ++c) out[c] = temp(pos);
            return;
        }
    }

    // Pass 2: physical slots. Permanent slots first, then temps by definition order, reusing
    // slots whose last use lies before the definition.
    void assign_slots() {
        phys_.assign(vslots_.size(), kNoSlot);
        for (size_t s = 0; s < vslots_.size(); ++s)
            if (vslots_[s].kind == VSlot::Permanent) phys_[s] = static_cast<SlotId>(next_phys_++);
        std::vector<uint32_t> order;
        for (size_t s = 0; s < vslots_.size(); ++s)
            if (vslots_[s].kind == VSlot::Temp) order.push_back(static_cast<uint32_t>(s));
        std::stable_sort(order.begin(), order.end(),
                         [&](uint32_t a, uint32_t b) { return vslots_[a].def < vslots_[b].def; });
        std::multimap<uint32_t, SlotId> busy; // last_use -> physical slot
        std::vector<SlotId> free_list;
        for (uint32_t s : order) {
            const VSlot& vs = vslots_[s];
            while (!busy.empty() && busy.begin()->first < vs.def) {
                free_list.push_back(busy.begin()->second);
                busy.erase(busy.begin());
            }
            SlotId p;
            if (!free_list.empty()) {
                p = free_list.back();
                free_list.pop_back();
            } else {
                p = static_cast<SlotId>(next_phys_++);
            }
            if (next_phys_ >= kNoSlot) throw std::runtime_error("interpreter: too many slots");
            phys_[s] = p;
            busy.emplace(vs.last_use, p);
        }
        for (const auto& [v, c] : const_values_) p_.constants.push_back({phys_[v], c.first, c.second});
        for (int g = 0; g < kGlobalCount; ++g)
            for (int c = 0; c < 4; ++c) {
                p_.global_slots[g][c] = global_vslots_[g][c] == kNone ? kNoSlot : phys_[global_vslots_[g][c]];
                if (global_vslots_[g][c] != kNone) p_.globals_needed[g] = true;
            }
        for (int c = 0; c < 3; ++c) {
            p_.light_L[c] = light_vslots_[0][c] == kNone ? kNoSlot : phys_[light_vslots_[0][c]];
            p_.light_color[c] = light_vslots_[1][c] == kNone ? kNoSlot : phys_[light_vslots_[1][c]];
        }
        p_.light_distance = light_vslots_[2][0] == kNone ? kNoSlot : phys_[light_vslots_[2][0]];
    }

    std::array<SlotId, 4> phys(ValueId v) const {
        std::array<SlotId, 4> out{kNoSlot, kNoSlot, kNoSlot, kNoSlot};
        for (int c = 0; c < 4; ++c)
            if (comps_[v][c] != kNone) out[c] = phys_[comps_[v][c]];
        return out;
    }

    // Pass 3: the slot ops (none for an IR instruction that only renames slots).
    void emit(const Region& r, int depth) {
        p_.mask_depth = std::max(p_.mask_depth, depth);
        for (const Inst& i : r.insts) {
            SlotOp in;
            in.op = i.op;
            in.type = i.type;
            in.imm = i.imm;
            in.nargs = static_cast<uint8_t>(i.args.size());
            if (!i.args.empty()) in.arg_type = f_.type_of(i.args[0]);
            if (i.args.size() > 1) in.arg2_type = f_.type_of(i.args[i.args.size() - 1]);
            for (size_t k = 0; k < i.args.size() && k < 3; ++k) in.src[k] = phys(i.args[k]);
            if (i.result) in.dst = phys(i.result);
            switch (i.op) {
            case Op::Const:
            case Op::Param:
            case Op::Global:
            case Op::LightField:
            case Op::Swizzle:
            case Op::Splat:
            case Op::Construct:
            case Op::Insert: continue; // slot renaming only
            case Op::Load: {
                in.code = Code::Copy;
                for (int c = 0; c < 4; ++c)
                    in.src[0][c] = c < width(i.type) ? phys_[var_slots_[i.imm][c]] : kNoSlot;
                p_.code.push_back(in);
                continue;
            }
            case Op::Store: {
                in.code = Code::Store;
                in.type = f_.vars[i.imm].type;
                for (int c = 0; c < 4; ++c)
                    in.dst[c] = c < width(in.type) ? phys_[var_slots_[i.imm][c]] : kNoSlot;
                p_.code.push_back(in);
                continue;
            }
            case Op::If:
            case Op::Loop:
            case Op::ForeachLight: {
                in.code = i.op == Op::If ? Code::If : i.op == Op::Loop ? Code::Loop : Code::Lights;
                if (i.op == Op::ForeachLight) p_.uses_lights = true;
                size_t at = p_.code.size();
                p_.code.push_back(in);
                emit(i.regions[0], depth + 1);
                p_.code[at].mid = static_cast<uint32_t>(p_.code.size());
                if (i.regions.size() > 1) emit(i.regions[1], depth + 1);
                p_.code[at].end = static_cast<uint32_t>(p_.code.size());
                continue;
            }
            case Op::Break: in.code = Code::Break; break;
            case Op::Continue: in.code = Code::Continue; break;
            case Op::Ret:
                in.code = Code::Ret;
                if (!i.args.empty()) {
                    p_.result = phys(i.args[0]);
                    p_.result_type = f_.type_of(i.args[0]);
                }
                break;
            default: in.code = Code::Compute; break;
            }
            p_.code.push_back(in);
        }
    }

    const Module& m_;
    const Function& f_;
    const std::vector<Constant>& params_;
    Bytecode p_;
    std::vector<VSlot> vslots_;
    std::vector<Comps> comps_;
    std::vector<Comps> var_slots_;
    std::map<std::pair<Type, uint64_t>, uint32_t> const_vslots_;
    std::map<uint32_t, std::pair<Type, double>> const_values_; // virtual slot -> constant
    std::array<Comps, kGlobalCount> global_vslots_ = [] {
        std::array<Comps, kGlobalCount> a;
        for (auto& c : a) c.fill(kNone);
        return a;
    }();
    std::array<Comps, 3> light_vslots_ = [] {
        std::array<Comps, 3> a;
        for (auto& c : a) c.fill(kNone);
        return a;
    }();
    std::vector<std::pair<uint32_t, uint32_t>> loops_;
    std::vector<const Inst*> positions_;
    std::vector<SlotId> phys_;
    uint32_t pos_ = 0;
    uint32_t next_phys_ = 0;
};

} // namespace

Bytecode compile(const Module& m, const std::vector<Constant>& params) {
    return Compiler(m, params).run();
}

std::string Bytecode::describe() const {
    std::ostringstream out;
    out << "slots " << slot_count << ", constants " << constants.size() << ", instructions " << code.size()
        << "\n";
    for (size_t pc = 0; pc < code.size(); ++pc) {
        const SlotOp& in = code[pc];
        out << pc << ": ";
        switch (in.code) {
        case Code::Compute: out << op_name(in.op); break;
        case Code::Copy: out << "copy"; break;
        case Code::Store: out << "store"; break;
        case Code::If: out << "if mid " << in.mid << " end " << in.end; break;
        case Code::Loop: out << "loop max " << in.imm << " mid " << in.mid << " end " << in.end; break;
        case Code::Lights: out << "lights end " << in.end; break;
        case Code::Break: out << "break"; break;
        case Code::Continue: out << "continue"; break;
        case Code::Ret: out << "ret"; break;
        }
        out << "\n";
    }
    return out.str();
}

} // namespace lobe::interp
