// The delta reducer over the generator's program tree (so over the source): deletes statements,
// unwraps if/for bodies, replaces an expression by one of its operands of the same type or by a
// literal, keeping each edit while `still_fails(source)` holds (the program still checks and the same
// disagreement persists), until no edit is kept or the budget of tries is spent.
#pragma once
#include <functional>
#include <string>

#include "lang/testgen/program.h"

namespace lobe::difftest {

using namespace lobe::testgen; // Node (lang/testgen/program.h)

struct ReduceStats {
    int tries = 0, kept = 0;
    int nodes_before = 0, nodes_after = 0;
};

Node reduce(Node root, const std::function<bool(const std::string&)>& still_fails, int max_tries = 3000,
            ReduceStats* stats = nullptr);

} // namespace lobe::difftest
