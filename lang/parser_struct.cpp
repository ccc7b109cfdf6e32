// `struct S { vec3 a; float b, c; };` at file or material scope (docs/language.md, "Structs"). The
// name is a type from its `{` on (so a field of its own type is reported as a recursive struct, by
// sema), in the file, or the material, that declares it. The layout is sema's (lang/sema_struct.cpp).
#include <unordered_map>

#include "lang/parser_impl.h"

namespace lobe::parser_detail {

void Parser::struct_decl(std::vector<std::unique_ptr<StructDecl>>& out) {
    advance(); // `struct`
    if (cur().kind >= Tok::KwMaterial && cur().kind != Tok::Eof && peek().kind == Tok::LBrace) {
        // `struct vec3 { ... }`: reported, then parsed as a struct no code can name
        diags_.error(cur().span,
                     "'" + std::string(text(cur())) +
                         "' is a reserved word (a lobe type or keyword) and cannot name a struct");
        cur_as_ident();
    }
    const Token& name = expect_ident("a struct name");
    auto s = std::make_unique<StructDecl>();
    s->name = std::string(text(name));
    s->name_span = name.span;
    auto& scope = struct_scopes_.back();
    if (auto it = scope.find(s->name); it != scope.end()) {
        Diagnostic& d = diags_.error(name.span, "struct '" + s->name + "' is already declared");
        Diagnostics::note(d, it->second->name_span, "first declared here");
    }
    expect(Tok::LBrace, "to open the struct body");
    StructDecl* sp = s.get();
    out.push_back(std::move(s));
    if (!scope.count(sp->name)) scope[sp->name] = sp;
    try {
        struct_fields(*sp);
    } catch (ParseError&) { // skip to the struct's closing '}' (and its ';')
        for (int depth = 0; !at(Tok::Eof) && !(depth == 0 && at(Tok::RBrace)); advance())
            depth += at(Tok::LBrace) ? 1 : at(Tok::RBrace) ? -1 : 0;
        if (accept(Tok::RBrace)) accept(Tok::Semi);
        return;
    }
    expect(Tok::RBrace, "to close struct '" + sp->name + "'");
    if (at(Tok::Ident))
        fail(cur().span, "declare variables of struct '" + sp->name + "' separately ('" + sp->name + " " +
                             std::string(text(cur())) + ";')");
    expect(Tok::Semi, "after the struct declaration");
}

void Parser::struct_fields(StructDecl& s) {
    std::unordered_map<std::string, Span> seen; // field names (a struct may have very many)
    while (!at(Tok::RBrace) && !at(Tok::Eof)) {
        if (!at_type() && !(at(Tok::Ident) && find_struct(text(cur())))) {
            if (at_unknown_type_decl()) fail_unknown_type();
            fail(cur().span, "expected a field type in struct '" + s.name + "', found " + describe(cur()));
        }
        StructField f;
        f.type = parse_type(&f.type_span);
        f.strct = parsed_struct_;
        if (f.type == Type::Void) fail(f.type_span, "a struct field cannot have type 'void'");
        do {
            if (at(Tok::KwColor)) cur_as_ident(); // GLSL code names fields `color` (lobe's alias of vec3)
            const Token& n = expect_ident("a field name");
            f.name = std::string(text(n));
            f.name_span = n.span;
            if (at(Tok::LBracket))
                fail(cur().span,
                     "arrays inside structs are not supported yet: declare one field per element");
            if (auto [it, fresh] = seen.emplace(f.name, n.span); !fresh) {
                Diagnostic& d =
                    diags_.error(n.span, "struct '" + s.name + "' already has a field '" + f.name + "'");
                Diagnostics::note(d, it->second, "first declared here");
            } else {
                s.fields.push_back(f);
            }
        } while (accept(Tok::Comma));
        expect(Tok::Semi, "after the field declaration");
    }
    if (s.fields.empty()) diags_.error(s.name_span, "struct '" + s.name + "' has no fields");
}

} // namespace lobe::parser_detail
