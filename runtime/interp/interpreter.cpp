// The batched interpreter's dispatch loop and kernels, written once and instantiated per
// arithmetic policy. Every kernel expands the op table (lang/ir/op_table.h) and calls the scalar
// functions of lang/ir/semantics.h lane by lane, so results are bit-identical to the constant
// folder and the reference evaluator in the same policy; the loops are simple enough for the
// compiler to vectorize. Lane words are 32 bits (float policies) or 64 bits (double); a bool lane
// is a mask (all ones or zero), an int lane holds the int32 value sign-extended.
#include "runtime/interp/interpreter.h"

#include <algorithm>
#include <cstring>
#include <type_traits>
#include <vector>

#include "lang/ir/op_table.h"

namespace lobe::interp {

namespace {

constexpr int kMasksPerLevel = 6;

template <class P> class LaneEngine final : public Engine {
    using T = typename P::T;
    using W = std::conditional_t<sizeof(T) == 8, uint64_t, uint32_t>; // a lane's bits
    using I = std::conditional_t<sizeof(T) == 8, int64_t, int32_t>;   // an int lane
    static constexpr W kTrue = ~W(0);
    static constexpr bool kWiden = !std::is_same_v<T, float>; // inputs/results need conversion

  public:
    explicit LaneEngine(const Bytecode& p) : p_(p) {
        // 64-byte aligned slot storage
        buffer_.assign(static_cast<size_t>(std::max(p.slot_count, 1)) * kLanes + 64 / sizeof(W), 0);
        auto addr = reinterpret_cast<uintptr_t>(buffer_.data());
        storage_ = buffer_.data() + ((64 - addr % 64) % 64) / sizeof(W);
        masks_.assign(static_cast<size_t>(p.mask_depth + 2) * kMasksPerLevel * kLanes, 0);
        for (const auto& c : p.constants) {
            W bits = c.type == Type::Bool  ? (c.value != 0 ? kTrue : W(0))
                     : c.type == Type::Int ? static_cast<W>(static_cast<I>(static_cast<int32_t>(c.value)))
                                           : std::bit_cast<W>(static_cast<T>(c.value));
            W* d = word(c.slot);
            for (int i = 0; i < kLanes; ++i) d[i] = bits;
        }
        if constexpr (kWiden) staging_.resize(static_cast<size_t>(kGlobalCount * 4 + 4) * kLanes);
        for (int g = 0; g < kGlobalCount; ++g)
            for (int c = 0; c < 4; ++c)
                if (SlotId s = p.global_slots[g][c]; s != kNoSlot)
                    globals[g][c] = kWiden ? stage(g * 4 + c) : reinterpret_cast<float*>(slot(s));
        for (int c = 0; c < 4; ++c)
            if (p.result[c] != kNoSlot)
                results[c] =
                    kWiden ? stage(kGlobalCount * 4 + c) : reinterpret_cast<float*>(slot(p.result[c]));
    }

    void run(int count, std::span<const LightDesc> lights) override {
        n_ = std::min(kLanes, (count + 7) & ~7);
        lights_ = lights;
        if constexpr (kWiden) { // float inputs -> working precision
            for (int g = 0; g < kGlobalCount; ++g)
                for (int c = 0; c < 4; ++c)
                    if (SlotId s = p_.global_slots[g][c]; s != kNoSlot) {
                        const float* in = stage(g * 4 + c);
                        T* d = slot(s);
                        for (int i = 0; i < n_; ++i) d[i] = static_cast<T>(in[i]);
                    }
        }
        W* m = mask_at(0);
        for (int i = 0; i < n_; ++i) m[i] = i < count ? kTrue : 0;
        exec(0, static_cast<uint32_t>(p_.code.size()), m, 0, nullptr);
        if constexpr (kWiden) { // results rounded once to float
            for (int c = 0; c < 4; ++c)
                if (p_.result[c] != kNoSlot) {
                    float* out = stage(kGlobalCount * 4 + c);
                    const T* r = slot(p_.result[c]);
                    for (int i = 0; i < n_; ++i) out[i] = static_cast<float>(r[i]);
                }
        }
    }

  private:
    struct LoopState {
        W* brk;  // lanes that left the loop
        W* cont; // lanes that left this iteration
    };

    W* word(SlotId s) { return storage_ + static_cast<size_t>(s) * kLanes; }
    T* slot(SlotId s) { return reinterpret_cast<T*>(word(s)); }
    I* ints(SlotId s) { return reinterpret_cast<I*>(word(s)); }
    W* mask_at(int k) { return masks_.data() + static_cast<size_t>(k) * kLanes; }
    float* stage(int k) { return staging_.data() + static_cast<size_t>(k) * kLanes; }

    // Executes code[begin, end) for the lanes in `mask`.
    void exec(uint32_t begin, uint32_t end, W* mask, int depth, LoopState* loop) {
        const int n = n_;
        for (uint32_t pc = begin; pc < end;) {
            const SlotOp& in = p_.code[pc];
            switch (in.code) {
            case Code::Compute:
                visit_op(in.op, [&](auto s) { kernel<decltype(s)>(in); });
                ++pc;
                break;
            case Code::Copy:
                for (int c = 0; c < width(in.type); ++c)
                    std::memcpy(word(in.dst[c]), word(in.src[0][c]), sizeof(W) * n);
                ++pc;
                break;
            case Code::Store:
                for (int c = 0; c < width(in.type); ++c) {
                    W* d = word(in.dst[c]);
                    const W* s = word(in.src[0][c]);
                    for (int i = 0; i < n; ++i) d[i] = (s[i] & mask[i]) | (d[i] & ~mask[i]);
                }
                ++pc;
                break;
            case Code::If: {
                const W* cond = word(in.src[0][0]);
                W* mt = mask_at((depth + 1) * kMasksPerLevel);
                W* me = mt + kLanes;
                W at = 0, ae = 0;
                for (int i = 0; i < n; ++i) {
                    mt[i] = mask[i] & cond[i];
                    me[i] = mask[i] & ~cond[i];
                    at |= mt[i];
                    ae |= me[i];
                }
                if (at) exec(pc + 1, in.mid, mt, depth + 1, loop);
                if (ae) exec(in.mid, in.end, me, depth + 1, loop);
                if (loop) { // lanes that broke or continued inside skip the rest of this region
                    W left = 0;
                    for (int i = 0; i < n; ++i) left |= (mask[i] &= ~(loop->brk[i] | loop->cont[i]));
                    if (!left) return;
                }
                pc = in.end;
                break;
            }
            case Code::Loop:
            case Code::Lights: {
                W* live = mask_at((depth + 1) * kMasksPerLevel + 2);
                W* brk = live + kLanes;
                W* cont = brk + kLanes;
                W* cur = cont + kLanes;
                std::memcpy(live, mask, sizeof(W) * n);
                std::memset(brk, 0, sizeof(W) * n);
                LoopState ls{brk, cont};
                auto pass = [&](uint32_t b, uint32_t e) { // [b, e) for the live lanes; false: none left
                    std::memcpy(cur, live, sizeof(W) * n);
                    std::memset(cont, 0, sizeof(W) * n);
                    exec(b, e, cur, depth + 1, &ls);
                    W left = 0;
                    for (int i = 0; i < n; ++i) left |= (live[i] &= ~brk[i]);
                    return left != 0;
                };
                if (in.code == Code::Loop) {
                    // the body completes at most imm times; the entry after that must break (sema's bound)
                    for (int32_t trip = 0; trip <= in.imm; ++trip)
                        if (!pass(pc + 1, in.mid) || !pass(in.mid, in.end)) break;
                } else {
                    const auto& pg = p_.global_slots[static_cast<int>(GlobalId::P)];
                    T* L[3] = {};
                    T* col[3] = {};
                    for (int c = 0; c < 3; ++c) {
                        L[c] = p_.light_L[c] == kNoSlot ? nullptr : slot(p_.light_L[c]);
                        col[c] = p_.light_color[c] == kNoSlot ? nullptr : slot(p_.light_color[c]);
                    }
                    T* dist = p_.light_distance == kNoSlot ? nullptr : slot(p_.light_distance);
                    for (const LightDesc& l : lights_) {
                        sample_light_batch<T>(l, n, slot(pg[0]), slot(pg[1]), slot(pg[2]), L, col, dist);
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

    // Geometric ops on N-component vectors, lane by lane, with NA operands and NO result components
    // (1 or N): only those are loaded and stored. Absent components of an operand read zeros, so the
    // loop has no branches and vectorizes.
    template <int N, int NA, int NO, class F>
    void lanes_vec(int count, const std::array<const T*, 4>& a, const std::array<const T*, 4>& b,
                   const std::array<const T*, 4>& c, const std::array<T*, 4>& o, F f) {
        alignas(64) static const T kZero[kLanes] = {};
        alignas(64) static thread_local T discard[kLanes];
        const T *A[4], *B[4], *C[4];
        T* O[4];
        for (int k = 0; k < 4; ++k) {
            A[k] = a[k] ? a[k] : kZero;
            B[k] = b[k] ? b[k] : kZero;
            C[k] = c[k] ? c[k] : kZero;
            O[k] = o[k] ? o[k] : discard;
        }
        // Blocks of kBlock lanes computed into a local array, then copied out: the compiler cannot
        // prove that the result slots do not alias the operands' (they never do: a slot is reused only
        // after its last use), and with up to 12 streams it gave up on versioning and ran the loop scalar.
        constexpr int kBlock = 64;
        alignas(64) T out[NO][kBlock];
        for (int base = 0; base < count; base += kBlock) {
            const int m = std::min(kBlock, count - base);
            for (int i = 0; i < m; ++i) {
                T x[4] = {}, y[4] = {}, z[4] = {}, r[4] = {};
                for (int k = 0; k < N; ++k) {
                    x[k] = A[k][base + i];
                    if constexpr (NA > 1) y[k] = B[k][base + i];
                    if constexpr (NA > 2) z[k] = C[k][base + i];
                }
                f(x, y, z, r);
                for (int k = 0; k < NO; ++k) out[k][i] = r[k];
            }
            for (int k = 0; k < NO; ++k) std::memcpy(O[k] + base, out[k], sizeof(T) * m);
        }
    }

    // One op of the table over the batch. Each loop copies n into a local: with
    // -fno-strict-aliasing a store through an output could otherwise alias the count, which would
    // keep the loop from vectorizing.
    template <class S> void kernel(const SlotOp& in) {
        constexpr Shape shape = S::shape;
        const int w = width(in.type);
        const int aw = width(in.arg_type);
        auto src = [&](int k, int c) -> T* { return in.src[k][c] == kNoSlot ? nullptr : slot(in.src[k][c]); };
        auto dst = [&](int c) -> T* { return in.dst[c] == kNoSlot ? nullptr : slot(in.dst[c]); };
        auto wsrc = [&](int k, int c) { return word(in.src[k][c]); };
        auto mask_out = [&](int c, auto f) { // component c of the result: f(i) -> bool
            const int n = n_;
            W* o = word(in.dst[c]);
            for (int i = 0; i < n; ++i) o[i] = f(i) ? kTrue : W(0);
        };
        // int and ivecN operands, per component: o = fn(a, b, c) through the op's int form
        auto int_lanes = [&](auto fn) {
            for (int c = 0; c < w; ++c) {
                I* o = ints(in.dst[c]);
                const I* a = ints(in.src[0][c]);
                const I* b = in.nargs > 1 ? ints(in.src[1][c]) : a;
                const I* d = in.nargs > 2 ? ints(in.src[2][c]) : a;
                const int n = n_;
                for (int i = 0; i < n; ++i)
                    o[i] = fn(static_cast<int32_t>(a[i]), static_cast<int32_t>(b[i]),
                              static_cast<int32_t>(d[i]));
            }
        };
        const int n = n_;

        if constexpr (shape == Shape::Arith1 || shape == Shape::Arith2 || shape == Shape::Int2) {
            if (is_int_based(in.type)) {
                if constexpr (shape == Shape::Arith1)
                    int_lanes([](int32_t a, int32_t, int32_t) { return S::fi(a); });
                else
                    int_lanes([](int32_t a, int32_t b, int32_t) { return S::fi(a, b); });
                return;
            }
            if constexpr (shape == Shape::Arith1) {
                for (int c = 0; c < w; ++c) {
                    T* o = dst(c);
                    const T* a = src(0, c);
                    for (int i = 0; i < n; ++i) o[i] = S::template f<P>(a[i]);
                }
            } else if constexpr (shape == Shape::Arith2) {
                for (int c = 0; c < w; ++c) {
                    T* o = dst(c);
                    const T *a = src(0, c), *b = src(1, c);
                    for (int i = 0; i < n; ++i) o[i] = S::template f<P>(a[i], b[i]);
                }
            }
        } else if constexpr (kHasIntForm<S> &&
                             (shape == Shape::Cw1 || shape == Shape::Cw2 || shape == Shape::Cw3)) {
            if (is_int_based(in.type)) {
                if constexpr (shape == Shape::Cw1)
                    int_lanes([](int32_t a, int32_t, int32_t) { return S::fi(a); });
                else if constexpr (shape == Shape::Cw2)
                    int_lanes([](int32_t a, int32_t b, int32_t) { return S::fi(a, b); });
                else
                    int_lanes([](int32_t a, int32_t b, int32_t d) { return S::fi(a, b, d); });
                return;
            }
            for (int c = 0; c < w; ++c) {
                T* o = dst(c);
                const T *a = src(0, c), *b = in.nargs > 1 ? src(1, c) : a, *d = in.nargs > 2 ? src(2, c) : a;
                for (int i = 0; i < n; ++i) {
                    if constexpr (shape == Shape::Cw1)
                        o[i] = S::template f<P>(a[i]);
                    else if constexpr (shape == Shape::Cw2)
                        o[i] = S::template f<P>(a[i], b[i]);
                    else
                        o[i] = S::template f<P>(a[i], b[i], d[i]);
                }
            }
        } else if constexpr (shape == Shape::Cw1) {
            for (int c = 0; c < w; ++c) {
                T* o = dst(c);
                const T* a = src(0, c);
                for (int i = 0; i < n; ++i) o[i] = S::template f<P>(a[i]);
            }
        } else if constexpr (shape == Shape::Cw2) {
            for (int c = 0; c < w; ++c) {
                T* o = dst(c);
                const T *a = src(0, c), *b = src(1, c);
                for (int i = 0; i < n; ++i) o[i] = S::template f<P>(a[i], b[i]);
            }
        } else if constexpr (shape == Shape::Cw3) {
            for (int c = 0; c < w; ++c) {
                T* o = dst(c);
                const T *a = src(0, c), *b = src(1, c), *d = src(2, c);
                for (int i = 0; i < n; ++i) o[i] = S::template f<P>(a[i], b[i], d[i]);
            }
        } else if constexpr (shape == Shape::Lib1 && std::is_same_v<typename P::Lib, sem::Libm>) {
            // scalar libm: pre, call and post fused in one loop (what the batch form computes)
            for (int c = 0; c < w; ++c) {
                T* o = dst(c);
                const T* a = src(0, c);
                for (int i = 0; i < n; ++i) o[i] = sem::Libm::call<S::fn>(S::pre(a[i]));
            }
        } else if constexpr (shape == Shape::Lib2 && std::is_same_v<typename P::Lib, sem::Libm>) {
            for (int c = 0; c < w; ++c) {
                T* o = dst(c);
                const T *a = src(0, c), *b = src(1, c);
                for (int i = 0; i < n; ++i) o[i] = S::post(a[i], b[i], sem::Libm::call<S::fn>(a[i], b[i]));
            }
        } else if constexpr (shape == Shape::Lib1) { // pre, the library's batch call, in place
            for (int c = 0; c < w; ++c) {
                T* o = dst(c); // never an operand's slot (slots are reused only after their last use)
                const T* a = src(0, c);
                for (int i = 0; i < n; ++i) o[i] = S::pre(a[i]);
                P::Lib::template call_n<S::fn>(o, static_cast<const T*>(nullptr), o, n);
            }
        } else if constexpr (shape == Shape::Lib2) { // the library's batch call, then post
            for (int c = 0; c < w; ++c) {
                T* o = dst(c);
                const T *a = src(0, c), *b = src(1, c);
                P::Lib::template call_n<S::fn>(a, b, o, n);
                for (int i = 0; i < n; ++i) o[i] = S::post(a[i], b[i], o[i]);
            }
        } else if constexpr (shape == Shape::Ldexp) {
            for (int c = 0; c < w; ++c) {
                T* o = dst(c);
                const T* a = src(0, c);
                const I* e = ints(in.src[1][c]);
                for (int i = 0; i < n; ++i) o[i] = S::template f<P>(a[i], static_cast<int32_t>(e[i]));
            }
        } else if constexpr (shape == Shape::Pred) {
            for (int c = 0; c < aw; ++c) {
                const T* a = src(0, c);
                mask_out(c, [&](int i) { return S::f(a[i]); });
            }
        } else if constexpr (shape == Shape::Cmp) {
            for (int c = 0; c < aw; ++c) {
                if (!is_float_based(in.arg_type)) { // int, and bool (masks) for equal / notEqual
                    const I *a = ints(in.src[0][c]), *b = ints(in.src[1][c]);
                    mask_out(c, [&](int i) { return S::f(a[i], b[i]); });
                } else {
                    const T *a = src(0, c), *b = src(1, c);
                    mask_out(c, [&](int i) { return S::f(a[i], b[i]); });
                }
            }
        } else if constexpr (shape == Shape::Reduce) {
            W* o = word(in.dst[0]);
            for (int i = 0; i < n; ++i) {
                bool x[4] = {};
                for (int c = 0; c < aw; ++c) x[c] = word(in.src[0][c])[i] != 0;
                o[i] = S::f(x, aw) ? kTrue : W(0);
            }
        } else if constexpr (shape == Shape::Equal) { // sem::all_equal, one component at a time
            W* o = word(in.dst[0]);
            for (int i = 0; i < n; ++i) o[i] = kTrue;
            for (int c = 0; c < aw; ++c) {
                if (is_float_based(in.arg_type)) {
                    const T *a = src(0, c), *b = src(1, c);
                    for (int i = 0; i < n; ++i) o[i] &= a[i] == b[i] ? kTrue : W(0);
                } else {
                    const W *a = wsrc(0, c), *b = wsrc(1, c);
                    for (int i = 0; i < n; ++i) o[i] &= a[i] == b[i] ? kTrue : W(0);
                }
            }
            if constexpr (S::negate)
                for (int i = 0; i < n; ++i) o[i] = ~o[i];
        } else if constexpr (shape == Shape::Logic2) {
            for (int c = 0; c < w; ++c) {
                W* o = word(in.dst[c]);
                const W *a = wsrc(0, c), *b = wsrc(1, c);
                for (int i = 0; i < n; ++i) o[i] = S::f(a[i], b[i]);
            }
        } else if constexpr (shape == Shape::Logic1) {
            for (int c = 0; c < w; ++c) {
                W* o = word(in.dst[c]);
                const W* a = wsrc(0, c);
                for (int i = 0; i < n; ++i) o[i] = S::f(a[i]);
            }
        } else if constexpr (shape == Shape::Select) {
            const bool per_comp = width(in.arg_type) > 1; // a bvecN selector
            for (int c = 0; c < w; ++c) {
                const W* m = wsrc(0, per_comp ? c : 0);
                W* o = word(in.dst[c]);
                const W *a = wsrc(1, c), *b = wsrc(2, c);
                for (int i = 0; i < n; ++i) o[i] = (a[i] & m[i]) | (b[i] & ~m[i]);
            }
        } else if constexpr (shape == Shape::Convert) {
            for (int c = 0; c < w; ++c) convert(in, c);
        } else if constexpr (shape == Shape::ExtractDyn) { // lane words: any component type
            W* o = word(in.dst[0]);
            const I* idx = ints(in.src[1][0]);
            for (int i = 0; i < n; ++i) o[i] = wsrc(0, sem::clamp_index(static_cast<int32_t>(idx[i]), aw))[i];
        } else if constexpr (shape == Shape::InsertDyn) {
            const I* idx = ints(in.src[1][0]);
            const W* x = wsrc(2, 0);
            for (int c = 0; c < w; ++c) {
                W* o = word(in.dst[c]);
                const W* a = wsrc(0, c);
                for (int i = 0; i < n; ++i)
                    o[i] = sem::clamp_index(static_cast<int32_t>(idx[i]), w) == c ? x[i] : a[i];
            }
        } else if constexpr (shape == Shape::Vec) {
            std::array<const T*, 4> a{}, b{}, c{};
            std::array<T*, 4> o{};
            for (int k = 0; k < 4; ++k) {
                a[k] = src(0, k);
                if (in.nargs > 1) b[k] = src(1, k);
                if (in.nargs > 2) c[k] = src(2, k);
                o[k] = dst(k);
            }
            auto run_n = [&](auto width_tag) {
                constexpr int N = decltype(width_tag)::value;
                auto f = [](T* x, T* y, T* z, T* r) { S::template f<P>(x, y, z, r, N); };
                auto run_na = [&](auto na_tag) { // the result: a scalar (dot, length) or an N-vector
                    constexpr int NA = decltype(na_tag)::value;
                    if (w == 1)
                        lanes_vec<N, NA, 1>(n, a, b, c, o, f);
                    else
                        lanes_vec<N, NA, N>(n, a, b, c, o, f);
                };
                switch (in.nargs) {
                case 1: run_na(std::integral_constant<int, 1>{}); break;
                case 2: run_na(std::integral_constant<int, 2>{}); break;
                default: run_na(std::integral_constant<int, 3>{}); break;
                }
            };
            switch (aw) {
            case 1: run_n(std::integral_constant<int, 1>{}); break;
            case 2: run_n(std::integral_constant<int, 2>{}); break;
            case 3: run_n(std::integral_constant<int, 3>{}); break;
            default: run_n(std::integral_constant<int, 4>{}); break;
            }
        }
        // Shuffle ops are slot renames and NotPure ops control instructions: never computed here.
    }

    // Component c between bool (mask), int and float lanes, through sem's conversion rules.
    void convert(const SlotOp& in, int c) {
        const int n = n_;
        const Type from = scalar_of(in.arg_type), to = scalar_of(in.type);
        W* ow = word(in.dst[c]);
        const W* aw = word(in.src[0][c]);
        T* of = slot(in.dst[c]);
        const T* af = slot(in.src[0][c]);
        I* oi = ints(in.dst[c]);
        const I* ai = ints(in.src[0][c]);
        if (from == to)
            std::memcpy(ow, aw, sizeof(W) * n);
        else if (to == Type::Float && from == Type::Int)
            for (int i = 0; i < n; ++i) of[i] = sem::int_to_float<T>(static_cast<int32_t>(ai[i]));
        else if (to == Type::Float)
            for (int i = 0; i < n; ++i) of[i] = sem::bool_to_float<T>(aw[i] != 0);
        else if (to == Type::Int && from == Type::Float)
            for (int i = 0; i < n; ++i) oi[i] = sem::to_int(af[i]);
        else if (to == Type::Int)
            for (int i = 0; i < n; ++i) oi[i] = sem::bool_to_int(aw[i] != 0);
        else if (from == Type::Float)
            for (int i = 0; i < n; ++i) ow[i] = sem::to_bool(af[i]) ? kTrue : W(0);
        else
            for (int i = 0; i < n; ++i) ow[i] = sem::int_to_bool(static_cast<int32_t>(ai[i])) ? kTrue : W(0);
    }

    const Bytecode& p_;
    std::vector<W> buffer_;
    W* storage_ = nullptr;
    std::vector<W> masks_;
    std::vector<float> staging_; // double policy: float input and result lanes
    int n_ = 0;                  // lanes computed: count rounded up to a multiple of 8
    std::span<const LightDesc> lights_;
};

} // namespace

Frame::Frame(const Bytecode& p, MathPolicy m) : policy_(m) {
    with_policy(m, [&](auto policy) { e_ = std::make_unique<LaneEngine<decltype(policy)>>(p); });
}

} // namespace lobe::interp
