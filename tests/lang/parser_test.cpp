#include "lang/parser.h"
#include "tests/lang/test_util.h"

#include <gtest/gtest.h>

namespace lobe {
namespace {

struct Parsed {
    SourceManager sm;
    Diagnostics diags{sm};
    Unit unit;
    explicit Parsed(const std::string& text) { unit = parse(sm, sm.add("t.lobe", text), diags); }
};

// Renders an expression tree with explicit parentheses.
std::string show(const Expr& e, const SourceManager& sm) {
    switch (e.kind) {
    case ExprKind::Binary:
        return "(" + show(*e.args[0], sm) + " " + std::string(tok_spelling(e.op)) + " " +
               show(*e.args[1], sm) + ")";
    case ExprKind::Unary: return "(" + std::string(tok_spelling(e.op)) + show(*e.args[0], sm) + ")";
    case ExprKind::Ternary:
        return "(" + show(*e.args[0], sm) + " ? " + show(*e.args[1], sm) + " : " + show(*e.args[2], sm) + ")";
    case ExprKind::Call: {
        std::string s = e.name + "(";
        for (size_t i = 0; i < e.args.size(); ++i) s += (i ? ", " : "") + show(*e.args[i], sm);
        return s + ")";
    }
    case ExprKind::Member: return show(*e.args[0], sm) + "." + e.name;
    case ExprKind::Index: return show(*e.args[0], sm) + "[" + show(*e.args[1], sm) + "]";
    default: return std::string(sm.text(e.span));
    }
}

std::string expr_of(const std::string& expr) {
    Parsed p("float f() { return " + expr + "; }");
    EXPECT_FALSE(p.diags.has_errors()) << p.diags.render_to_string();
    if (p.unit.funcs.empty()) return "<none>";
    const Stmt& ret = *p.unit.funcs[0]->body->body.at(0);
    return show(*ret.value, p.sm);
}

TEST(Parser, Precedence) {
    EXPECT_EQ(expr_of("a + b * c"), "(a + (b * c))");
    EXPECT_EQ(expr_of("a - b - c"), "((a - b) - c)");
    EXPECT_EQ(expr_of("a < b == c < d"), "((a < b) == (c < d))");
    EXPECT_EQ(expr_of("a || b && c"), "(a || (b && c))");
    EXPECT_EQ(expr_of("a ^^ b || c"), "((a ^^ b) || c)");
    EXPECT_EQ(expr_of("-a * b"), "((-a) * b)");
    EXPECT_EQ(expr_of("!a && b"), "((!a) && b)");
}

TEST(Parser, TernaryIsRightAssociativeAndLowest) {
    EXPECT_EQ(expr_of("a ? b : c ? d : e"), "(a ? b : (c ? d : e))");
    EXPECT_EQ(expr_of("a || b ? c + d : e"), "((a || b) ? (c + d) : e)");
}

TEST(Parser, PostfixChains) {
    EXPECT_EQ(expr_of("normalize(L + V).xyz[0]"), "normalize((L + V)).xyz[0]");
    EXPECT_EQ(expr_of("vec3(1.0, 2.0, 3.0).zyx"), "vec3(1.0, 2.0, 3.0).zyx");
    EXPECT_EQ(expr_of("light.color"), "light.color"); // a keyword spelled as a field
}

TEST(Parser, MaterialWithParamsRangesAndDocs) {
    Parsed p(R"(material m {
    param color kd = color(0.5); // diffuse reflectance
    param float n = 32.0 in [1, 100] "exponent";
    param int bands = 3;
    const float K = 2.0;
    color surface() { return kd; }
})");
    ASSERT_FALSE(p.diags.has_errors()) << p.diags.render_to_string();
    ASSERT_EQ(p.unit.materials.size(), 1u);
    const MaterialDecl& m = *p.unit.materials[0];
    ASSERT_EQ(m.params.size(), 3u);
    EXPECT_EQ(m.params[0]->doc, "diffuse reflectance");
    EXPECT_TRUE(m.params[0]->is_color);
    EXPECT_EQ(m.params[1]->doc, "exponent");
    EXPECT_TRUE(m.params[1]->range_lo && m.params[1]->range_hi);
    EXPECT_EQ(m.params[2]->type, Type::Int);
    EXPECT_EQ(m.consts.size(), 1u);
    EXPECT_EQ(m.funcs.size(), 1u);
}

TEST(Parser, StatementsAndLoops) {
    Parsed p(R"(color f() {
    color c = color(0), d;
    for (int i = 0; i < 4; i++) { if (i == 2) continue; c += color(1); }
    for light in lights { c += light.color; }
    c.xy = vec2(1.0);
    c *= 2.0;
    return c;
})");
    ASSERT_FALSE(p.diags.has_errors()) << p.diags.render_to_string();
    const auto& body = p.unit.funcs[0]->body->body;
    ASSERT_EQ(body.size(), 6u);
    EXPECT_EQ(body[0]->kind, StmtKind::Var);
    EXPECT_EQ(body[0]->vars.size(), 2u);
    EXPECT_EQ(body[1]->kind, StmtKind::For);
    EXPECT_EQ(body[2]->kind, StmtKind::ForLights);
    EXPECT_EQ(body[2]->light_var, "light");
    EXPECT_EQ(body[3]->kind, StmtKind::Assign);
    EXPECT_EQ(body[4]->op, Tok::StarEq);
    EXPECT_EQ(body[5]->kind, StmtKind::Return);
}

TEST(Parser, RecoversAndReportsSeveralErrors) {
    Parsed p(R"(float a() { return 1.0 }
float b() { float x = ; return x; }
float c() { return (1.0; }
float d() { return 2.0; }
)");
    EXPECT_EQ(p.diags.error_count(), 3) << p.diags.render_to_string();
    EXPECT_EQ(p.unit.funcs.size(), 4u); // every function survives recovery
}

TEST(Parser, MissingSemicolonPointsAfterThePreviousToken) {
    Parsed p("float a() { float x = 1.0\n return x; }");
    std::string out = p.diags.render_to_string();
    EXPECT_NE(out.find("t.lobe:1:26: error: expected ';' after the declaration"), std::string::npos) << out;
}

} // namespace
// Deep nesting is an error, not a stack overflow (docs/limits.md): parentheses, unary operators,
// blocks, calls, statements without blocks, swizzle chains and long operator chains, each 20000+
// deep, give one error and no crash; code just inside the limit compiles.
TEST(Parser, NestingBeyondTheLimitIsOneError) {
    auto repeat = [](const std::string& s, int n) {
        std::string out;
        for (int i = 0; i < n; ++i) out += s;
        return out;
    };
    const std::string head = "material m { color surface() { float x = 1.0; vec3 v = vec3(1.0); ";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"parentheses", "return color(" + repeat("(", 20000) + "x" + repeat(")", 20000) + "); } }"},
        {"unary operators", "return color(" + repeat("- ", 30000) + "x); } }"},
        {"blocks", repeat("{", 20000) + repeat("}", 20000) + " return color(x); } }"},
        {"calls", "return color(" + repeat("abs(", 20000) + "x" + repeat(")", 20000) + "); } }"},
        {"if statements", repeat("if (x > 0.0) ", 20000) + "x = 2.0; return color(x); } }"},
        {"swizzles", "return color(v" + repeat(".xyz", 20000) + "); } }"},
        {"a + chain", "return color(x" + repeat(" + x", 50000) + "); } }"},
    };
    for (const auto& [what, body] : cases) {
        const std::string d = test::diagnostics_of(head + body);
        EXPECT_NE(d.find("nested more than 1024 levels deep (docs/limits.md)"), std::string::npos)
            << what << ": " << d.substr(0, 300);
        size_t errors = 0;
        for (size_t at = d.find(": error: "); at != std::string::npos; at = d.find(": error: ", at + 1))
            ++errors;
        EXPECT_EQ(errors, 1u) << what << ": " << d.substr(0, 600);
    }
    // within the limit: 300 parentheses and a 500-term sum compile
    EXPECT_EQ(
        test::diagnostics_of(head + "return color(" + repeat("(", 300) + "x" + repeat(")", 300) + "); } }"),
        "");
    EXPECT_EQ(test::diagnostics_of(head + "return color(x" + repeat(" + x", 500) + "); } }"), "");
}

} // namespace lobe
