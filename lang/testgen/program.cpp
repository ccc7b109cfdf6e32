#include "lang/testgen/program.h"

namespace lobe::testgen {

// Over lang/types.h, with the generator's conventions: ty_width counts float components only, and
// ty_scalar is Void (not Error) for a type without components.
const char* ty_name(Ty t) {
    return type_name(t).data(); // string literals: NUL-terminated
}

int ty_width(Ty t) {
    return is_float_based(t) ? width(t) : 0;
}

Ty vec_of(int n) {
    return vec_type(n == 1 || n == 2 || n == 3 ? n : 4);
}

int ty_comps(Ty t) {
    return width(t);
}

Ty ty_scalar(Ty t) {
    const Ty s = scalar_of(t);
    return s == Ty::Error ? Ty::Void : s;
}

Ty ty_vector(Ty scalar, int n) {
    if (n <= 1) return scalar;
    return vector_of(scalar == Ty::Bool || scalar == Ty::Int ? scalar : Ty::Float, n > 4 ? 4 : n);
}

int ty_mat(Ty t) {
    return mat_dim(t);
}

Ty mat_of(int n) {
    return mat_type(n == 2 || n == 3 ? n : 4);
}

Node expr(Ty t, std::string fmt, std::vector<Node> kids) {
    Node n;
    n.kind = Node::Expr;
    n.type = t;
    n.fmt = std::move(fmt);
    n.kids = std::move(kids);
    return n;
}

Node stmt(std::string fmt, std::vector<Node> kids, bool removable) {
    Node n;
    n.kind = Node::Stmt;
    n.fmt = std::move(fmt);
    n.kids = std::move(kids);
    n.removable = removable;
    return n;
}

Node block(std::vector<Node> stmts) {
    Node n;
    n.kind = Node::Block;
    n.kids = std::move(stmts);
    return n;
}

std::string render(const Node& n, int indent) {
    if (n.kind == Node::Block) {
        std::string s = "{\n";
        for (const Node& k : n.kids) s += std::string(indent + 4, ' ') + render(k, indent + 4) + "\n";
        return s + std::string(indent, ' ') + "}";
    }
    std::string s;
    for (size_t i = 0; i < n.fmt.size(); ++i) {
        const char c = n.fmt[i];
        if (c == '$' && i + 1 < n.fmt.size() && n.fmt[i + 1] >= '0' && n.fmt[i + 1] <= '9') {
            const size_t k = size_t(n.fmt[++i] - '0');
            if (k < n.kids.size()) s += render(n.kids[k], indent);
        } else {
            s += c;
        }
    }
    return s;
}

void preorder(Node& n, std::vector<Node*>& out) {
    out.push_back(&n);
    for (Node& k : n.kids) preorder(k, out);
}

int count_nodes(const Node& n) {
    int c = 1;
    for (const Node& k : n.kids) c += count_nodes(k);
    return c;
}

} // namespace lobe::testgen
