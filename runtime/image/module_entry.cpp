// liblobe_image_io.so: lobe_image (OpenImageIO) behind one exported C entry point, loaded by the
// lobe executable on first use (backend_dl.cpp). Everything else in the module is hidden.
#include "runtime/image/backend.h"

extern "C" __attribute__((visibility("default"))) const lobe::ImageBackend* lobe_image_module() {
    return &lobe::image_backend();
}
