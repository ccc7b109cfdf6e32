#include "tests/difftest/reducer.h"

#include <optional>

namespace lobe::difftest {
namespace {

std::string simple_literal(Ty t, bool one) {
    const char* s = one ? "1.0" : "0.0";
    switch (t) {
    case Ty::Bool: return one ? "true" : "false";
    case Ty::Int: return one ? "1" : "0";
    case Ty::Float: return s;
    default: return std::string(ty_name(t)) + "(" + s + ")";
    }
}

// Edit `e` (0, 1, 2, ...) of node `i`; nullopt when node i has no edit e.
std::optional<Node> edit(const Node& root, int i, int e) {
    Node copy = root;
    std::vector<Node*> nodes;
    preorder(copy, nodes);
    Node& n = *nodes[size_t(i)];
    if (n.kind == Node::Block) { // delete the e-th removable statement, counted from the end
        int seen = 0;
        for (int k = int(n.kids.size()) - 1; k >= 0; --k)
            if (n.kids[size_t(k)].removable && seen++ == e) {
                n.kids.erase(n.kids.begin() + k);
                return copy;
            }
        return std::nullopt;
    }
    if (n.kind == Node::Stmt) { // if/for/light loop -> one of its blocks
        if (!n.removable || !(n.fmt.starts_with("if") || n.fmt.starts_with("for"))) return std::nullopt;
        int seen = 0;
        for (const Node& k : n.kids)
            if (k.kind == Node::Block && seen++ == e) {
                Node b = k;
                b.removable = true;
                n = b;
                return copy;
            }
        return std::nullopt;
    }
    // an expression: its operands of the same type, then the literals 0 and 1
    int seen = 0;
    for (const Node& k : n.kids)
        if (k.kind == Node::Expr && k.type == n.type && seen++ == e) {
            n = Node(k);
            return copy;
        }
    const int lit = e - seen;
    if (lit > 1) return std::nullopt;
    const std::string text = simple_literal(n.type, lit == 1);
    if (n.leaf() && (n.fmt == simple_literal(n.type, false) || n.fmt == simple_literal(n.type, true)))
        return std::nullopt;
    n = expr(n.type, text);
    return copy;
}

} // namespace

Node reduce(Node root, const std::function<bool(const std::string&)>& still_fails, int max_tries,
            ReduceStats* stats) {
    ReduceStats s;
    s.nodes_before = count_nodes(root);
    for (bool progress = true; progress && s.tries < max_tries;) {
        progress = false;
        for (int i = 0; i < count_nodes(root) && s.tries < max_tries; ++i)
            for (int e = 0; s.tries < max_tries; ++e) {
                std::optional<Node> next = edit(root, i, e);
                if (!next) break;
                ++s.tries;
                // only smaller programs: fewer nodes, or as many and shorter text (no cycles)
                const int nodes = count_nodes(*next), was = count_nodes(root);
                const std::string text = render(*next);
                if (nodes > was || (nodes == was && text.size() >= render(root).size())) continue;
                if (still_fails(text)) {
                    root = std::move(*next);
                    ++s.kept;
                    progress = true;
                    if (i >= count_nodes(root)) break;
                    e = -1; // the node at i changed: its edits again from the first
                }
            }
    }
    s.nodes_after = count_nodes(root);
    if (stats) *stats = s;
    return root;
}

} // namespace lobe::difftest
