// Every signature of every builtin of lang/builtins.def, instantiated for G = float, vec2, vec3, vec4: what
// the generator calls (read from the table itself, so a new builtin is generated with no change here).
#pragma once
#include <string>
#include <vector>

#include "lang/testgen/program.h"

namespace lobe::testgen {

// One instantiation of a builtin signature: G replaced by float, vec2, vec3 or vec4.
struct Callable {
    std::string name;
    Ty ret;
    std::vector<Ty> args;
};

const std::vector<Callable>& builtin_table();
// The builtin names lang/builtins.def lists (for the coverage figure).
const std::vector<std::string>& builtin_names();
// Builtins called in a rendered program (by name, "atan" counted once).
std::vector<std::string> builtins_used(const std::string& source);

} // namespace lobe::testgen
