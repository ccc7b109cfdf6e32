// Runs a compiled Bytecode over a batch of up to kLanes shading points in an arithmetic policy
// (lang/ir/policy.h). One Frame per thread: the caller fills the global lanes it needs
// (Bytecode::globals_needed), calls run(), and reads the result lanes. Inputs and results are
// float lanes in every policy; under `double` the frame widens the inputs, computes everything in
// double and rounds the results once. Inactive lanes are computed too (every op is defined for
// every input) and masked only where it matters: stores to variables and the light loop's exits.
#pragma once
#include <array>
#include <memory>
#include <span>

#include "lang/ir/policy.h"
#include "lang/light_model.h"
#include "runtime/interp/bytecode.h"

namespace lobe::interp {

// The policy-specific engine behind a Frame (interpreter.cpp instantiates one per policy).
class Engine {
  public:
    virtual ~Engine() = default;
    virtual void run(int count, std::span<const LightDesc> lights) = 0;
    std::array<std::array<float*, 4>, kGlobalCount> globals{}; // input lanes (null: not read)
    std::array<const float*, 4> results{};
};

class Frame {
  public:
    explicit Frame(const Bytecode& p, MathPolicy m = MathPolicy::Exact);
    // Lane array of a global's component, to be filled for lanes [0, count); nullptr if unused.
    float* global(GlobalId g, int comp) { return e_->globals[static_cast<int>(g)][comp]; }
    // Runs the program for lanes [0, count), count <= kLanes.
    void run(int count, std::span<const LightDesc> lights) { e_->run(count, lights); }
    const float* result(int comp) const { return e_->results[comp]; }
    MathPolicy policy() const { return policy_; }

  private:
    std::unique_ptr<Engine> e_;
    MathPolicy policy_;
};

} // namespace lobe::interp
