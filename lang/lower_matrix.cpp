#include "lang/lower_matrix.h"

#include <cassert>

namespace lobe {

ValueId MatrixEmitter::comp(ValueId v, int k) {
    return emit_(Op::Swizzle, Type::Float, {v}, make_swizzle(&k, 1));
}
ValueId MatrixEmitter::splat(ValueId s, Type t) {
    return emit_(Op::Splat, t, {s}, 0);
}

MatrixEmitter::Elems MatrixEmitter::elements(const MatValue& m) {
    int n = mat_dim(m.type);
    Elems e(n);
    for (int c = 0; c < n; ++c)
        for (int r = 0; r < n; ++r) e[c].push_back(comp(m.v[c], r));
    return e;
}
MatValue MatrixEmitter::from_elements(const Elems& e) {
    int n = static_cast<int>(e.size());
    MatValue m{mat_type(n), {}};
    for (const auto& col : e) m.v.push_back(emit_(Op::Construct, vec_type(n), col, 0));
    return m;
}

MatValue MatrixEmitter::zero(Type t) {
    MatValue m{t, {}};
    for (int c = 0; c < mat_dim(t); ++c) m.v.push_back(konst_(Constant::zero(vec_type(mat_dim(t)))));
    return m;
}

MatValue MatrixEmitter::construct(Type t, const std::vector<MatValue>& parts) {
    const int n = mat_dim(t);
    const Type col_t = vec_type(n);
    if (parts.size() == 1 && parts[0].type == Type::Float) { // mat3(s): s on the diagonal
        Elems e(n, std::vector<ValueId>(n, 0));
        ValueId zero = f(0);
        for (int c = 0; c < n; ++c)
            for (int r = 0; r < n; ++r) e[c][r] = r == c ? parts[0].v[0] : zero;
        return from_elements(e);
    }
    if (parts.size() == 1 && is_matrix(parts[0].type)) { // mat3(mat4), mat4(mat2): identity where missing
        const int m = mat_dim(parts[0].type);
        if (m == n) return parts[0];
        Elems src = elements(parts[0]);
        Elems e(n, std::vector<ValueId>(n, 0));
        ValueId zero = f(0), one = f(1);
        for (int c = 0; c < n; ++c)
            for (int r = 0; r < n; ++r) e[c][r] = c < m && r < m ? src[c][r] : r == c ? one : zero;
        return from_elements(e);
    }
    // components in column-major order; a vector that is exactly a column stays whole (mat3(T, B, N))
    MatValue out{t, {}};
    std::vector<ValueId> pending; // scalars of the column being filled
    for (const auto& p : parts) {
        if (pending.empty() && p.type == col_t) {
            out.v.push_back(p.v[0]);
            continue;
        }
        int w = is_vector(p.type) ? width(p.type) : 1;
        for (int k = 0; k < w; ++k) {
            pending.push_back(w == 1 ? p.v[0] : comp(p.v[0], k));
            if (static_cast<int>(pending.size()) == n) {
                out.v.push_back(emit_(Op::Construct, col_t, pending, 0));
                pending.clear();
            }
        }
    }
    assert(static_cast<int>(out.v.size()) == n && pending.empty()); // sema counted the components
    return out;
}

MatValue MatrixEmitter::columnwise(Op op, const MatValue& a, const MatValue& b) {
    const Type mt = is_matrix(a.type) ? a.type : b.type;
    const int n = mat_dim(mt);
    const Type col_t = vec_type(n);
    MatValue out{mt, {}};
    for (int c = 0; c < n; ++c) {
        ValueId x = is_matrix(a.type) ? a.v[c] : splat(a.v[0], col_t);
        ValueId y = is_matrix(b.type) ? b.v[c] : splat(b.v[0], col_t);
        out.v.push_back(emit_(op, col_t, {x, y}, 0));
    }
    return out;
}

// m * v = m[0] v.x + m[1] v.y + ..., summed left to right
ValueId MatrixEmitter::mul_mv(const MatValue& m, ValueId v) {
    const int n = mat_dim(m.type);
    const Type col_t = vec_type(n);
    ValueId sum = 0;
    for (int c = 0; c < n; ++c) {
        ValueId term = emit_(Op::Mul, col_t, {m.v[c], splat(comp(v, c), col_t)}, 0);
        sum = c == 0 ? term : emit_(Op::Add, col_t, {sum, term}, 0);
    }
    return sum;
}

MatValue MatrixEmitter::binary(Op op, const MatValue& a, const MatValue& b) {
    if (op == Op::Eq || op == Op::Ne) { // all columns equal / any column differs
        ValueId r = 0;
        for (size_t c = 0; c < a.v.size(); ++c) {
            ValueId x = emit_(op, Type::Bool, {a.v[c], b.v[c]}, 0);
            r = c == 0 ? x : emit_(op == Op::Eq ? Op::And : Op::Or, Type::Bool, {r, x}, 0);
        }
        return {Type::Bool, {r}};
    }
    if (op == Op::Mul && is_matrix(a.type) && is_matrix(b.type)) {
        MatValue out{a.type, {}};
        for (ValueId col : b.v) out.v.push_back(mul_mv(a, col));
        return out;
    }
    if (op == Op::Mul && is_matrix(a.type) && is_vector(b.type)) return {b.type, {mul_mv(a, b.v[0])}};
    if (op == Op::Mul && is_vector(a.type) && is_matrix(b.type)) { // v * m: (dot(v, m[0]), dot(v, m[1]), ...)
        std::vector<ValueId> dots;
        for (ValueId col : b.v) dots.push_back(emit_(Op::Dot, Type::Float, {a.v[0], col}, 0));
        return {a.type, {emit_(Op::Construct, a.type, dots, 0)}};
    }
    return columnwise(op, a, b);
}

MatValue MatrixEmitter::negate(const MatValue& m) {
    MatValue out{m.type, {}};
    for (ValueId col : m.v) out.v.push_back(emit_(Op::Neg, vec_type(mat_dim(m.type)), {col}, 0));
    return out;
}

MatValue MatrixEmitter::select(ValueId cond, const MatValue& a, const MatValue& b) {
    MatValue out{a.type, {}};
    for (size_t c = 0; c < a.v.size(); ++c)
        out.v.push_back(emit_(Op::Select, vec_type(mat_dim(a.type)), {cond, a.v[c], b.v[c]}, 0));
    return out;
}

ValueId MatrixEmitter::column(const MatValue& m, ValueId index, std::optional<int> constant_index) {
    if (constant_index) return m.v[*constant_index];
    // i <= 0 -> m[0], ..., i >= N-1 -> m[N-1]: the clamp of ExtractDyn
    const Type col_t = vec_type(mat_dim(m.type));
    ValueId r = m.v[0];
    for (size_t c = 1; c < m.v.size(); ++c) {
        ValueId at_least =
            emit_(Op::Ge, Type::Bool, {index, konst_(Constant::i(static_cast<long long>(c)))}, 0);
        r = emit_(Op::Select, col_t, {at_least, m.v[c], r}, 0);
    }
    return r;
}

MatValue MatrixEmitter::with_column(const MatValue& m, ValueId index, std::optional<int> constant_index,
                                    ValueId col) {
    MatValue out = m;
    if (constant_index) {
        out.v[*constant_index] = col;
        return out;
    }
    const int n = mat_dim(m.type);
    for (int c = 0; c < n; ++c) { // the clamped index picks column c
        Op cmp = c == 0 ? Op::Le : c == n - 1 ? Op::Ge : Op::Eq;
        ValueId hit = emit_(cmp, Type::Bool, {index, konst_(Constant::i(c))}, 0);
        out.v[c] = emit_(Op::Select, vec_type(n), {hit, col, m.v[c]}, 0);
    }
    return out;
}

MatValue MatrixEmitter::transpose(const MatValue& m) {
    Elems e = elements(m), t(e.size());
    for (size_t c = 0; c < e.size(); ++c)
        for (size_t r = 0; r < e.size(); ++r) t[c].push_back(e[r][c]);
    return from_elements(t);
}

namespace {
// e without column `col` and row `row`
std::vector<std::vector<ValueId>> minor_of(const std::vector<std::vector<ValueId>>& e, size_t col,
                                           size_t row) {
    std::vector<std::vector<ValueId>> m;
    for (size_t c = 0; c < e.size(); ++c) {
        if (c == col) continue;
        m.emplace_back();
        for (size_t r = 0; r < e.size(); ++r)
            if (r != row) m.back().push_back(e[c][r]);
    }
    return m;
}
} // namespace

// Laplace expansion along the first row: sum over columns c of (-1)^c e[c][0] det(minor(c, 0)),
// accumulated left to right; a 2x2 is e00 e11 - e10 e01.
ValueId MatrixEmitter::det(const Elems& e) {
    if (e.size() == 1) return e[0][0];
    if (e.size() == 2) {
        ValueId a = emit_(Op::Mul, Type::Float, {e[0][0], e[1][1]}, 0);
        ValueId b = emit_(Op::Mul, Type::Float, {e[1][0], e[0][1]}, 0);
        return emit_(Op::Sub, Type::Float, {a, b}, 0);
    }
    ValueId sum = 0;
    for (size_t c = 0; c < e.size(); ++c) {
        ValueId term = emit_(Op::Mul, Type::Float, {e[c][0], det(minor_of(e, c, 0))}, 0);
        if (c == 0)
            sum = term;
        else
            sum = emit_(c % 2 ? Op::Sub : Op::Add, Type::Float, {sum, term}, 0);
    }
    return sum;
}

// inverse(m)[c][r] = (-1)^(r+c) det(minor(r, c)) * (1 / det(m)), the adjugate scaled. 1/det(m) is
// lobe's division, whose non-finite quotient is 0: a singular matrix (det 0, or 1/det overflowing)
// has the zero matrix as its inverse (docs/hard_cases.md).
MatValue MatrixEmitter::inverse(const MatValue& m) {
    Elems e = elements(m), inv(e.size());
    ValueId inv_det = emit_(Op::Div, Type::Float, {f(1), det(e)}, 0);
    for (size_t c = 0; c < e.size(); ++c)
        for (size_t r = 0; r < e.size(); ++r) {
            ValueId cof = det(minor_of(e, r, c));
            if ((r + c) % 2) cof = emit_(Op::Neg, Type::Float, {cof}, 0);
            inv[c].push_back(emit_(Op::Mul, Type::Float, {cof, inv_det}, 0));
        }
    return from_elements(inv);
}

MatValue MatrixEmitter::call(MatBuiltin b, const std::vector<MatValue>& args) {
    switch (b) {
    case MatBuiltin::Transpose: return transpose(args[0]);
    case MatBuiltin::Determinant: return {Type::Float, {det(elements(args[0]))}};
    case MatBuiltin::Inverse: return inverse(args[0]);
    case MatBuiltin::OuterProduct: { // column j is c * r[j]
        const int n = width(args[0].type);
        MatValue out{mat_type(n), {}};
        for (int j = 0; j < n; ++j)
            out.v.push_back(
                emit_(Op::Mul, args[0].type, {args[0].v[0], splat(comp(args[1].v[0], j), args[0].type)}, 0));
        return out;
    }
    case MatBuiltin::MatrixCompMult: return columnwise(Op::Mul, args[0], args[1]);
    }
    return {};
}

} // namespace lobe
