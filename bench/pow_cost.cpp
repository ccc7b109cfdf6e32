// The cost per lane of pow in the exact policy (glibc's scalar powf, through sem::Libm's batch
// call, as the interpreter's fused loop calls it) and in the fast policy (SLEEF's powf u10 through
// sem::fast_call_n, as the interpreter calls it), on 256-lane batches of four input classes: x = 0
// (blinn_phong's max(N.H, 0) facing away from a light), x^64 underflowing, x^64 in the normal range,
// and the mix a 1080p blinn_phong frame sees. Times are thread CPU time, so other processes on the
// machine move them less than wall time; the two policies alternate, median of 7 rounds. Usage:
//   bench_pow_cost [--reps N]
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <vector>

#include "lang/ir/fast_math.h"

namespace {
using lobe::sem::LibFn;
constexpr int kLanes = 256;

double thread_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// ns per lane of `call` over `reps` batches
template <class F> double ns_per_lane(F call, int reps) {
    const double t0 = thread_seconds();
    for (int r = 0; r < reps; ++r) call();
    return (thread_seconds() - t0) * 1e9 / (double(reps) * kLanes);
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}
} // namespace

int main(int argc, char** argv) {
    int reps = 20000;
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "--reps") == 0) reps = std::atoi(argv[i + 1]);
    struct Class {
        const char* name;
        float lo, hi, zero_share; // x uniform in [lo, hi), a share of the lanes set to 0
    };
    const Class classes[] = {{"x = 0", 0, 0, 1},
                             {"x^64 underflows (x in [0.1, 0.2))", 0.1f, 0.2f, 0},
                             {"x^64 normal (x in [0.5, 1))", 0.5f, 1.0f, 0},
                             {"mixed: x in [0, 1), a quarter 0", 0, 1, 0.25f}};
    std::printf("pow(x, 64) per lane, thread CPU time, median of 7 alternated rounds of %d batches of %d "
                "(fast: SLEEF %s)\n",
                reps, kLanes, lobe::sem::fast_math_isa());
    for (const Class& c : classes) {
        std::vector<float> x(kLanes), y(kLanes, 64.0f), o(kLanes);
        unsigned s = 12345;
        for (int i = 0; i < kLanes; ++i) {
            s = s * 1664525u + 1013904223u;
            const float u = float(s >> 8) / 16777216.0f;
            x[i] = float(i % 4) < c.zero_share * 4 ? 0.0f : c.lo + (c.hi - c.lo) * u;
        }
        std::vector<double> exact, fast;
        for (int round = 0; round < 7; ++round) {
            exact.push_back(ns_per_lane(
                [&] {
                    lobe::sem::Libm::call_n<LibFn::Pow>(x.data(), y.data(), o.data(), kLanes);
                    asm volatile("" : : "r"(o.data()) : "memory");
                },
                reps));
            fast.push_back(ns_per_lane(
                [&] {
                    lobe::sem::fast_call_n(LibFn::Pow, x.data(), y.data(), o.data(), kLanes);
                    asm volatile("" : : "r"(o.data()) : "memory");
                },
                reps));
        }
        std::printf("  %-36s exact %.2f ns, fast %.2f ns (fast / exact %.2f)\n", c.name, median(exact),
                    median(fast), median(fast) / median(exact));
    }
    return 0;
}
