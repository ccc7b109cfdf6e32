// lobe import-brdf: a BRDF Explorer file as a readable lobe material (docs/brdf.md).
#include <CLI/CLI.hpp>
#include <iostream>

#include "lang/brdf_import.h"
#include "lang/driver.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/compile_helpers.h"
#include "runtime/cli/file_io.h"

namespace lobe {

void add_brdf_command(CLI::App& app, const CommonOptions& common, int& exit_code) {
    auto* cmd = app.add_subcommand("import-brdf",
                                   "Write a BRDF Explorer analytic .brdf file as a lobe material (a .brdf is "
                                   "also accepted directly wherever a .lobe file is)");
    static std::string file, out_path;
    cmd->add_option("file", file, "the .brdf file")->required()->check(CLI::ExistingFile);
    cmd->add_option("-o,--output", out_path, "write the material here (atomically) instead of stdout");
    cmd->callback([&] {
        if (!is_brdf_path(file)) {
            std::cerr << "lobe: error: " << file << ": expected a BRDF Explorer file (*.brdf)\n";
            exit_code = kExitUsage;
            return;
        }
        // the whole front end first: a shader that does not compile is reported at the .brdf's lines,
        // and nothing is written
        Compilation comp;
        if ((exit_code = load_files(comp, {file}, common)) != kExitOk) return;
        std::string err;
        auto text = read_file(file, &err);
        if (!text) {
            std::cerr << "lobe: error: " << err << "\n";
            exit_code = kExitErrors;
            return;
        }
        SourceManager sm;
        Diagnostics diags(sm);
        auto imported = import_brdf(sm, sm.add(file, std::move(*text)), diags);
        if (!imported) { // the file changed since load_files read it
            diags.render(std::cerr, common.color);
            exit_code = kExitErrors;
            return;
        }
        exit_code = write_output(out_path, imported->text);
    });
}

} // namespace lobe
