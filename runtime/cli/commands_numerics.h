// `lobe check --numerics [--scene FILE]`: the numerics analysis of every material of a checked file
// (lang/analysis/numerics_report.h, docs/numerics.md), kept apart from the other check options.
#pragma once
#include <string>

#include "lang/driver.h"
#include "runtime/cli/commands.h"

namespace lobe {

// Prints one line per material of `file` (and a warning per hazard) on stdout. Returns kExitOk, or
// kExitErrors when a material is not proven and `werror` is set, or the scene cannot be used.
int check_numerics_of(const Compilation& comp, const std::string& file, const std::string& scene_path,
                      const CommonOptions& common, bool werror);

} // namespace lobe
