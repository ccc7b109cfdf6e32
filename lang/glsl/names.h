// Name mangling for emitted GLSL. Every name the emitter writes comes from one NameTable per shader, so
// that no two things share a name, and no name is a keyword or reserved word of the target, starts with
// `gl_` or contains `__` (docs/glsl.md, "Names"). User names keep their spelling behind a fixed prefix
// (`l_` for variables, `<material>_` for parameters), which also keeps them apart from built-in functions:
// no GLSL built-in function name contains an underscore.
#pragma once

#include "lang/glsl/target.h"

#include <set>
#include <string>
#include <string_view>

namespace lobe::glsl {

// `name` reduced to [A-Za-z0-9_] (other characters become '_'), runs of '_' collapsed to one, never empty.
std::string sanitize_identifier(std::string_view name);

class NameTable {
  public:
    explicit NameTable(Target target) : target_(target) {}

    // Claims exactly `name` (interface names that are documented as fixed). False if it is taken.
    bool claim(const std::string& name);
    // Returns `base` sanitized, or with the first free suffix 1, 2, ... when that is taken or reserved.
    std::string unique(std::string_view base);
    bool taken(const std::string& name) const { return used_.count(name) != 0; }

  private:
    bool usable(const std::string& name) const;
    Target target_;
    std::set<std::string> used_;
};

} // namespace lobe::glsl
