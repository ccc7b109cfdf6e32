// lobe: shading-language compiler and renderer. Subcommands are registered by commands_*.cpp.
#include <csignal>
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <unistd.h>

#include "runtime/cli/commands.h"

int main(int argc, char** argv) {
    // past a file-size limit (ulimit -f) a write fails with EFBIG and lobe reports it, instead of
    // being killed with a half-written temporary left behind
    std::signal(SIGXFSZ, SIG_IGN);
    CLI::App app{"lobe: a shading language for illumination models, with a CPU renderer and a GLSL back end"};
    app.set_version_flag("--version", std::string("lobe 0.1.0"));
    app.require_subcommand(1);
    lobe::CommonOptions common;
    common.color = isatty(2) && getenv("NO_COLOR") == nullptr;
    int exit_code = lobe::kExitOk;
    lobe::add_lang_commands(app, common, exit_code);
    lobe::add_render_command(app, common, exit_code);
    lobe::add_compile_command(app, common, exit_code);
    lobe::add_tradeoff_command(app, common, exit_code);
    lobe::add_testgen_command(app, common, exit_code);
    lobe::add_brdf_command(app, common, exit_code);
    lobe::add_plot_command(app, common, exit_code);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "lobe: error: " << e.what()
                  << "\nRun 'lobe --help' (or 'lobe COMMAND --help') for usage.\n";
        return lobe::kExitUsage;
    } catch (const std::exception& e) {
        std::cerr << "lobe: internal error: " << e.what() << "\n";
        return lobe::kExitInternal;
    }
    // what went to standard output must have arrived (a full disk, /dev/full, a closed pipe)
    std::cout.flush();
    if (!std::cout || std::fflush(stdout) != 0) {
        std::cerr << "lobe: error: writing to standard output failed\n";
        return exit_code == lobe::kExitOk ? lobe::kExitErrors : exit_code;
    }
    return exit_code;
}
