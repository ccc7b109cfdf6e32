// Runs a compiled Bytecode over a batch of up to kLanes shading points. One Frame per thread:
// the caller fills the global slots it needs (Bytecode::globals_needed), calls run(), and reads
// the result slots. Inactive lanes are computed too (every op is defined for every input) and
// masked only where it matters: stores to variables and the light loop's early exits.
#pragma once
#include <span>
#include <vector>

#include "lang/light_model.h"
#include "runtime/interp/bytecode.h"

namespace lobe::interp {

class Frame {
  public:
    explicit Frame(const Bytecode& p);
    // Lane array of a global's component, to be filled for lanes [0, count); nullptr if unused.
    float* global(GlobalId g, int comp);
    // Runs the program for lanes [0, count), count <= kLanes.
    void run(int count, std::span<const LightDesc> lights);
    const float* result(int comp) const { return slot(p_.result[comp]); }

  private:
    float* slot(SlotId s) { return reinterpret_cast<float*>(storage_ + static_cast<size_t>(s) * kLanes); }
    const float* slot(SlotId s) const {
        return reinterpret_cast<const float*>(storage_ + static_cast<size_t>(s) * kLanes);
    }
    uint32_t* mask_at(int k) { return masks_.data() + static_cast<size_t>(k) * kLanes; }

    struct LoopState {
        uint32_t* brk;  // lanes that left the loop
        uint32_t* cont; // lanes that left this iteration
    };
    // Executes code[begin, end) for the lanes in `mask`; returns false when no lane is left.
    void exec(uint32_t begin, uint32_t end, uint32_t* mask, int depth, LoopState* loop);
    void compute(const struct SlotOp& in);

    const Bytecode& p_;
    std::vector<uint32_t> buffer_;
    uint32_t* storage_ = nullptr;
    std::vector<uint32_t> masks_;
    int n_ = 0; // lanes computed: count rounded up to a multiple of 8
    int count_ = 0;
    std::span<const LightDesc> lights_;
};

} // namespace lobe::interp
