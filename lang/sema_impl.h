// Internal to sema: the analyzer's state, split over sema.cpp (declarations and statements),
// sema_calls.cpp (the call graph and its budgets),
// sema_expr.cpp (expressions and calls) and sema_const.cpp (constant evaluation, loop bounds).
#pragma once
#include <optional>
#include <unordered_map>

#include "lang/builtins.h"
#include "lang/sema.h"

namespace lobe {

// A loop whose trips are counted by simulating one counter (check_for_bounds, check_while_bounds).
struct CounterLoop {
    Type type;      // the counter's
    Constant start; // its value at the first test
    Op cmp;         // counter cmp bound (or bound cmp counter)
    Constant bound;
    bool counter_left;
    Constant step; // added each trip (subtracted when negate)
    bool negate;
    Span step_span, cond_span;
};
inline constexpr long long kMaxLoopTrips = 1 << 16;

struct FuncLevel { // one level of function lookup (material, user file scope, stdlib)
    std::map<std::string, std::vector<FuncDecl*>, std::less<>> funcs;
};

// `e` holds a call that writes local `v` through an out or inout argument.
bool writes_through_out_arg(const Expr& e, const VarDecl* v);

class Sema {
  public:
    Sema(AnalyzedProgram& p, const SourceManager& sm, Diagnostics& d) : prog_(p), sm_(sm), diags_(d) {}
    void run();

    // ---- expressions (sema_expr.cpp) ----
    Type check_expr(ExprPtr& e);
    bool coerce(ExprPtr& e, Type to, bool allow_splat = false);
    bool implicitly_converts(Type from, Type to) const { // int -> float, ivecN -> vecN (GLSL's rule)
        return from == to || (is_int_based(from) && to == vector_of(Type::Float, width(from)));
    }
    // A note for a bvecN where a bool is wanted (if, ?:, loops): any() or all() (sema_vectors.cpp).
    void note_vector_condition(Diagnostic& d, const Expr& cond);
    // For a call with bvecN/ivecN arguments that matches no overload: the overload with the same
    // component types at the first argument's width, when there is one (mix(vec3, vec3, bvec2)).
    void note_vector_overload(Diagnostic& d, Span at, const std::string& name, const std::vector<Type>& got,
                              const std::vector<std::pair<Type, std::vector<Type>>>& candidates);

    // ---- constants (sema_const.cpp) ----
    std::optional<Constant> eval_const(const Expr& e, bool report = true);
    // `e` has a part that failed to check (or names a constant whose initializer has one): an error
    // was reported there, so "not a constant" here would only repeat it.
    bool depends_on_error(const Expr& e, int depth = 0) const;
    Constant const_value(ConstDecl& c);
    void check_for_bounds(Stmt& s);
    bool count_trips(Stmt& s, const CounterLoop& c);
    // while / do-while (sema_while.cpp): the bounded shape, then the body
    void check_while(Stmt& s);

  private:
    friend struct ExprChecker;
    // declarations and statements (sema.cpp)
    void collect();
    void add_global(std::map<std::string, ConstDecl*, std::less<>>& scope, ConstDecl& c);
    void check_material(MaterialDecl& m);
    void check_sampling(MaterialDecl& m, bool surface_form);
    void check_function(FuncDecl& f);
    void check_stmt(StmtPtr& s);
    void check_block_list(std::vector<StmtPtr>& list);
    void check_assign(Stmt& s);
    bool check_lvalue(Expr& e, const char* what);
    // fixed-size arrays (sema_array.cpp)
    int array_length(ExprPtr& size);
    Type check_array_value(ExprPtr& e); // check_expr, accepting an array value
    void check_array_var(VarDecl& v);
    Type check_array_ctor(Expr& e);
    Type check_array_index(Expr& e);
    void check_array_assign(Stmt& s);
    void check_global_array(ConstDecl& c); // a file- or material-scope array
    bool refuse_array_value(Expr& e);
    static const Expr* array_constant_init(const Expr& a); // a const local array's constructor
    bool allow_array_ = false; // the next check_expr may yield an array (check_array_value)
    // structs (sema_struct.cpp)
    void check_structs(std::vector<std::unique_ptr<StructDecl>>& list);
    void check_struct_function_names();
    static bool struct_ok(Type t, const StructDecl* s);
    static std::string type_text(Type t, const StructDecl* s); // the struct's name, or the type's
    Type check_struct_ctor(Expr& e);
    Type check_struct_member(Expr& e);
    bool accepts(ExprPtr& value, Type t, const StructDecl* s); // coerce, a struct only to itself
    bool refuse_struct_value(const Expr& e, const char* where);
    void check_struct_global(ConstDecl& c);
    // out / inout arguments are l-values (sema_out_params.cpp)
    void check_out_args(Expr& call, const std::vector<ParamQual>& quals, const FuncDecl* user);
    void check_call_graph();
    void check_global_writes(); // sema_globals.cpp
    void check_function_count();
    void check_inline_budget();
    static bool always_returns(const Stmt& s);

    // expressions helpers (sema_expr.cpp)
    Type check_name(Expr& e);
    Type check_unary(ExprPtr& e);
    Type check_binary(ExprPtr& e);
    Type check_ternary(ExprPtr& e);
    Type check_call(ExprPtr& e);
    Type check_constructor(Expr& e, Type t);
    Type check_member(Expr& e);
    Type check_index(Expr& e);
    // matrices (sema_matrix.cpp)
    Type check_matrix_constructor(Expr& e, Type t);
    Type check_matrix_binary(ExprPtr& e, Type a, Type b);
    Type check_matrix_builtin(Expr& e);
    void check_matrix_compound(Stmt& s, Type lt, Type rt);
    void check_matrix_functions();          // after check_global_writes
    void check_matrix_global(ConstDecl& c); // a file- or material-scope matrix
    std::vector<std::string> visible_names() const;
    std::vector<std::string> visible_function_names() const;
    const std::vector<FuncDecl*>* find_user_funcs(std::string_view name) const;

  public:
    AnalyzedProgram& prog_;
    const SourceManager& sm_;
    Diagnostics& diags_;

    FuncLevel stdlib_funcs_, user_funcs_;
    std::map<std::string, ConstDecl*, std::less<>> stdlib_consts_, user_consts_;
    std::map<std::string, MaterialDecl*, std::less<>> stdlib_materials_;

    // per-function context
    MaterialDecl* material_ = nullptr;
    FuncLevel material_funcs_;
    std::map<std::string, ConstDecl*, std::less<>> material_consts_;
    FuncDecl* func_ = nullptr;
    std::vector<std::unordered_map<std::string, VarDecl*>> scopes_;
    std::vector<std::string> light_vars_; // innermost light-loop variable last
    int loop_depth_ = 0;
    std::vector<const VarDecl*> loop_counters_; // counters of the enclosing bounded loops
    std::vector<const Stmt*> call_stmts_;       // `f(...);` statements: an effect if f writes a global
    // the statement list and index check_block_list is at (a while loop's counter is set before it)
    const std::vector<StmtPtr>* cur_list_ = nullptr;
    size_t cur_index_ = 0;
    // a while loop's update of its counter: the one assignment its counter allows
    const Stmt* exempt_step_ = nullptr;
    const VarDecl* exempt_counter_ = nullptr;
};

} // namespace lobe
