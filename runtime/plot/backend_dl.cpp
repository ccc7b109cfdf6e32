// plot_backend() of lobe_plot_dl: liblobe_plot.so (cairo) loaded on first use, so that the lobe
// executable starts without cairo and its libraries (docs/architecture.md, "Run-time modules").
#include <stdexcept>
#include <string>
#include <utility>

#include "runtime/modules/loader.h"
#include "runtime/plot/backend.h"

namespace lobe::plot {
namespace {

constexpr const char* kFile = "liblobe_plot.so";
constexpr const char* kPurpose = "plot drawing (cairo)";

} // namespace

const PlotBackend& plot_backend() {
    // loaded once (thread-safe); a failure is remembered, and every later call reports it again
    static const auto loaded = []() -> std::pair<const PlotBackend*, std::string> {
        try {
            return {modules::load_table<PlotBackend>(kFile, "lobe_plot_module", kPurpose), ""};
        } catch (const std::exception& e) {
            return {nullptr, e.what()};
        }
    }();
    if (!loaded.first) throw std::runtime_error(loaded.second);
    return *loaded.first;
}

void check_plot_backend() {
    modules::check_present(kFile, kPurpose); // ModuleError is a std::runtime_error
}

} // namespace lobe::plot
