// Run-time modules: the parts of lobe that need big shared libraries (OpenImageIO for image files,
// EGL + OpenGL for llvmpipe) live in shared modules beside the executable, loaded with dlopen on
// first use, so `lobe check`, `ir`, `params`, `passes` and `compile` never load those libraries
// (docs/architecture.md, "Run-time modules"; docs/performance.md, "Start-up").
//
// A module exports one `extern "C"` function returning a table of function pointers whose first
// two fields are `int abi` and `int size` (the table's sizeof): a module from another build of
// lobe whose table differs is refused rather than called.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace lobe::modules {

class ModuleError : public std::runtime_error {
  public:
    explicit ModuleError(const std::string& message) : std::runtime_error(message) {}
};

// The folder modules are loaded from: $LOBE_MODULE_DIR when set (tests point it at an empty folder),
// else the folder of the running executable (/proc/self/exe).
std::filesystem::path module_dir();

// dlopen(module_dir() / file, RTLD_LAZY | RTLD_LOCAL) and the address of `entry` in it. Throws
// ModuleError naming the module, `purpose` (what lobe needs it for) and the loader's reason.
void* load_entry(const char* file, const char* entry, const char* purpose);

// Throws the ModuleError load_entry would for a missing file, without loading it (cheap: a stat),
// so that a command can refuse before its work rather than after it.
void check_present(const char* file, const char* purpose);

// load_entry + the call + the table's abi/size check.
template <class Table> const Table* load_table(const char* file, const char* entry, const char* purpose) {
    using Fn = const Table* (*)();
    const Table* t = reinterpret_cast<Fn>(load_entry(file, entry, purpose))();
    if (!t || t->abi != Table::kAbi || t->size != static_cast<int>(sizeof(Table)))
        throw ModuleError("cannot use the " + std::string(purpose) + " module " +
                          (module_dir() / file).string() +
                          ": it comes from another build of lobe (rebuild it with lobe)");
    return t;
}

} // namespace lobe::modules
