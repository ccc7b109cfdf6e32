// The generator's program tree: what it renders to lobe source, and what the reducer edits. A node is
// an expression (typed), a statement, or a block of statements; `fmt` is its text with $0..$9 standing
// for its children (a block renders its children one per line between braces).
#pragma once
#include <string>
#include <vector>

#include "lang/types.h"

namespace lobe::testgen {

// The generator's types are lobe's own (lang/types.h): one closed list of types.
using Ty = ::lobe::Type;

const char* ty_name(Ty t);
int ty_width(Ty t); // components of a float vector type (float 1); 0 for the others
Ty vec_of(int n);   // 1 -> Float, 2..4 -> VecN
// Any scalar or vector: its components (bool, int, float 1; bvecN, ivecN, vecN N), 0 for void and matrices.
int ty_comps(Ty t);
Ty ty_scalar(Ty t);             // Bool, Int or Float for a scalar or vector type; Void otherwise
Ty ty_vector(Ty scalar, int n); // the scalar for n = 1, else its N-vector (bvecN, ivecN, vecN)
int ty_mat(Ty t);               // N for matN, else 0
Ty mat_of(int n);               // 2..4 -> MatN

struct Node {
    enum Kind { Expr, Stmt, Block } kind = Expr;
    Ty type = Ty::Void;     // an expression's type
    std::string fmt;        // "($0 + $1)", "v3 = $0;", "if ($0) $1 else $2"
    std::vector<Node> kids; // expressions, statements or blocks
    bool removable = false; // a statement the reducer may delete (not the final return)
    bool leaf() const { return kids.empty(); }
};

Node expr(Ty t, std::string fmt, std::vector<Node> kids = {});
Node stmt(std::string fmt, std::vector<Node> kids = {}, bool removable = true);
Node block(std::vector<Node> stmts);

// The lobe source of a tree (indented, one statement per line).
std::string render(const Node& n, int indent = 0);

// Nodes in pre-order; the reducer addresses a node by its index in this order.
void preorder(Node& n, std::vector<Node*>& out);
int count_nodes(const Node& n);

} // namespace lobe::testgen
