#include "runtime/cli/compile_helpers.h"

#include <iostream>

#include "runtime/cli/file_io.h"
#include "stdlib/stdlib_sources.h"

namespace lobe {
namespace {

bool is_stdlib_copy(const std::string& path, const std::string& stdlib_name) {
    return path == stdlib_name || (path.size() > stdlib_name.size() && path.ends_with("/" + stdlib_name));
}

// The embedded stdlib, with every stdlib file named on the command line read from disk instead,
// so that `lobe check stdlib/*.lobe mine.lobe` checks the files as they are now.
std::vector<SourceInput> stdlib_for(const std::vector<std::string>& cli_files) {
    std::vector<SourceInput> out;
    for (const auto& s : stdlib_sources()) {
        SourceInput in{s.name, s.text};
        for (const auto& f : cli_files) {
            std::string err;
            if (is_stdlib_copy(f, s.name))
                if (auto text = read_file(f, &err)) in.text = std::move(*text);
        }
        out.push_back(std::move(in));
    }
    return out;
}

} // namespace

int load_files(Compilation& comp, const std::vector<std::string>& files, const CommonOptions& common,
               const std::vector<std::string>& cli_files) {
    std::vector<SourceInput> inputs;
    for (const auto& f : files) {
        std::string err;
        auto text = read_file(f, &err);
        if (!text) {
            std::cerr << "lobe: error: " << err << "\n";
            return kExitErrors;
        }
        inputs.push_back({f, std::move(*text)});
    }
    bool ok = comp.load(inputs, stdlib_for(cli_files.empty() ? files : cli_files));
    comp.diagnostics().render(std::cerr, common.color);
    return ok ? kExitOk : kExitErrors;
}

int select_materials(const Compilation& comp, const std::string& name,
                     std::vector<const MaterialDecl*>& out) {
    if (!name.empty()) {
        const MaterialDecl* m = comp.find_material(name);
        if (!m) {
            std::cerr << "lobe: error: no material named '" << name << "'";
            std::string best = closest_match(name, comp.material_names());
            if (!best.empty()) std::cerr << "; did you mean '" << best << "'?";
            std::cerr << "\n";
            return kExitErrors;
        }
        out.push_back(m);
        return kExitOk;
    }
    out = comp.user_materials();
    return kExitOk;
}

int write_output(const std::string& out_path, const std::string& text) {
    if (out_path.empty() || out_path == "-") {
        std::cout << text;
        return kExitOk;
    }
    std::string err;
    if (!write_file_atomic(out_path, text, &err)) {
        std::cerr << "lobe: error: " << err << "\n";
        return kExitErrors;
    }
    return kExitOk;
}

} // namespace lobe
