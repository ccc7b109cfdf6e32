// BRDF Explorer's analytic BRDF files (.brdf) as lobe materials (docs/brdf.md). The importer reads
// the file's sections and writes one readable lobe material: the parameters as `param`s, the shader
// section's code verbatim inside the material (its functions hide builtins and the stdlib, as the
// file expects), and a `brdf` that calls the file's `BRDF(L, V, N, X, Y)` with lobe's tangent frame.
// The generated text carries a source map, so every diagnostic lands on the .brdf's own line.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lang/diagnostics.h"
#include "lang/source.h"

namespace lobe {

struct Unit;

// True for a path that names a BRDF Explorer file (extension .brdf, any case).
bool is_brdf_path(std::string_view path);

// A material name from a file name: its stem with every character outside [A-Za-z0-9_] made '_',
// a leading '_' before a digit, a trailing '_' after a lobe keyword ("phong.brdf" -> phong).
std::string brdf_material_name(std::string_view path);

// BRDF Explorer's vocabulary, each a closed list the importer reads by (the fuzz target's dictionary
// is made from them too, tests/fuzz): section markers, section names, parameter kinds with the words
// of their line, and the entry point the shader must define.
inline constexpr std::string_view kBrdfSectionMarkers[] = {"::begin", "::end"};
inline constexpr std::string_view kBrdfSections[] = {"parameters", "shader",
                                                     "isFunc"}; // enum Section's order
struct BrdfParamKind {
    std::string_view name;
    size_t words; // on its line, the kind included: `float NAME MIN MAX DEFAULT`
};
inline constexpr BrdfParamKind kBrdfParamKinds[] = {{"float", 5}, {"bool", 3}, {"color", 5}};
inline constexpr std::string_view kBrdfEntry = "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)";

struct BrdfImport {
    std::string text;               // the lobe material
    std::vector<SourceSegment> map; // generated offsets -> offsets in the .brdf file
    uint32_t shader_begin = 0;      // offset in the .brdf of the `::begin shader` line
};

// Reads the .brdf in `brdf_file` (already in the source manager). Format errors are reported at
// the .brdf's line and column; returns nullopt when there was one.
std::optional<BrdfImport> import_brdf(const SourceManager& sm, uint32_t brdf_file, Diagnostics& diags);

// After parsing the generated file: the shader must define `vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X,
// vec3 Y)`. Reports at the .brdf's location and returns false when it does not.
bool check_brdf_entry(const Unit& unit, const SourceManager& sm, uint32_t brdf_file, uint32_t shader_begin,
                      Diagnostics& diags);

} // namespace lobe
