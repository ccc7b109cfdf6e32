// The stable text form of the IR: one instruction per line, values renumbered in order of
// definition (so the text does not depend on how passes allocated ids). See docs/ir.md.
#pragma once
#include <string>

#include "lang/ir/ir.h"

namespace lobe {

std::string print_module(const Module& m);
std::string print_function(const Module& m, const Function& f);

} // namespace lobe
