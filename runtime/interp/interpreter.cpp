// The batched interpreter's dispatch loop and kernels. Every kernel calls the scalar functions
// of lang/ir/semantics.h lane by lane (so results are bit-identical to the constant folder and
// the reference evaluator); the loops are simple enough for the compiler to vectorize.
#include "runtime/interp/interpreter.h"

#include <algorithm>
#include <bit>
#include <cstring>

#include "lang/ir/semantics.h"

namespace lobe::interp {

namespace {
constexpr uint32_t kTrue = 0xFFFFFFFFu;
constexpr int kMasksPerLevel = 6;

inline uint32_t* as_u(float* p) {
    return reinterpret_cast<uint32_t*>(p);
}
inline const uint32_t* as_u(const float* p) {
    return reinterpret_cast<const uint32_t*>(p);
}
inline int32_t* as_i(float* p) {
    return reinterpret_cast<int32_t*>(p);
}
inline const int32_t* as_i(const float* p) {
    return reinterpret_cast<const int32_t*>(p);
}

} // namespace

Frame::Frame(const Bytecode& p) : p_(p) {
    // 64-byte aligned slot storage
    buffer_.assign(static_cast<size_t>(std::max(p.slot_count, 1)) * kLanes + 16, 0);
    auto addr = reinterpret_cast<uintptr_t>(buffer_.data());
    storage_ = buffer_.data() + ((64 - addr % 64) % 64) / sizeof(uint32_t);
    masks_.assign(static_cast<size_t>(p.mask_depth + 2) * kMasksPerLevel * kLanes, 0);
    for (const auto& [s, bits] : p.constants) {
        uint32_t* d = as_u(slot(s));
        for (int i = 0; i < kLanes; ++i) d[i] = bits;
    }
}

float* Frame::global(GlobalId g, int comp) {
    SlotId s = p_.global_slots[static_cast<int>(g)][comp];
    return s == kNoSlot ? nullptr : slot(s);
}

void Frame::run(int count, std::span<const LightDesc> lights) {
    count_ = count;
    n_ = std::min(kLanes, (count + 7) & ~7);
    lights_ = lights;
    uint32_t* m = mask_at(0);
    for (int i = 0; i < n_; ++i) m[i] = i < count ? kTrue : 0;
    exec(0, static_cast<uint32_t>(p_.code.size()), m, 0, nullptr);
}

void Frame::exec(uint32_t begin, uint32_t end, uint32_t* mask, int depth, LoopState* loop) {
    const int n = n_;
    for (uint32_t pc = begin; pc < end;) {
        const SlotOp& in = p_.code[pc];
        switch (in.code) {
        case Code::Compute:
            compute(in);
            ++pc;
            break;
        case Code::Copy:
            for (int c = 0; c < width(in.type); ++c)
                std::memcpy(slot(in.dst[c]), slot(in.src[0][c]), sizeof(float) * n);
            ++pc;
            break;
        case Code::Store:
            for (int c = 0; c < width(in.type); ++c) {
                uint32_t* d = as_u(slot(in.dst[c]));
                const uint32_t* s = as_u(slot(in.src[0][c]));
                for (int i = 0; i < n; ++i) d[i] = (s[i] & mask[i]) | (d[i] & ~mask[i]);
            }
            ++pc;
            break;
        case Code::If: {
            const uint32_t* cond = as_u(slot(in.src[0][0]));
            uint32_t* mt = mask_at((depth + 1) * kMasksPerLevel);
            uint32_t* me = mt + kLanes;
            uint32_t at = 0, ae = 0;
            for (int i = 0; i < n; ++i) {
                mt[i] = mask[i] & cond[i];
                me[i] = mask[i] & ~cond[i];
                at |= mt[i];
                ae |= me[i];
            }
            if (at) exec(pc + 1, in.mid, mt, depth + 1, loop);
            if (ae) exec(in.mid, in.end, me, depth + 1, loop);
            if (loop) { // lanes that broke or continued inside skip the rest of this region
                uint32_t left = 0;
                for (int i = 0; i < n; ++i) left |= (mask[i] &= ~(loop->brk[i] | loop->cont[i]));
                if (!left) return;
            }
            pc = in.end;
            break;
        }
        case Code::Loop:
        case Code::Lights: {
            uint32_t* live = mask_at((depth + 1) * kMasksPerLevel + 2);
            uint32_t* brk = live + kLanes;
            uint32_t* cont = brk + kLanes;
            uint32_t* cur = cont + kLanes;
            std::memcpy(live, mask, sizeof(uint32_t) * n);
            std::memset(brk, 0, sizeof(uint32_t) * n);
            LoopState ls{brk, cont};
            auto pass = [&](uint32_t b,
                            uint32_t e) { // runs [b, e) for the live lanes; false when none remain
                std::memcpy(cur, live, sizeof(uint32_t) * n);
                std::memset(cont, 0, sizeof(uint32_t) * n);
                exec(b, e, cur, depth + 1, &ls);
                uint32_t left = 0;
                for (int i = 0; i < n; ++i) left |= (live[i] &= ~brk[i]);
                return left != 0;
            };
            if (in.code == Code::Loop) {
                // the body completes at most imm times; the entry after that must break (sema's bound)
                for (int32_t trip = 0; trip <= in.imm; ++trip)
                    if (!pass(pc + 1, in.mid) || !pass(in.mid, in.end)) break;
            } else {
                const float* px = slot(p_.global_slots[static_cast<int>(GlobalId::P)][0]);
                const float* py = slot(p_.global_slots[static_cast<int>(GlobalId::P)][1]);
                const float* pz = slot(p_.global_slots[static_cast<int>(GlobalId::P)][2]);
                float* L[3] = {};
                float* col[3] = {};
                for (int c = 0; c < 3; ++c) {
                    L[c] = p_.light_L[c] == kNoSlot ? nullptr : slot(p_.light_L[c]);
                    col[c] = p_.light_color[c] == kNoSlot ? nullptr : slot(p_.light_color[c]);
                }
                float* dist = p_.light_distance == kNoSlot ? nullptr : slot(p_.light_distance);
                for (const LightDesc& l : lights_) {
                    sample_light_batch(l, n, px, py, pz, L, col, dist);
                    if (!pass(pc + 1, in.end)) break;
                }
            }
            pc = in.end;
            break;
        }
        case Code::Break:
            for (int i = 0; i < n; ++i) loop->brk[i] |= mask[i];
            return;
        case Code::Continue:
            for (int i = 0; i < n; ++i) loop->cont[i] |= mask[i];
            return;
        case Code::Ret: return;
        }
    }
}

namespace {

// Per-lane geometric ops on N-component vectors, through the shared semantics. Absent operands
// read zeros and absent outputs go to a scratch lane array, so the loop has no branches and
// vectorizes.
alignas(64) const float kZeroLanes[kLanes] = {};
alignas(64) thread_local float tDiscard[kLanes];

template <int N, class F>
void lanes_vec(int count, const std::array<const float*, 4>& a, const std::array<const float*, 4>& b,
               const std::array<const float*, 4>& c, const std::array<float*, 4>& o, F f) {
    const float *A[4], *B[4], *C[4];
    float* O[4];
    for (int k = 0; k < 4; ++k) {
        A[k] = a[k] ? a[k] : kZeroLanes;
        B[k] = b[k] ? b[k] : kZeroLanes;
        C[k] = c[k] ? c[k] : kZeroLanes;
        O[k] = o[k] ? o[k] : tDiscard;
    }
    const int n = count; // a local copy: the stores below cannot alias it
    for (int i = 0; i < n; ++i) {
        float x[4] = {}, y[4] = {}, z[4] = {}, r[4] = {};
        for (int k = 0; k < N; ++k) x[k] = A[k][i], y[k] = B[k][i], z[k] = C[k][i];
        f(x, y, z, r);
        for (int k = 0; k < 4; ++k) O[k][i] = r[k];
    }
}

} // namespace

void Frame::compute(const SlotOp& in) {
    const int n = n_;
    const int w = width(in.type);
    const int aw = width(in.arg_type);
    auto S = [&](SlotId s) -> float* { return s == kNoSlot ? nullptr : slot(s); };
    auto src = [&](int k, int c) -> const float* { return S(in.src[k][c]); };
    auto dst = [&](int c) -> float* { return S(in.dst[c]); };

    // componentwise float ops: one loop per component
    // Each kernel copies n into a local: with -fno-strict-aliasing a store through o[] could otherwise
    // alias the captured count, which would keep the loop from vectorizing.
    auto cw1 = [&](auto f) {
        const int n = n_;
        for (int c = 0; c < w; ++c) {
            float* o = dst(c);
            const float* a = src(0, c);
            for (int i = 0; i < n; ++i) o[i] = f(a[i]);
        }
    };
    auto cw2 = [&](auto f) {
        const int n = n_;
        for (int c = 0; c < w; ++c) {
            float* o = dst(c);
            const float *a = src(0, c), *b = src(1, c);
            for (int i = 0; i < n; ++i) o[i] = f(a[i], b[i]);
        }
    };
    auto cw3 = [&](auto f) {
        const int n = n_;
        for (int c = 0; c < w; ++c) {
            float* o = dst(c);
            const float *a = src(0, c), *b = src(1, c), *d = src(2, c);
            for (int i = 0; i < n; ++i) o[i] = f(a[i], b[i], d[i]);
        }
    };
    auto int2 = [&](auto f) {
        const int n = n_;
        int32_t* o = as_i(dst(0));
        const int32_t *a = as_i(src(0, 0)), *b = as_i(src(1, 0));
        for (int i = 0; i < n; ++i) o[i] = f(a[i], b[i]);
    };
    auto mask_out = [&](auto f) { // f(i) -> bool
        const int n = n_;
        uint32_t* o = as_u(dst(0));
        for (int i = 0; i < n; ++i) o[i] = f(i) ? kTrue : 0u;
    };
    auto vec = [&](auto f) {
        std::array<const float*, 4> a{}, b{}, c{};
        std::array<float*, 4> o{};
        for (int k = 0; k < 4; ++k) {
            a[k] = src(0, k);
            if (in.nargs > 1) b[k] = src(1, k);
            if (in.nargs > 2) c[k] = src(2, k);
            o[k] = dst(k);
        }
        switch (aw) {
        case 1:
            lanes_vec<1>(n, a, b, c, o, [&](float* x, float* y, float* z, float* r) { f(x, y, z, r, 1); });
            break;
        case 2:
            lanes_vec<2>(n, a, b, c, o, [&](float* x, float* y, float* z, float* r) { f(x, y, z, r, 2); });
            break;
        case 3:
            lanes_vec<3>(n, a, b, c, o, [&](float* x, float* y, float* z, float* r) { f(x, y, z, r, 3); });
            break;
        default:
            lanes_vec<4>(n, a, b, c, o, [&](float* x, float* y, float* z, float* r) { f(x, y, z, r, 4); });
            break;
        }
    };
    const bool is_int = in.type == Type::Int;

    switch (in.op) {
    case Op::Neg:
        if (is_int) {
            int32_t* o = as_i(dst(0));
            const int32_t* a = as_i(src(0, 0));
            for (int i = 0; i < n; ++i) o[i] = sem::ineg(a[i]);
        } else
            cw1([](float a) { return -a; });
        break;
    case Op::Add: is_int ? int2(sem::iadd) : cw2([](float a, float b) { return a + b; }); break;
    case Op::Sub: is_int ? int2(sem::isub) : cw2([](float a, float b) { return a - b; }); break;
    case Op::Mul: is_int ? int2(sem::imul) : cw2([](float a, float b) { return a * b; }); break;
    case Op::Div: is_int ? int2(sem::idiv) : cw2([](float a, float b) { return sem::div(a, b); }); break;
    case Op::Rem: int2(sem::irem); break;
    case Op::Lt:
    case Op::Le:
    case Op::Gt:
    case Op::Ge: {
        Op op = in.op;
        if (in.arg_type == Type::Int) {
            const int32_t *a = as_i(src(0, 0)), *b = as_i(src(1, 0));
            mask_out([&](int i) {
                return op == Op::Lt   ? a[i] < b[i]
                       : op == Op::Le ? a[i] <= b[i]
                       : op == Op::Gt ? a[i] > b[i]
                                      : a[i] >= b[i];
            });
        } else {
            const float *a = src(0, 0), *b = src(1, 0);
            switch (op) {
            case Op::Lt: mask_out([&](int i) { return a[i] < b[i]; }); break;
            case Op::Le: mask_out([&](int i) { return a[i] <= b[i]; }); break;
            case Op::Gt: mask_out([&](int i) { return a[i] > b[i]; }); break;
            default: mask_out([&](int i) { return a[i] >= b[i]; }); break;
            }
        }
        break;
    }
    case Op::Eq:
    case Op::Ne: {
        uint32_t* o = as_u(dst(0));
        const bool ne = in.op == Op::Ne;
        for (int i = 0; i < n; ++i) o[i] = kTrue;
        for (int c = 0; c < aw; ++c) {
            if (is_float_based(in.arg_type)) {
                const float *a = src(0, c), *b = src(1, c);
                for (int i = 0; i < n; ++i) o[i] &= a[i] == b[i] ? kTrue : 0u;
            } else {
                const uint32_t *a = as_u(src(0, c)), *b = as_u(src(1, c));
                for (int i = 0; i < n; ++i) o[i] &= a[i] == b[i] ? kTrue : 0u;
            }
        }
        if (ne)
            for (int i = 0; i < n; ++i) o[i] = ~o[i];
        break;
    }
    case Op::And:
    case Op::Or:
    case Op::Xor: {
        uint32_t* o = as_u(dst(0));
        const uint32_t *a = as_u(src(0, 0)), *b = as_u(src(1, 0));
        if (in.op == Op::And)
            for (int i = 0; i < n; ++i) o[i] = a[i] & b[i];
        else if (in.op == Op::Or)
            for (int i = 0; i < n; ++i) o[i] = a[i] | b[i];
        else
            for (int i = 0; i < n; ++i) o[i] = a[i] ^ b[i];
        break;
    }
    case Op::Not: {
        uint32_t* o = as_u(dst(0));
        const uint32_t* a = as_u(src(0, 0));
        for (int i = 0; i < n; ++i) o[i] = ~a[i];
        break;
    }
    case Op::Select: {
        const uint32_t* m = as_u(src(0, 0));
        for (int c = 0; c < w; ++c) {
            uint32_t* o = as_u(dst(c));
            const uint32_t *a = as_u(src(1, c)), *b = as_u(src(2, c));
            for (int i = 0; i < n; ++i) o[i] = (a[i] & m[i]) | (b[i] & ~m[i]);
        }
        break;
    }
    case Op::Convert: {
        float* o = dst(0);
        const float* a = src(0, 0);
        Type from = in.arg_type, to = in.type;
        if (from == to)
            std::memcpy(o, a, sizeof(float) * n);
        else if (to == Type::Float && from == Type::Int)
            for (int i = 0; i < n; ++i) o[i] = static_cast<float>(as_i(a)[i]);
        else if (to == Type::Float)
            for (int i = 0; i < n; ++i) as_u(o)[i] = as_u(a)[i] & std::bit_cast<uint32_t>(1.0f);
        else if (to == Type::Int && from == Type::Float)
            for (int i = 0; i < n; ++i) as_i(o)[i] = sem::to_int(a[i]);
        else if (to == Type::Int)
            for (int i = 0; i < n; ++i) as_i(o)[i] = static_cast<int32_t>(as_u(a)[i] & 1u);
        else if (from == Type::Float)
            for (int i = 0; i < n; ++i) as_u(o)[i] = a[i] != 0.0f ? kTrue : 0u;
        else
            for (int i = 0; i < n; ++i) as_u(o)[i] = as_i(a)[i] != 0 ? kTrue : 0u;
        break;
    }
    case Op::ExtractDyn: {
        float* o = dst(0);
        const int32_t* idx = as_i(src(1, 0));
        for (int i = 0; i < n; ++i) {
            int k = std::clamp<int32_t>(idx[i], 0, aw - 1);
            o[i] = src(0, k)[i];
        }
        break;
    }
    case Op::InsertDyn: {
        const int32_t* idx = as_i(src(1, 0));
        const float* x = src(2, 0);
        for (int c = 0; c < w; ++c) {
            float* o = dst(c);
            const float* a = src(0, c);
            for (int i = 0; i < n; ++i) o[i] = std::clamp<int32_t>(idx[i], 0, w - 1) == c ? x[i] : a[i];
        }
        break;
    }
    case Op::Abs: cw1(sem::abs<float>); break;
    case Op::Sign: cw1(sem::sign<float>); break;
    case Op::Floor: cw1(sem::floor<float>); break;
    case Op::Ceil: cw1(sem::ceil<float>); break;
    case Op::Fract: cw1(sem::fract<float>); break;
    case Op::Sqrt: cw1(sem::sqrt<float>); break;
    case Op::InverseSqrt: cw1(sem::inversesqrt<float>); break;
    case Op::Exp: cw1(sem::exp<float>); break;
    case Op::Exp2: cw1(sem::exp2<float>); break;
    case Op::Log: cw1(sem::log<float>); break;
    case Op::Log2: cw1(sem::log2<float>); break;
    case Op::Sin: cw1(sem::sin<float>); break;
    case Op::Cos: cw1(sem::cos<float>); break;
    case Op::Tan: cw1(sem::tan<float>); break;
    case Op::Asin: cw1(sem::asin<float>); break;
    case Op::Acos: cw1(sem::acos<float>); break;
    case Op::Atan: cw1(sem::atan<float>); break;
    case Op::Radians: cw1(sem::radians<float>); break;
    case Op::Degrees: cw1(sem::degrees<float>); break;
    case Op::Atan2: cw2(sem::atan2<float>); break;
    case Op::Pow: cw2(sem::pow<float>); break;
    case Op::Mod: cw2(sem::mod<float>); break;
    case Op::Min: cw2(sem::min<float>); break;
    case Op::Max: cw2(sem::max<float>); break;
    case Op::Step: cw2(sem::step<float>); break;
    case Op::Clamp: cw3(sem::clamp<float>); break;
    case Op::Mix: cw3(sem::mix<float>); break;
    case Op::Smoothstep: cw3(sem::smoothstep<float>); break;
    case Op::Dot: vec([](float* x, float* y, float*, float* r, int k) { r[0] = sem::dot(x, y, k); }); break;
    case Op::Length: vec([](float* x, float*, float*, float* r, int k) { r[0] = sem::length(x, k); }); break;
    case Op::Distance:
        vec([](float* x, float* y, float*, float* r, int k) { r[0] = sem::distance(x, y, k); });
        break;
    case Op::Normalize:
        vec([](float* x, float*, float*, float* r, int k) { sem::normalize(x, r, k); });
        break;
    case Op::Cross: vec([](float* x, float* y, float*, float* r, int) { sem::cross(x, y, r); }); break;
    case Op::Reflect:
        vec([](float* x, float* y, float*, float* r, int k) { sem::reflect(x, y, r, k); });
        break;
    case Op::Refract:
        vec([](float* x, float* y, float* z, float* r, int k) { sem::refract(x, y, z[0], r, k); });
        break;
    case Op::Faceforward:
        vec([](float* x, float* y, float* z, float* r, int k) { sem::faceforward(x, y, z, r, k); });
        break;
    default: break; // renames (swizzle, splat, ...) and control ops never reach compute()
    }
}

} // namespace lobe::interp
