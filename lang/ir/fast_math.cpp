#include "lang/ir/fast_math.h"

#include <immintrin.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <sleef.h>

namespace lobe::sem {
void fast_call_n_avx2(int f, const float* a, const float* b, float* o, int n); // fast_math_avx2.cpp
namespace {

using V = __m128;
using Fn1 = V (*)(V);
using Fn2 = V (*)(V, V);
struct Entry {
    Fn1 f1;
    Fn2 f2;
    double ulp; // SLEEF's documented bound
};
// SLEEF declares its functions with a const return type: cast them to plain pointers.
template <class F> Fn1 fn1(F f) {
    return reinterpret_cast<Fn1>(f);
}
template <class F> Fn2 fn2(F f) {
    return reinterpret_cast<Fn2>(f);
}

// Indexed by LibFn (fast_math_avx2.cpp has the same table 8 wide).
const Entry kSse2[] = {
    {fn1(Sleef_expf4_u10sse2), nullptr, 1.0},   {fn1(Sleef_exp2f4_u35sse2), nullptr, 3.5},
    {fn1(Sleef_logf4_u35sse2), nullptr, 3.5},   {fn1(Sleef_log2f4_u35sse2), nullptr, 3.5},
    {fn1(Sleef_sinf4_u35sse2), nullptr, 3.5},   {fn1(Sleef_cosf4_u35sse2), nullptr, 3.5},
    {fn1(Sleef_tanf4_u35sse2), nullptr, 3.5},   {fn1(Sleef_asinf4_u35sse2), nullptr, 3.5},
    {fn1(Sleef_acosf4_u35sse2), nullptr, 3.5},  {fn1(Sleef_atanf4_u35sse2), nullptr, 3.5},
    {nullptr, fn2(Sleef_atan2f4_u35sse2), 3.5}, {nullptr, fn2(Sleef_powf4_u10sse2), 1.0},
};
static_assert(sizeof(kSse2) / sizeof(kSse2[0]) == static_cast<int>(LibFn::Pow) + 1);

// SLEEF's u35 sin, cos and tan choose their argument reduction for the whole vector (the fast one only
// when every lane has |x| < 125, tan < 62.5; else a slower one whose results differ in the last bit), so
// a lane's value would depend on the other lanes of its batch. A block with a lane outside the fast range
// is computed lane by lane (each lane broadcast): what the scalar call (lane 0, zero padding) computes.
// fast_math_avx2.cpp does the same 8 wide.
V call1(const Entry& e, LibFn f, V x) {
    if (f != LibFn::Sin && f != LibFn::Cos && f != LibFn::Tan) return e.f1(x);
    const V mag = _mm_andnot_ps(_mm_set1_ps(-0.0f), x);
    if (_mm_movemask_ps(_mm_cmplt_ps(mag, _mm_set1_ps(62.5f))) == 0xF) return e.f1(x);
    alignas(16) float in[4], out[4];
    _mm_store_ps(in, x);
    for (int k = 0; k < 4; ++k) out[k] = _mm_cvtss_f32(e.f1(_mm_set1_ps(in[k])));
    return _mm_load_ps(out);
}

void call_n_sse2(LibFn f, const float* a, const float* b, float* o, int n) {
    const Entry& e = kSse2[static_cast<int>(f)];
    int i = 0;
    if (e.f1) {
        for (; i + 4 <= n; i += 4) _mm_storeu_ps(o + i, call1(e, f, _mm_loadu_ps(a + i)));
    } else {
        for (; i + 4 <= n; i += 4) _mm_storeu_ps(o + i, e.f2(_mm_loadu_ps(a + i), _mm_loadu_ps(b + i)));
    }
    if (i < n) { // the tail through a padded block: lanes are independent, so the values are the same
        alignas(16) float x[4] = {}, y[4] = {}, r[4];
        for (int k = 0; i + k < n; ++k) x[k] = a[i + k], y[k] = b ? b[i + k] : 0.0f;
        V v = e.f1 ? call1(e, f, _mm_load_ps(x)) : e.f2(_mm_load_ps(x), _mm_load_ps(y));
        _mm_store_ps(r, v);
        for (int k = 0; i + k < n; ++k) o[i + k] = r[k];
    }
}

using CallN = void (*)(LibFn, const float*, const float*, float*, int);

// lang/ir/fast_math_avx2.cpp, compiled with -mavx2 -mfma; called only where the CPU has both.
void call_n_avx2(LibFn f, const float* a, const float* b, float* o, int n) {
    static_assert(static_cast<int>(LibFn::Pow) == 11, "fast_math_avx2.cpp indexes its table by LibFn");
    fast_call_n_avx2(static_cast<int>(f), a, b, o, n);
}

// Chosen once per process: the scalar path (constant folder) and the batched one (interpreter) use
// the same width, so folding = execution holds on every machine.
struct Dispatch {
    CallN call_n;
    const char* isa;
};
Dispatch choose() {
    if (const char* want = std::getenv("LOBE_FAST_ISA"); want && std::strcmp(want, "sse2") == 0)
        return {call_n_sse2, "sse2"};
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return {call_n_avx2, "avx2"};
    return {call_n_sse2, "sse2"};
}
const Dispatch& dispatch() {
    static const Dispatch d = choose();
    return d;
}

} // namespace

void fast_call_n(LibFn f, const float* a, const float* b, float* o, int n) {
    dispatch().call_n(f, a, b, o, n);
}

float fast_call(LibFn f, float a, float b) {
    float r;
    fast_call_n(f, &a, &b, &r, 1);
    return r;
}

double fast_ulp_bound(LibFn f) {
    return kSse2[static_cast<int>(f)].ulp;
}

const char* fast_math_isa() {
    return dispatch().isa;
}

bool fast_isa_available(FastIsa isa) {
    __builtin_cpu_init();
    return isa == FastIsa::Sse2 || (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"));
}

void fast_call_n_on(FastIsa isa, LibFn f, const float* a, const float* b, float* o, int n) {
    if (!fast_isa_available(isa)) throw std::invalid_argument("fast_call_n_on: this CPU lacks AVX2 + FMA");
    (isa == FastIsa::Avx2 ? call_n_avx2 : call_n_sse2)(f, a, b, o, n);
}

} // namespace lobe::sem
