// A seeded generator of random, well-typed surface-form lobe materials (docs/testing.md, "Differential
// testing"): typed expressions over every builtin of lang/builtins.def and every operator, let-bound
// locals, if/else, bounded for loops (int and float counters, break, continue), bounded while and
// do-while loops, early returns, light
// loops, helper functions, params, and literals among the hard-case values. The same seed gives the
// same program on every machine (its own PRNG, no std distributions).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "lang/testgen/program.h"

namespace lobe::testgen {

struct GenOptions {
    int max_expr_depth = 4;
    int max_stmts = 7;   // per block
    int max_nesting = 3; // blocks inside the entry
    int max_helpers = 2;
};

// splitmix64: small, fast and the same everywhere.
class Rng {
  public:
    explicit Rng(uint64_t seed) : s_(seed) {}
    uint64_t next() {
        uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    int below(int n) { return n <= 0 ? 0 : int(next() % uint64_t(n)); }
    bool chance(double p) { return double(next() >> 11) * 0x1p-53 < p; }
    double unit() { return double(next() >> 11) * 0x1p-53; }
    template <class T> const T& pick(const std::vector<T>& v) { return v[size_t(below(int(v.size())))]; }

  private:
    uint64_t s_;
};

// The material `g`'s tree (render() gives the source); the material is always named "g".
Node generate(uint64_t seed, const GenOptions& options = {});

} // namespace lobe::testgen
