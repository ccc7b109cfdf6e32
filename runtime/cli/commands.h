// The CLI's subcommands. Each returns the process exit code:
// 0 success, 1 errors in the input, 2 usage errors, 3 internal compiler errors.
#pragma once
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace lobe {

enum ExitCode { kExitOk = 0, kExitErrors = 1, kExitUsage = 2, kExitInternal = 3 };

struct CommonOptions {
    bool color = false; // colour diagnostics (stderr is a terminal)
};

void add_lang_commands(CLI::App& app, const CommonOptions& common, int& exit_code);
void add_render_command(CLI::App& app, const CommonOptions& common, int& exit_code);
void add_compile_command(CLI::App& app, const CommonOptions& common, int& exit_code);
void add_tradeoff_command(CLI::App& app, const CommonOptions& common, int& exit_code);
void add_testgen_command(CLI::App& app, const CommonOptions& common, int& exit_code);
void add_brdf_command(CLI::App& app, const CommonOptions& common, int& exit_code);
void add_plot_command(CLI::App& app, const CommonOptions& common, int& exit_code);

} // namespace lobe
