// The AST: plain data produced by the parser and annotated in place by sema (types, resolved
// references, implicit conversions inserted as Convert nodes). No behaviour lives here.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lang/constant.h"
#include "lang/lexer.h"
#include "lang/param_qual.h"
#include "lang/types.h"

namespace lobe {

struct FuncDecl;
struct VarDecl;
struct ParamDecl;
struct ConstDecl;
struct StructDecl;
struct MaterialDecl;

enum class ExprKind {
    IntLit,
    FloatLit,
    BoolLit,
    Name,    // identifier
    Unary,   // op args[0]
    Binary,  // args[0] op args[1]
    Ternary, // args[0] ? args[1] : args[2]
    Call,    // name(args...) — functions, builtins and constructors
    Member,  // args[0].name — swizzles and light fields
    Index,   // args[0][args[1]]
    Convert, // inserted by sema: args[0] converted to `type` (int->float, scalar->vector splat)
};

// What a Name / Call / Member resolved to (filled in by sema).
enum class RefKind {
    None,
    Local,
    Arg,
    MaterialParam,
    Const,
    Global,
    GlobalVar, // a non-const file- or material-scope global (konst points at its declaration)
    BuiltinConst,
    LightField,
    Builtin,
    UserFunc,
    Constructor,
    Swizzle,
    MatrixBuiltin // index: a MatBuiltin (lang/matrix_builtins.def)
};

struct Expr {
    ExprKind kind;
    Span span;
    Tok op = Tok::Eof;  // Unary / Binary operator
    std::string name;   // Name, Call callee, Member field
    Span name_span;     // the identifier's own range (Call callee, Member field)
    double fval = 0;    // FloatLit
    long long ival = 0; // IntLit
    bool bval = false;  // BoolLit
    std::vector<std::unique_ptr<Expr>> args;
    int depth = 1; // height of the tree below and including this node (parser limit, docs/limits.md)
    // Fixed-size arrays (lang/sema_array.cpp): `T[N](...)` is a Call with array_ctor set and N in
    // array_size (null for `T[](...)`); sema sets array_len on every array-valued expression (its
    // `type` is then the element type).
    bool array_ctor = false;
    std::unique_ptr<Expr> array_size;
    int array_len = 0;
    // A struct constructor `S(...)` (set by the parser) or, after sema, any struct-valued expression
    // (its `type` is then Type::Struct).
    const StructDecl* strct = nullptr;

    // ---- sema results ----
    Type type = Type::Error;
    RefKind ref = RefKind::None;
    const VarDecl* local = nullptr;   // Local
    const ParamDecl* param = nullptr; // MaterialParam
    const ConstDecl* konst = nullptr; // Const, GlobalVar
    const FuncDecl* func = nullptr;   // UserFunc, or Arg's function
    int index = 0; // Arg index, Global id, BuiltinConst id, LightField id, builtin overload,
                   // swizzle code
};
using ExprPtr = std::unique_ptr<Expr>;

struct Stmt;
using StmtPtr = std::unique_ptr<Stmt>;

inline constexpr long long kSizeFromInit = -1; // `float w[] = ...`: the initializer's length

struct VarDecl {
    Type type = Type::Error;
    Span type_span;
    std::string name;
    Span name_span;
    ExprPtr init; // may be null: locals start at zero
    bool is_const = false;
    bool is_loop_counter = false; // set by sema for a bounded for-loop's counter
    ExprPtr array_size; // `T name[N]` / `T[N] name`: N (lang/sema_array.cpp); `T name[]`: kSizeFromInit
    int array_len = 0;  // sema: N, for an array
    const StructDecl* strct = nullptr; // type Struct: which one
};

enum class StmtKind {
    Block,
    Var,
    Assign,
    IncDec,
    Expr,
    If,
    For,
    ForLights,
    While,
    Break,
    Continue,
    Return,
    Empty
};

struct Stmt {
    StmtKind kind;
    Span span;
    std::vector<StmtPtr> body;                  // Block
    std::vector<std::unique_ptr<VarDecl>> vars; // Var (one or more declarators)
    ExprPtr target;                             // Assign / IncDec target
    Tok op = Tok::Eof;                          // Assign: = += -= *= /= %= ; IncDec: ++ --
    ExprPtr value;                              // Assign value, Expr, Return value, If/For/While condition
    StmtPtr then_s, else_s;                     // If
    StmtPtr init, step, loop_body; // For (init/step may be null), ForLights/While body = loop_body
    std::string light_var;         // ForLights: `light` in `for light in lights`
    Span light_var_span;
    bool is_do_while = false; // While
    // sema: a bounded For's trip count
    long long trip_count = 0;
};

struct FuncArg {
    Type type = Type::Error;
    const StructDecl* strct = nullptr; // type Struct: which one
    std::string name;
    Span span;
    bool is_const = false; // declared `const` (GLSL: the function may not assign it)
    Span const_span;
    bool assigned = false;          // sema: the body assigns to it (lowering gives it a variable)
    ParamQual qual = ParamQual::In; // `out` / `inout`: copied back to the caller's l-value
    Span qual_span;
};

// `struct S { vec3 a; float b; };` (lang/sema_struct.cpp). Lowering flattens a struct value into
// its leaves: the scalars and vectors of its fields, nested structs expanded, in declaration order.
struct StructField {
    Type type = Type::Error;
    const StructDecl* strct = nullptr; // a nested struct
    Span type_span;
    std::string name;
    Span name_span;
};
struct StructDecl {
    std::string name;
    Span name_span;
    std::vector<StructField> fields;
    // sema: the flattened layout (ok false: refused, reported)
    bool ok = false;
    std::vector<Type> leaves;            // every leaf's type, in order
    std::vector<std::string> leaf_names; // `a`, `inner.b`: for the IR's variable names
    std::vector<int> offsets;            // fields[k]'s first leaf
    int depth = 1;                       // nesting: 1 for a struct of scalars and vectors
    int leaf_count(size_t field) const {
        return fields[field].strct ? static_cast<int>(fields[field].strct->leaves.size()) : 1;
    }
};

struct FuncDecl {
    Type ret = Type::Error;
    const StructDecl* ret_strct = nullptr; // ret Struct: which one
    Span ret_span;
    std::string name;
    Span name_span;
    std::vector<FuncArg> args;
    StmtPtr body;
    MaterialDecl* material = nullptr; // owning material, or null at file scope
    uint32_t file = 0;
    bool is_stdlib = false;
    // sema results
    bool uses_surface_only = false; // reads `ambient` or loops over lights (directly)
    Span surface_only_span;
    bool writes_globals = false; // assigns a non-const global, itself or through a call
    std::vector<const FuncDecl*> callees;
};

struct ParamDecl {
    Type type = Type::Error;
    Span type_span;
    std::string name;
    Span name_span;
    ExprPtr default_value;
    ExprPtr range_lo, range_hi; // optional `in [lo, hi]`
    std::string doc;            // explicit string or the trailing `//` comment on its line
    Span span;
    bool is_color = false; // spelled `color`
    // sema: folded values
    Constant def;
    std::optional<Constant> lo, hi;
};

// A file- or material-scope global: a `const`, or (var.is_const false) a variable whose value each
// evaluation of an entry point starts from (GLSL's per-invocation globals). Either way the
// initializer is a constant expression (none: zero).
struct ConstDecl {
    VarDecl var;
    Span span;
    // sema: the folded value (filled once checked)
    bool evaluated = false;
    bool evaluating = false; // cycle detection
    Constant value;
};

struct MaterialDecl {
    std::string name;
    Span name_span;
    Span span;
    std::vector<std::unique_ptr<ParamDecl>> params;
    std::vector<std::unique_ptr<ConstDecl>> consts;
    std::vector<std::unique_ptr<FuncDecl>> funcs;
    std::vector<std::unique_ptr<StructDecl>> structs;
    uint32_t file = 0;
};

// One parsed source file.
struct Unit {
    uint32_t file = 0;
    bool is_stdlib = false;
    std::vector<std::unique_ptr<ConstDecl>> consts;
    std::vector<std::unique_ptr<FuncDecl>> funcs;
    std::vector<std::unique_ptr<MaterialDecl>> materials;
    std::vector<std::unique_ptr<StructDecl>> structs;
};

} // namespace lobe
