// The batched interpreter's bytecode: an IR module (after inlining) compiled to a flat list of
// slot ops (SlotOp; an IR instruction is an Inst) over *component slots*. A slot holds one float (or int, or
// mask) per lane of a batch, in SoA form, so every op runs one tight loop per component over the batch:
// dispatch is paid once per op per batch, not once per pixel. Swizzles, splats, constructs and inserts cost
// nothing at run time: they only rename slots. Slots are reused once their value is dead.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "lang/ir/eval.h"
#include "lang/ir/ir.h"

namespace lobe::interp {

constexpr int kLanes = 256; // the largest batch (the rasterizer's kMaxBatch)

using SlotId = uint16_t;
constexpr SlotId kNoSlot = 0xFFFF;

enum class Code : uint8_t {
    Compute, // a pure IR op over slots
    Copy,    // dst = src (load of a variable: a snapshot)
    Store,   // variable slots = src under the current mask
    If,      // cond slot; then [pc+1, mid), else [mid, end)
    Loop,    // body [pc+1, mid), latch [mid, end); imm = trip bound
    Lights,  // body [pc+1, end): once per light, light-field slots filled first
    Break,
    Continue,
    Ret, // the result slots
};

struct SlotOp {
    Code code = Code::Compute;
    Op op = Op::Const;
    Type type = Type::Void;      // result type
    Type arg_type = Type::Void;  // type of the first operand (dot, length, convert, comparisons)
    Type arg2_type = Type::Void; // type of the second operand (insert_dyn's value, ...)
    uint8_t nargs = 0;
    std::array<SlotId, 4> dst{kNoSlot, kNoSlot, kNoSlot, kNoSlot};
    std::array<std::array<SlotId, 4>, 3> src{};
    int32_t imm = 0;
    uint32_t mid = 0, end = 0; // region extents (control slot ops)
};

struct Bytecode {
    std::vector<SlotOp> code;
    int slot_count = 0;
    int mask_depth = 0; // deepest nesting of masked regions
    // slots the caller fills per batch (kNoSlot where the program does not read that global)
    std::array<std::array<SlotId, 4>, kGlobalCount> global_slots{};
    std::array<bool, kGlobalCount> globals_needed{};
    bool uses_lights = false;
    std::array<SlotId, 3> light_L{}, light_color{};
    SlotId light_distance = kNoSlot;
    // constants (and bound parameters): slot <- value, filled when a Frame is made; `type` is the
    // component's scalar type (Bool, Int or Float), `value` its exact value
    struct SlotConstant {
        SlotId slot;
        Type type;
        double value;
    };
    std::vector<SlotConstant> constants;
    std::array<SlotId, 4> result{};
    Type result_type = Type::Vec3;

    std::string describe() const; // a listing, for debugging and tests
};

// Compiles the entry function of `m` (which must be call-free: run the inline pass first) with its
// parameters bound to `params` (empty: the defaults). Throws std::runtime_error on IR it cannot run.
Bytecode compile(const Module& m, const std::vector<Constant>& params = {});

} // namespace lobe::interp
