// Control-flow facts about statements, shared by sema (missing return, unreachable code) and
// lowering (return elimination).
#pragma once
#include "lang/ast.h"

namespace lobe {

// Every path through `s` ends in a return.
inline bool always_returns(const Stmt& s) {
    switch (s.kind) {
    case StmtKind::Return: return true;
    case StmtKind::Block:
        for (const auto& b : s.body)
            if (always_returns(*b)) return true;
        return false;
    case StmtKind::If: return s.else_s && always_returns(*s.then_s) && always_returns(*s.else_s);
    default: return false;
    }
}

// Some path through `s` returns.
inline bool contains_return(const Stmt& s) {
    switch (s.kind) {
    case StmtKind::Return: return true;
    case StmtKind::Block:
        for (const auto& b : s.body)
            if (contains_return(*b)) return true;
        return false;
    case StmtKind::If: return contains_return(*s.then_s) || (s.else_s && contains_return(*s.else_s));
    case StmtKind::For:
    case StmtKind::ForLights:
    case StmtKind::While: return contains_return(*s.loop_body);
    default: return false;
    }
}

// Some return in `s` sits inside a loop nested in `s` (its `break` leaves only that loop).
inline bool returns_from_inner_loop(const Stmt& s) {
    switch (s.kind) {
    case StmtKind::Block:
        for (const auto& b : s.body)
            if (returns_from_inner_loop(*b)) return true;
        return false;
    case StmtKind::If:
        return returns_from_inner_loop(*s.then_s) || (s.else_s && returns_from_inner_loop(*s.else_s));
    case StmtKind::For:
    case StmtKind::ForLights:
    case StmtKind::While: return contains_return(*s.loop_body);
    default: return false;
    }
}

} // namespace lobe
