// What the front-end subcommands share: loading files with the stdlib, choosing materials, writing
// output (stdout or an atomic file write).
#pragma once
#include <string>
#include <vector>

#include "lang/driver.h"
#include "runtime/cli/commands.h"

namespace lobe {

// Reads and analyzes `files` together with the stdlib (a stdlib file named in `cli_files`, default
// `files`, is read from disk instead of the embedded copy); prints diagnostics. Returns an exit code.
int load_files(Compilation& comp, const std::vector<std::string>& files, const CommonOptions& common,
               const std::vector<std::string>& cli_files = {});

// The materials a command acts on: --material NAME, else every material of the user's files.
int select_materials(const Compilation& comp, const std::string& name, std::vector<const MaterialDecl*>& out);

// Writes `text` to `out_path` atomically, or to stdout when the path is empty or "-".
int write_output(const std::string& out_path, const std::string& text);

} // namespace lobe
