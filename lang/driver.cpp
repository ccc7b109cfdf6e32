#include "lang/driver.h"

#include <algorithm>

#include "lang/brdf_import.h"
#include "lang/lower.h"
#include "lang/parser.h"

namespace lobe {

static bool ends_with(std::string_view s, std::string_view suffix) {
    return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

bool Compilation::load(const std::vector<SourceInput>& user, const std::vector<SourceInput>& stdlib) {
    std::vector<bool> user_is_stdlib(user.size(), false);
    for (const auto& s : stdlib) {
        bool replaced = false;
        for (size_t k = 0; k < user.size(); ++k)
            if (ends_with(user[k].name, s.name) &&
                (user[k].name.size() == s.name.size() ||
                 user[k].name[user[k].name.size() - s.name.size() - 1] == '/')) {
                user_is_stdlib[k] = true;
                replaced = true;
            }
        if (!replaced) prog_.units.push_back(parse(sm_, sm_.add(s.name, s.text), diags_, true));
    }
    bool brdf_ok = true;
    for (size_t k = 0; k < user.size(); ++k) {
        uint32_t id = sm_.add(user[k].name, user[k].text);
        if (is_brdf_path(user[k].name)) { // a BRDF Explorer file: its lobe material, shown at its lines
            auto imported = import_brdf(sm_, id, diags_);
            if (!imported) {
                brdf_ok = false;
                continue;
            }
            const uint32_t brdf = id;
            const int errors_before = diags_.error_count();
            id = sm_.add_generated(user[k].name, std::move(imported->text), brdf, std::move(imported->map));
            prog_.units.push_back(parse(sm_, id, diags_, false));
            if (diags_.error_count() == errors_before) // else the parser dropped what it reported
                brdf_ok = check_brdf_entry(prog_.units.back(), sm_, brdf, imported->shader_begin, diags_) &&
                          brdf_ok;
        } else {
            prog_.units.push_back(parse(sm_, id, diags_, user_is_stdlib[k]));
        }
        user_files_.push_back(id);
    }
    if (!brdf_ok) return false; // sema would only repeat the missing BRDF
    if (!diags_.too_many()) analyze(prog_, sm_, diags_);
    return !diags_.has_errors();
}

std::vector<const MaterialDecl*> Compilation::user_materials() const {
    std::vector<const MaterialDecl*> out;
    for (const auto& u : prog_.units)
        if (std::find(user_files_.begin(), user_files_.end(), u.file) != user_files_.end())
            for (const auto& m : u.materials) out.push_back(m.get());
    return out;
}

const MaterialDecl* Compilation::find_material(std::string_view name) const {
    auto it = prog_.materials.find(name);
    return it == prog_.materials.end() ? nullptr : it->second;
}

std::vector<std::string> Compilation::material_names() const {
    std::vector<std::string> out;
    for (const auto& [n, m] : prog_.materials) out.push_back(n);
    return out;
}

Module Compilation::lower(const MaterialDecl& m, MathPolicy literals) const {
    return lower_material(m, literals);
}

} // namespace lobe
