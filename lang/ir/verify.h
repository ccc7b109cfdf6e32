// The IR verifier: structural and type invariants. Run after every pass (tests and the CLI);
// a failure is a compiler bug, reported as an internal error.
#pragma once
#include <string>
#include <vector>

#include "lang/ir/ir.h"

namespace lobe {

std::vector<std::string> verify_module(const Module& m);

} // namespace lobe
