#include "lang/ir/fast_math.h"

#include <emmintrin.h>
#include <sleef.h>

namespace lobe::sem {
namespace {

using V = __m128;
using Fn1 = decltype(&Sleef_expf4_u10sse2); // SLEEF declares its functions with a const return
using Fn2 = decltype(&Sleef_powf4_u10sse2);

struct Entry {
    Fn1 f1;
    Fn2 f2;
    double ulp;
};

// Indexed by LibFn.
const Entry kTable[] = {
    {Sleef_expf4_u10sse2, nullptr, 1.0},   {Sleef_exp2f4_u35sse2, nullptr, 3.5},
    {Sleef_logf4_u35sse2, nullptr, 3.5},   {Sleef_log2f4_u35sse2, nullptr, 3.5},
    {Sleef_sinf4_u35sse2, nullptr, 3.5},   {Sleef_cosf4_u35sse2, nullptr, 3.5},
    {Sleef_tanf4_u35sse2, nullptr, 3.5},   {Sleef_asinf4_u35sse2, nullptr, 3.5},
    {Sleef_acosf4_u35sse2, nullptr, 3.5},  {Sleef_atanf4_u35sse2, nullptr, 3.5},
    {nullptr, Sleef_atan2f4_u35sse2, 3.5}, {nullptr, Sleef_powf4_u10sse2, 1.0},
};
static_assert(sizeof(kTable) / sizeof(kTable[0]) == static_cast<int>(LibFn::Pow) + 1);

} // namespace

void fast_call_n(LibFn f, const float* a, const float* b, float* o, int n) {
    const Entry& e = kTable[static_cast<int>(f)];
    int i = 0;
    if (e.f1) {
        for (; i + 4 <= n; i += 4) _mm_storeu_ps(o + i, e.f1(_mm_loadu_ps(a + i)));
    } else {
        for (; i + 4 <= n; i += 4) _mm_storeu_ps(o + i, e.f2(_mm_loadu_ps(a + i), _mm_loadu_ps(b + i)));
    }
    if (i < n) { // the tail through a padded block: lanes are independent, so the values are the same
        alignas(16) float x[4] = {}, y[4] = {}, r[4];
        for (int k = 0; i + k < n; ++k) x[k] = a[i + k], y[k] = b ? b[i + k] : 0.0f;
        V v = e.f1 ? e.f1(_mm_load_ps(x)) : e.f2(_mm_load_ps(x), _mm_load_ps(y));
        _mm_store_ps(r, v);
        for (int k = 0; i + k < n; ++k) o[i + k] = r[k];
    }
}

float fast_call(LibFn f, float a, float b) {
    float r;
    fast_call_n(f, &a, &b, &r, 1);
    return r;
}

double fast_ulp_bound(LibFn f) {
    return kTable[static_cast<int>(f)].ulp;
}

} // namespace lobe::sem
