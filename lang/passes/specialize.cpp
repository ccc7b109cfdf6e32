#include "lang/passes/specialize.h"

#include <cmath>
#include <limits>

#include "lang/ir/builder.h"
#include "lang/ir/eval_op.h"

namespace lobe {
namespace {

const char* kGlobalNames[] = {
#define GLOBAL(id, name, type, surface_only, doc) name,
#include "lang/globals.def"
};

Constant vec3c(const glm::vec3& v) {
    return {Type::Vec3, {v.x, v.y, v.z, 0}};
}

// Emits the fields of light `l` at the point P (sample_light, op by op) into the current region.
struct LightFields {
    ValueId L = 0, color = 0, distance = 0;
};

LightFields emit_light(Builder& b, const LightDesc& l, ValueId P) {
    LightFields f;
    if (l.type == LightType::Directional) {
        f.L = b.konst(vec3c(-l.direction));
        f.color = b.konst(vec3c(l.radiance));
        f.distance = b.konst(Constant::f(std::numeric_limits<float>::infinity()));
        return f;
    }
    ValueId d = b.op(Op::Sub, {b.konst(vec3c(l.position)), P});
    f.distance = b.op(Op::Length, {d});
    f.L = b.op(Op::Normalize, {d});
    ValueId atten =
        l.inverse_square ? b.op(Op::Div, {b.f(1.0), b.op(Op::Mul, {f.distance, f.distance})}) : b.f(1.0);
    if (l.type == LightType::Spot) {
        ValueId cosang = b.op(Op::Neg, {b.op(Op::Dot, {f.L, b.konst(vec3c(l.direction))})});
        ValueId fall = b.op(Op::Smoothstep, {b.f(l.cos_outer), b.f(l.cos_inner), cosang});
        atten = b.op(Op::Mul, {atten, fall});
    }
    f.color = b.op(Op::Mul, {b.konst(vec3c(l.radiance)), b.splat(atten, Type::Vec3)});
    return f;
}

// Break/continue that leave the light loop itself (not an inner loop).
bool exits_light_loop(const Region& r) {
    for (const Inst& i : r.insts) {
        if (i.op == Op::Break || i.op == Op::Continue) return true;
        if (i.op == Op::If && (exits_light_loop(i.regions[0]) || exits_light_loop(i.regions[1]))) return true;
    }
    return false;
}

// Rewrites the light loop's own `break` into `store done, true; break` (inner loops untouched).
void mark_breaks(Function& f, Region& r, int done_var) {
    for (size_t k = 0; k < r.insts.size(); ++k) {
        Inst& i = r.insts[k];
        if (i.op == Op::If) {
            mark_breaks(f, i.regions[0], done_var);
            mark_breaks(f, i.regions[1], done_var);
        } else if (i.op == Op::Break) {
            Inst c;
            c.op = Op::Const;
            c.type = Type::Bool;
            c.konst = Constant::b(true);
            c.result = f.new_value(Type::Bool);
            Inst s;
            s.op = Op::Store;
            s.args = {c.result};
            s.imm = done_var;
            r.insts.insert(r.insts.begin() + static_cast<long>(k), {c, s});
            k += 2;
        }
    }
}

struct Specializer {
    Module& m;
    Function& f;
    const SceneFacts& facts;
    std::vector<std::string>* notes;
    int unrolled = 0;

    void note(const std::string& s) {
        if (notes) notes->push_back(s);
    }

    // Replaces param/ambient/environment reads; unrolls light loops.
    void region(Region& r) {
        std::vector<Inst> out;
        out.reserve(r.insts.size());
        for (Inst& in : r.insts) {
            if (in.op == Op::Param && static_cast<size_t>(in.imm) < facts.params.size() &&
                facts.params[in.imm]) {
                in.op = Op::Const;
                in.konst = round_to(*facts.params[in.imm], MathPolicy::Exact);
                in.konst.type = in.type;
                in.imm = 0;
            } else if (in.op == Op::Global && in.imm == static_cast<int>(GlobalId::Ambient) &&
                       facts.ambient) {
                in.op = Op::Const;
                in.konst = round_to(*facts.ambient, MathPolicy::Exact);
                in.imm = 0;
            } else if (in.op == Op::Global && in.imm == static_cast<int>(GlobalId::Environment) &&
                       facts.environment) {
                in.op = Op::Const;
                in.konst = round_to(*facts.environment, MathPolicy::Exact);
                in.imm = 0;
            } else if (in.op == Op::ForeachLight && facts.lights_known) {
                unroll(in, out);
                continue;
            }
            for (auto& sub : in.regions) region(sub);
            out.push_back(std::move(in));
        }
        r.insts = std::move(out);
    }

    void unroll(Inst& loop, std::vector<Inst>& out) {
        ++unrolled;
        region(loop.regions[0]); // bind parameters and globals in the body before copying it
        const Region& body = loop.regions[0];
        const bool exits = exits_light_loop(body);
        int done = -1;
        Region seq;
        Builder top(f, seq);
        ValueId P = top.global(GlobalId::P, Type::Vec3);
        if (exits) {
            done = top.var("lights_done", Type::Bool);
            top.store(done, top.konst(Constant::b(false)));
        }
        for (const LightDesc& l : facts.lights) {
            Region copy;
            Builder b(f, copy);
            LightFields lf = emit_light(b, l, P);
            // values defined before the loop keep their ids; the body's get fresh ones per copy
            std::vector<ValueId> vmap(f.values.size());
            for (size_t v = 0; v < vmap.size(); ++v) vmap[v] = static_cast<ValueId>(v);
            clone_region(f, body, copy, vmap, 0, [&](const Inst& i, Region&, std::vector<ValueId>& map) {
                if (i.op != Op::LightField) return false;
                map[i.result] = i.imm == static_cast<int>(LightFieldId::L)       ? lf.L
                                : i.imm == static_cast<int>(LightFieldId::Color) ? lf.color
                                                                                 : lf.distance;
                return true;
            });
            if (!exits) {
                for (auto& i : copy.insts) seq.insts.push_back(std::move(i));
                continue;
            }
            // break/continue leave this light's copy: a one-trip loop whose latch breaks; a break
            // also sets `done`, which skips the copies of the later lights
            mark_breaks(f, copy, done);
            if (copy.insts.empty() || !(op_info(copy.insts.back().op).flags & TERM)) Builder(f, copy).brk();
            Inst once;
            once.op = Op::Loop;
            once.imm = 1;
            once.regions.resize(2);
            once.regions[0] = std::move(copy);
            Builder(f, once.regions[1]).brk();
            ValueId go = top.op(Op::Not, {top.load(done)});
            Inst guard;
            guard.op = Op::If;
            guard.args = {go};
            guard.regions.resize(2);
            guard.regions[0].insts.push_back(std::move(once));
            seq.insts.push_back(std::move(guard));
        }
        for (auto& i : seq.insts) out.push_back(std::move(i));
    }
};

} // namespace

void specialize(Module& m, const SceneFacts& facts, std::vector<std::string>* notes) {
    Function& f = m.functions[m.entry];
    Specializer s{m, f, facts, notes};
    s.region(f.body);
    if (!notes) return;
    int bound = 0;
    std::string open;
    for (size_t k = 0; k < m.params.size(); ++k) {
        if (k < facts.params.size() && facts.params[k])
            ++bound;
        else
            open += (open.empty() ? "" : ", ") + m.params[k].name;
    }
    notes->push_back("parameters: " + std::to_string(bound) + " of " + std::to_string(m.params.size()) +
                     " bound as constants" + (open.empty() ? "" : " (left open: " + open + ")"));
    if (s.unrolled) {
        int dir = 0, point = 0, spot = 0;
        for (const auto& l : facts.lights)
            (l.type == LightType::Directional ? dir
             : l.type == LightType::Point     ? point
                                                    : spot)++;
        std::string kinds = std::to_string(dir) + " directional, " + std::to_string(point) + " point, " +
                            std::to_string(spot) + " spot";
        notes->push_back(facts.lights.empty()
                             ? "light loop: removed (the scene has no direct lights)"
                             : "light loop: unrolled for " + std::to_string(facts.lights.size()) +
                                   " lights (" + kinds + "); each light computes only its kind's fields");
    }
    if (facts.ambient) notes->push_back("ambient: the constant " + facts.ambient->to_string());
    if (facts.environment) notes->push_back("environment: the constant " + facts.environment->to_string());
}

std::vector<std::string> globals_read(const Module& m) {
    std::vector<bool> seen(std::size(kGlobalNames), false);
    for (const auto& f : m.functions)
        for_each_inst(f.body, [&](const Inst& i) {
            if (i.op == Op::Global) seen[i.imm] = true;
            if (i.op == Op::ForeachLight)
                seen[static_cast<int>(GlobalId::P)] = true; // lights are evaluated at P
        });
    std::vector<std::string> out;
    for (size_t k = 0; k < seen.size(); ++k)
        if (seen[k]) out.push_back(kGlobalNames[k]);
    return out;
}

} // namespace lobe
