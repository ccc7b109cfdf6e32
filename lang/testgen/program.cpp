#include "lang/testgen/program.h"

namespace lobe::testgen {

const char* ty_name(Ty t) {
    switch (t) {
    case Ty::Void: return "void";
    case Ty::Bool: return "bool";
    case Ty::Int: return "int";
    case Ty::Float: return "float";
    case Ty::Vec2: return "vec2";
    case Ty::Vec3: return "vec3";
    case Ty::Vec4: return "vec4";
    case Ty::BVec2: return "bvec2";
    case Ty::BVec3: return "bvec3";
    case Ty::BVec4: return "bvec4";
    case Ty::IVec2: return "ivec2";
    case Ty::IVec3: return "ivec3";
    case Ty::IVec4: return "ivec4";
    case Ty::Mat2: return "mat2";
    case Ty::Mat3: return "mat3";
    case Ty::Mat4: return "mat4";
    }
    return "?";
}

int ty_width(Ty t) {
    switch (t) {
    case Ty::Float: return 1;
    case Ty::Vec2: return 2;
    case Ty::Vec3: return 3;
    case Ty::Vec4: return 4;
    default: return 0;
    }
}

Ty vec_of(int n) {
    return n == 1 ? Ty::Float : n == 2 ? Ty::Vec2 : n == 3 ? Ty::Vec3 : Ty::Vec4;
}

int ty_comps(Ty t) {
    switch (t) {
    case Ty::Bool:
    case Ty::Int: return 1;
    case Ty::BVec2:
    case Ty::IVec2: return 2;
    case Ty::BVec3:
    case Ty::IVec3: return 3;
    case Ty::BVec4:
    case Ty::IVec4: return 4;
    default: return ty_width(t);
    }
}

Ty ty_scalar(Ty t) {
    switch (t) {
    case Ty::Bool:
    case Ty::BVec2:
    case Ty::BVec3:
    case Ty::BVec4: return Ty::Bool;
    case Ty::Int:
    case Ty::IVec2:
    case Ty::IVec3:
    case Ty::IVec4: return Ty::Int;
    default: return ty_width(t) ? Ty::Float : Ty::Void;
    }
}

Ty ty_vector(Ty scalar, int n) {
    if (n <= 1) return scalar;
    if (scalar == Ty::Bool) return n == 2 ? Ty::BVec2 : n == 3 ? Ty::BVec3 : Ty::BVec4;
    if (scalar == Ty::Int) return n == 2 ? Ty::IVec2 : n == 3 ? Ty::IVec3 : Ty::IVec4;
    return vec_of(n);
}

int ty_mat(Ty t) {
    return t == Ty::Mat2 ? 2 : t == Ty::Mat3 ? 3 : t == Ty::Mat4 ? 4 : 0;
}

Ty mat_of(int n) {
    return n == 2 ? Ty::Mat2 : n == 3 ? Ty::Mat3 : Ty::Mat4;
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
