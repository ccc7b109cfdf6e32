// The fast policy's 8-wide AVX2 + FMA SLEEF calls (see fast_math.h), in a file of their own because
// it is compiled with -mavx2 -mfma: it includes nothing with inline functions another file could
// share (an AVX copy of one must never be what a CPU without AVX runs), and fast_math.cpp calls it
// only where the CPU has both extensions.
#include <immintrin.h>
#include <sleef.h>

namespace lobe::sem {
namespace {

using V = __m256;
using Fn1 = V (*)(V);
using Fn2 = V (*)(V, V);
struct Entry {
    Fn1 f1;
    Fn2 f2;
};
// SLEEF declares its functions with a const return type: cast them to plain pointers.
template <class F> Fn1 fn1(F f) {
    return reinterpret_cast<Fn1>(f);
}
template <class F> Fn2 fn2(F f) {
    return reinterpret_cast<Fn2>(f);
}

// Indexed as LibFn (semantics.h): exp exp2 log log2 sin cos tan asin acos atan atan2 pow. The same
// bounds as the SSE2 table: _u10 for exp and pow, _u35 for the rest.
const Entry kTable[] = {
    {fn1(Sleef_expf8_u10avx2), nullptr},   {fn1(Sleef_exp2f8_u35avx2), nullptr},
    {fn1(Sleef_logf8_u35avx2), nullptr},   {fn1(Sleef_log2f8_u35avx2), nullptr},
    {fn1(Sleef_sinf8_u35avx2), nullptr},   {fn1(Sleef_cosf8_u35avx2), nullptr},
    {fn1(Sleef_tanf8_u35avx2), nullptr},   {fn1(Sleef_asinf8_u35avx2), nullptr},
    {fn1(Sleef_acosf8_u35avx2), nullptr},  {fn1(Sleef_atanf8_u35avx2), nullptr},
    {nullptr, fn2(Sleef_atan2f8_u35avx2)}, {nullptr, fn2(Sleef_powf8_u10avx2)},
};
static_assert(sizeof(kTable) / sizeof(kTable[0]) == 12);

// SLEEF's u35 sin, cos and tan choose their argument reduction for the whole vector (the fast one only
// when every lane has |x| < 125, tan < 62.5; else a slower one whose results differ in the last bit), so
// a lane's value would depend on the other lanes of its batch. A block with a lane outside the fast range
// is computed lane by lane (each lane broadcast): what the scalar call (lane 0, zero padding) computes.
V call1(const Entry& e, int f, V x) {
    constexpr int kSin = 4, kTan = 6; // LibFn::Sin, Cos, Tan
    if (f < kSin || f > kTan) return e.f1(x);
    const V mag = _mm256_andnot_ps(_mm256_set1_ps(-0.0f), x);
    if (_mm256_movemask_ps(_mm256_cmp_ps(mag, _mm256_set1_ps(62.5f), _CMP_LT_OQ)) == 0xFF) return e.f1(x);
    alignas(32) float in[8], out[8];
    _mm256_store_ps(in, x);
    for (int k = 0; k < 8; ++k) out[k] = _mm256_cvtss_f32(e.f1(_mm256_set1_ps(in[k])));
    return _mm256_load_ps(out);
}

} // namespace

void fast_call_n_avx2(int f, const float* a, const float* b, float* o, int n) {
    const Entry& e = kTable[f];
    int i = 0;
    if (e.f1) {
        for (; i + 8 <= n; i += 8) _mm256_storeu_ps(o + i, call1(e, f, _mm256_loadu_ps(a + i)));
    } else {
        for (; i + 8 <= n; i += 8)
            _mm256_storeu_ps(o + i, e.f2(_mm256_loadu_ps(a + i), _mm256_loadu_ps(b + i)));
    }
    if (i < n) { // the tail through a padded block: lanes are independent, so the values are the same
        alignas(32) float x[8] = {}, y[8] = {}, r[8];
        for (int k = 0; i + k < n; ++k) x[k] = a[i + k], y[k] = b ? b[i + k] : 0.0f;
        V v = e.f1 ? call1(e, f, _mm256_load_ps(x)) : e.f2(_mm256_load_ps(x), _mm256_load_ps(y));
        _mm256_store_ps(r, v);
        for (int k = 0; i + k < n; ++k) o[i + k] = r[k];
    }
}

} // namespace lobe::sem
