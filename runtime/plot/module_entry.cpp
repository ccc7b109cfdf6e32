// liblobe_plot.so: lobe_plot_cairo behind one exported C entry point, loaded by the lobe executable on
// first use (backend_dl.cpp). Everything else in the module is hidden.
#include "runtime/plot/backend.h"

extern "C" __attribute__((visibility("default"))) const lobe::plot::PlotBackend* lobe_plot_module() {
    return &lobe::plot::plot_backend();
}
