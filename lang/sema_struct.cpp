// Sema for structs (docs/language.md, "Structs"): each declaration's flattened layout (its leaves:
// scalars and vectors, nested structs expanded; bounded by kMaxStructLeaves and kMaxStructNesting,
// docs/limits.md), the constructor `S(...)` (one argument per field, GLSL's implicit int -> float),
// `.field`, and the places a struct value may go: a variable's initializer, `=`, `==` / `!=`, a call's
// argument, a return value, a constructor's argument. Lowering (lang/lower_struct.cpp) turns every
// struct into its leaves, so the IR never sees one.
#include "lang/sema_impl.h"

namespace lobe {

std::string Sema::type_text(Type t, const StructDecl* s) {
    return s ? s->name : std::string(type_name(t));
}

void Sema::check_structs(std::vector<std::unique_ptr<StructDecl>>& list) {
    for (auto& sp : list) {
        StructDecl& s = *sp;
        s.ok = !s.fields.empty();
        for (const StructField& f : s.fields) {
            s.offsets.push_back(static_cast<int>(s.leaves.size()));
            if (f.strct == &s) {
                Diagnostic& d = diags_.error(f.type_span, "struct '" + s.name + "' cannot contain itself");
                Diagnostics::note(d, f.name_span, "a recursive struct has no finite size");
                s.ok = false;
            } else if (f.strct) {
                if (!f.strct->ok) s.ok = false; // reported at its declaration
                for (size_t k = 0; s.ok && k < f.strct->leaves.size(); ++k) {
                    s.leaves.push_back(f.strct->leaves[k]);
                    s.leaf_names.push_back(f.name + "." + f.strct->leaf_names[k]);
                }
                s.depth = std::max(s.depth, f.strct->depth + 1);
            } else if (is_scalar(f.type) || is_any_vector(f.type)) {
                s.leaves.push_back(f.type);
                s.leaf_names.push_back(f.name);
            } else {
                diags_.error(f.type_span,
                             "struct fields are scalars, vectors or structs, not '" +
                                 std::string(type_name(f.type)) + "'" +
                                 (is_matrix(f.type) ? " (store a matrix's columns as vec fields)" : ""));
                s.ok = false;
            }
            if (!s.ok) break;
            if (s.leaves.size() > size_t(kMaxStructLeaves)) {
                diags_.error(s.name_span,
                             "struct '" + s.name + "' holds more than " + std::to_string(kMaxStructLeaves) +
                                 " scalars and vectors, the most a lobe struct may (docs/limits.md)");
                s.ok = false;
                break;
            }
        }
        if (s.ok && s.depth > kMaxStructNesting) {
            diags_.error(s.name_span, "struct '" + s.name + "' nests structs more than " +
                                          std::to_string(kMaxStructNesting) +
                                          " levels deep (docs/limits.md)");
            s.ok = false;
        }
        if (!s.ok) s.leaves.clear(), s.leaf_names.clear();
    }
}

// A struct's name is its constructor, so a function of that name in the struct's scope could never be
// called (`S(x)` always constructs): refused, as GLSL refuses the redefinition.
void Sema::check_struct_function_names() {
    auto clash = [&](const StructDecl& s, const std::vector<std::unique_ptr<FuncDecl>>& funcs) {
        for (const auto& f : funcs)
            if (f->name == s.name) {
                Diagnostic& d = diags_.error(
                    f->name_span,
                    "function '" + f->name + "' has the name of struct '" + s.name + "': a call `" + s.name +
                        "(...)` always constructs the struct, so the function could never be called");
                Diagnostics::note(d, s.name_span, "struct '" + s.name + "' declared here");
            }
    };
    for (auto& u : prog_.units) {
        for (auto& s : u.structs) {
            clash(*s, u.funcs);
            for (auto& m : u.materials) clash(*s, m->funcs);
        }
        for (auto& m : u.materials)
            for (auto& s : m->structs) clash(*s, m->funcs);
    }
}

// A declared variable, parameter or function of a refused struct type: quiet from then on.
bool Sema::struct_ok(Type t, const StructDecl* s) {
    return t != Type::Struct || (s && s->ok);
}

Type Sema::check_struct_ctor(Expr& e) {
    const StructDecl& s = *e.strct;
    e.ref = RefKind::Constructor;
    if (!s.ok) return Type::Error;
    for (auto& a : e.args)
        if (check_expr(a) == Type::Error) return Type::Error;
    if (e.args.size() != s.fields.size()) {
        Diagnostic& d = diags_.error(e.span, "the constructor of struct '" + s.name + "' needs " +
                                                 std::to_string(s.fields.size()) + " argument" +
                                                 (s.fields.size() == 1 ? "" : "s") + ", one per field, got " +
                                                 std::to_string(e.args.size()));
        Diagnostics::note(d, s.name_span, "struct '" + s.name + "' declared here");
        return Type::Error;
    }
    for (size_t k = 0; k < e.args.size(); ++k) {
        const StructField& f = s.fields[k];
        if (!accepts(e.args[k], f.type, f.strct)) {
            Diagnostic& d = diags_.error(e.args[k]->span,
                                         "cannot convert '" + type_text(e.args[k]->type, e.args[k]->strct) +
                                             "' to '" + type_text(f.type, f.strct) +
                                             "', the type of field '" + f.name + "' of '" + s.name + "'");
            Diagnostics::note(d, f.name_span, "field '" + f.name + "' declared here");
            return Type::Error;
        }
    }
    return Type::Struct;
}

bool Sema::accepts(ExprPtr& value, Type t, const StructDecl* s) {
    if (t == Type::Struct || value->type == Type::Struct) return value->type == t && value->strct == s;
    return coerce(value, t);
}

Type Sema::check_struct_member(Expr& e) {
    const StructDecl& s = *e.args[0]->strct;
    for (size_t k = 0; k < s.fields.size(); ++k)
        if (s.fields[k].name == e.name) {
            e.index = static_cast<int>(k);
            e.strct = s.fields[k].strct;
            return s.fields[k].type;
        }
    Diagnostic& d = diags_.error(e.name_span, "struct '" + s.name + "' has no field '" + e.name + "'");
    std::vector<std::string> names;
    for (const auto& f : s.fields) names.push_back(f.name);
    const std::string best = closest_match(e.name, names);
    if (!best.empty())
        Diagnostics::note(d, e.name_span, "did you mean '" + best + "'?");
    else
        Diagnostics::note(d, s.name_span, "struct '" + s.name + "' declared here");
    return Type::Error;
}

bool Sema::refuse_struct_value(const Expr& e, const char* where) {
    if (e.type != Type::Struct) return false;
    diags_.error(e.span, "a struct ('" + e.strct->name + "') cannot be " + where +
                             "; lobe takes structs as variables, fields, arguments, return values, in '=', "
                             "'==' and '!='");
    return true;
}

// A file- or material-scope struct: its initializer a constructor of constants (none: zeros).
void Sema::check_struct_global(ConstDecl& c) {
    if (!c.var.init) return;
    if (check_expr(c.var.init) == Type::Error) return;
    if (!accepts(c.var.init, c.var.type, c.var.strct)) {
        diags_.error(c.var.init->span, "cannot initialize '" + type_text(c.var.type, c.var.strct) + " " +
                                           c.var.name + "' with a value of type '" +
                                           type_text(c.var.init->type, c.var.init->strct) + "'");
        return;
    }
    std::vector<const Expr*> todo = {c.var.init.get()};
    while (!todo.empty()) {
        const Expr& x = *todo.back();
        todo.pop_back();
        if (x.type == Type::Struct && x.kind == ExprKind::Call && x.ref == RefKind::Constructor) {
            for (const auto& a : x.args) todo.push_back(a.get());
        } else if (x.type == Type::Struct && x.kind == ExprKind::Name && x.ref == RefKind::Const) {
            continue; // another constant struct
        } else if (x.type == Type::Struct || !eval_const(x, false)) {
            diags_.error(x.span, "the initializer of '" + c.var.name + "' is not a constant expression");
            return;
        }
    }
}

} // namespace lobe
