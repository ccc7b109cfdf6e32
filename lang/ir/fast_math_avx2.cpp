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

} // namespace

void fast_call_n_avx2(int f, const float* a, const float* b, float* o, int n) {
    const Entry& e = kTable[f];
    int i = 0;
    if (e.f1) {
        for (; i + 8 <= n; i += 8) _mm256_storeu_ps(o + i, e.f1(_mm256_loadu_ps(a + i)));
    } else {
        for (; i + 8 <= n; i += 8)
            _mm256_storeu_ps(o + i, e.f2(_mm256_loadu_ps(a + i), _mm256_loadu_ps(b + i)));
    }
    if (i < n) { // the tail through a padded block: lanes are independent, so the values are the same
        alignas(32) float x[8] = {}, y[8] = {}, r[8];
        for (int k = 0; i + k < n; ++k) x[k] = a[i + k], y[k] = b ? b[i + k] : 0.0f;
        V v = e.f1 ? e.f1(_mm256_load_ps(x)) : e.f2(_mm256_load_ps(x), _mm256_load_ps(y));
        _mm256_store_ps(r, v);
        for (int k = 0; i + k < n; ++k) o[i + k] = r[k];
    }
}

} // namespace lobe::sem
