#include "runtime/modules/loader.h"

#include <cstdlib>
#include <dlfcn.h>
#include <system_error>

namespace lobe::modules {

namespace fs = std::filesystem;

fs::path module_dir() {
    if (const char* dir = std::getenv("LOBE_MODULE_DIR"); dir && *dir) return dir;
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path(".") : exe.parent_path();
}

namespace {

std::string describe(const char* file, const char* purpose) {
    return "the " + std::string(purpose) + " module " + (module_dir() / file).string();
}

const char* kHint = " (it is built beside the lobe executable; LOBE_MODULE_DIR names another folder)";

} // namespace

void check_present(const char* file, const char* purpose) {
    std::error_code ec;
    if (!fs::is_regular_file(module_dir() / file, ec))
        throw ModuleError("cannot load " + describe(file, purpose) + ": no such file" + kHint);
}

void* load_entry(const char* file, const char* entry, const char* purpose) {
    check_present(file, purpose);
    const fs::path path = module_dir() / file;
    // RTLD_LOCAL: the module's libraries (OpenImageIO's 260 dependencies) stay out of lobe's symbol
    // scope. RTLD_LAZY, as the executable's own libraries were bound: RTLD_NOW binds every function
    // of those 260 libraries up front and cost 2-4 % more CPU on a small render (docs/performance.md);
    // the modules are linked with --no-undefined against the same libraries.
    void* handle = dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
    if (!handle) {
        const char* why = dlerror();
        throw ModuleError("cannot load " + describe(file, purpose) + ": " + (why ? why : "dlopen failed"));
    }
    void* sym = dlsym(handle, entry);
    if (!sym)
        throw ModuleError("cannot load " + describe(file, purpose) + ": no entry point " + entry + kHint);
    return sym; // the module stays loaded for the rest of the process
}

} // namespace lobe::modules
