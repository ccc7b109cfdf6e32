// The front end's entry point: parse the stdlib and the user's files, analyze them together,
// and lower a chosen material to IR. The stdlib texts are passed in (the CLI embeds them), so
// lang/ stays free of build-time generated code.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "lang/diagnostics.h"
#include "lang/ir/ir.h"
#include "lang/sema.h"

namespace lobe {

struct SourceInput {
    std::string name; // shown in diagnostics
    std::string text;
};

class Compilation {
  public:
    Compilation() : diags_(sm_) {}
    Compilation(const Compilation&) = delete;

    // Parses and analyzes. A user file named like a stdlib file (".../stdlib/NAME.lobe") replaces
    // the embedded copy, so editing the stdlib and checking it works. A file named *.brdf is a BRDF
    // Explorer file, read as the lobe material lang/brdf_import.h makes of it (every command that
    // loads sources reaches it here). Returns false on errors.
    bool load(const std::vector<SourceInput>& user, const std::vector<SourceInput>& stdlib);

    const SourceManager& sources() const { return sm_; }
    Diagnostics& diagnostics() { return diags_; }
    const AnalyzedProgram& program() const { return prog_; }

    // Materials declared in the user's files, in source order.
    std::vector<const MaterialDecl*> user_materials() const;
    // A material by name: the user's first, then the stdlib's.
    const MaterialDecl* find_material(std::string_view name) const;
    std::vector<std::string> material_names() const;

    // Float literals and builtin constants are rounded as `literals` computes (float, or kept in
    // double for the double policy's reference).
    Module lower(const MaterialDecl& m, MathPolicy literals = MathPolicy::Exact) const;

  private:
    SourceManager sm_;
    Diagnostics diags_;
    AnalyzedProgram prog_;
    std::vector<uint32_t> user_files_;
};

} // namespace lobe
