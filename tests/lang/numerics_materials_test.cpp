// `lobe check --numerics` on whole materials: the stdlib and the examples are proven (or flagged for
// the one hazard they really have), planted overflows and negative lobes are flagged at their line,
// and the analysis is sound: at random and edge inputs that satisfy its assumptions, the reference
// evaluator's value of every instruction lies inside the range the analysis computed for it, and no
// material is "proven" while the evaluator finds a non-finite or negative output.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <random>

#include "lang/analysis/numerics_report.h"
#include "lang/ir/eval.h"
#include "lang/pipeline.h"
#include "tests/lang/test_util.h"

namespace lobe {
namespace {

using NdotL = NumericsAssumptions::NdotL;
using range::AbsVal;

// Lines matter: the tests below look for warnings at them.
const char* kPlanted = R"(material planted_exp {
    param float k = 1.0 in [0, 200];
    color brdf(vec3 L, vec3 V, vec3 N) {
        return color(0.1) * exp(k);
    }
}
material planted_product {
    param float a = 1.0 in [0, 1e30];
    param float b = 1.0 in [0, 1e30];
    color brdf(vec3 L, vec3 V, vec3 N) {
        float big = a * b;
        return color(big * 1e-30);
    }
}
material planted_negative {
    param color kd = color(0.5) in [0, 1];
    param color ks = color(0.5) in [0, 1];
    param float n = 32.0 in [1, 1000];
    color brdf(vec3 L, vec3 V, vec3 N) {
        vec3 R = reflect(-L, N);
        return kd - ks * pow(max(dot(R, V), 0.0), n);
    }
}
material planted_surface {
    param float gain = 1.0 in [0, 1e36];
    color surface() {
        color c = color(0.0);
        for light in lights {
            c += light.color * gain * max(dot(N, light.L), 0.0);
        }
        return c;
    }
}
)";

struct Material {
    std::string name;
    std::shared_ptr<Compilation> comp;
    const MaterialDecl* decl;
};

std::vector<Material> materials_of(const std::string& file, const std::string& text) {
    auto comp = std::make_shared<Compilation>();
    EXPECT_TRUE(comp->load({{file, text}}, test::stdlib_inputs())) << comp->diagnostics().render_to_string();
    std::vector<Material> out;
    for (const MaterialDecl* d : comp->user_materials()) out.push_back({d->name, comp, d});
    return out;
}

const std::vector<Material>& all_materials() {
    static const std::vector<Material> all = [] {
        std::vector<Material> out;
        for (const auto& s : stdlib_sources())
            for (auto& m : materials_of(s.name, s.text)) out.push_back(m);
        namespace fs = std::filesystem;
        const fs::path root(LOBE_SOURCE_DIR);
        std::vector<fs::path> files;
        for (const auto& e : fs::directory_iterator(root / "examples" / "materials"))
            if (e.path().extension() == ".lobe") files.push_back(e.path());
        files.push_back(root / "tests" / "render_gl" / "hard_cases.lobe");
        std::sort(files.begin(), files.end());
        for (const auto& f : files)
            for (auto& m : materials_of(f.filename().string(), test::read_text(f))) out.push_back(m);
        for (auto& m : materials_of("planted.lobe", kPlanted)) out.push_back(m);
        return out;
    }();
    return all;
}

const Material& material(const std::string& name) {
    for (const Material& m : all_materials())
        if (m.name == name) return m;
    throw std::runtime_error("no material " + name);
}

NumericsCheck check(const std::string& name) {
    const Material& m = material(name);
    return check_numerics(m.comp->lower(*m.decl), {});
}

int line_of(const Material& m, Span s) {
    return static_cast<int>(m.comp->sources().line_col(s.file, s.begin).line);
}

std::string all_text(const NumericsCheck& c) {
    std::string s;
    for (const auto& w : c.warnings) {
        s += w.message + "\n";
        for (const auto& n : w.notes) s += "  " + n.message + "\n";
    }
    return s;
}

// ---- what the analysis proves and flags ----

TEST(NumericsMaterials, TheWholeStdlibIsProven) {
    for (const char* name :
         {"lambert", "phong", "phong_normalized", "phong_classic", "blinn_phong", "blinn_phong_exact", "ggx",
          "ggx_anisotropic", "cook_torrance", "oren_nayar", "ashikhmin_shirley", "disney"}) {
        const NumericsCheck c = check(name);
        EXPECT_TRUE(c.proven) << name << "\n" << all_text(c);
        EXPECT_TRUE(c.output.finite() && !c.output.may_neg()) << name;
    }
}

TEST(NumericsMaterials, EveryExampleIsProven) {
    for (const char* name : {"gooch", "toon", "ward_brushed", "metal", "plastic"})
        EXPECT_TRUE(check(name).proven) << name << "\n" << all_text(check(name));
}

// What the analysis found before normalize rescaled tiny vectors (lang/ir/semantics.h): unit L and V
// with N·L = 2e-23 and N·V = 2.47e-23 give L + V = (0, 0, 4.47e-23), whose squares are subnormal;
// normalize returned (0, 0, 1.194) and the Blinn-Phong lobe max(N·H, 0)^1000 overflowed to Inf.
TEST(NumericsMaterials, TheTinyHalfVectorIsUnitSoBlinnPhongStaysFinite) {
    const Material& m = material("blinn_phong");
    Module mod = library_module(m.comp->lower(*m.decl), nullptr);
    EvalInputs in;
    in.params = {Constant::splat(Type::Vec3, 0.5), Constant::splat(Type::Vec3, 0.5), Constant::f(1000)};
    in.args = {{Type::Vec3, {0.6f, 0.8f, 2e-23f, 0}},
               {Type::Vec3, {-0.6f, -0.8f, 2.47e-23f, 0}},
               {Type::Vec3, {0, 0, 1, 0}}};
    const EvalResult r = evaluate(mod, in);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(std::isfinite(r.value.v[0])) << r.value.to_string();
    const Constant H =
        eval_pure_op(Op::Normalize, 0, Type::Vec3, std::array{Constant{Type::Vec3, {0, 0, 4.47e-23f, 0}}});
    EXPECT_EQ(H.v[2], 1.0);
}

TEST(NumericsMaterials, PlantedOverflowIsFlaggedAtItsLine) {
    const NumericsCheck c = check("planted_exp");
    ASSERT_FALSE(c.proven);
    ASSERT_FALSE(c.warnings.empty());
    EXPECT_EQ(line_of(material("planted_exp"), c.warnings[0].span), 4);
    EXPECT_NE(c.warnings[0].message.find("'exp' may overflow to Inf"), std::string::npos) << all_text(c);
    EXPECT_NE(all_text(c).find("k in [88.72"), std::string::npos) << all_text(c); // exp overflows past 88.72

    const NumericsCheck p = check("planted_product");
    ASSERT_FALSE(p.proven);
    EXPECT_EQ(line_of(material("planted_product"), p.warnings.at(0).span), 11);
    EXPECT_NE(p.warnings[0].message.find("'*' may overflow to Inf"), std::string::npos) << all_text(p);

    const NumericsCheck s = check("planted_surface"); // light colour 1e4 × gain up to 1e36
    ASSERT_FALSE(s.proven);
    EXPECT_EQ(line_of(material("planted_surface"), s.warnings.at(0).span), 29);
    EXPECT_NE(all_text(s).find("gain in ["), std::string::npos) << all_text(s);
}

TEST(NumericsMaterials, PlantedNegativeLobeIsFlagged) {
    const NumericsCheck c = check("planted_negative");
    ASSERT_FALSE(c.proven);
    ASSERT_EQ(c.warnings.size(), 1u) << all_text(c);
    EXPECT_EQ(line_of(material("planted_negative"), c.warnings[0].span), 21);
    EXPECT_NE(c.warnings[0].message.find("'-' may be negative"), std::string::npos) << all_text(c);
}

// ---- soundness against the reference evaluator ----

Constant v3(double x, double y, double z) {
    return {Type::Vec3, {x, y, z, 0}};
}
Constant rounded(const Constant& c) {
    return round_to(c, MathPolicy::Exact);
}
float fdot(const Constant& a, const Constant& b) { // sem::dot in float: what the IR computes
    const float x[3] = {float(a.v[0]), float(a.v[1]), float(a.v[2])},
                y[3] = {float(b.v[0]), float(b.v[1]), float(b.v[2])};
    return sem::dot(x, y, 3);
}
Constant neg(const Constant& a) {
    return v3(-a.v[0], -a.v[1], -a.v[2]);
}

struct Inputs {
    std::mt19937 rng{2024};
    double u() { return std::uniform_real_distribution<double>(0, 1)(rng); }
    Constant unit() {
        std::normal_distribution<double> n(0, 1);
        double x = n(rng), y = n(rng), z = n(rng), l = std::sqrt(x * x + y * y + z * z);
        return rounded(v3(x / l, y / l, z / l));
    }
    Constant in_plane(const Constant& N) { // a unit vector (nearly) perpendicular to N
        Constant t = unit();
        const double d = t.v[0] * N.v[0] + t.v[1] * N.v[1] + t.v[2] * N.v[2];
        double x = t.v[0] - d * N.v[0], y = t.v[1] - d * N.v[1], z = t.v[2] - d * N.v[2];
        const double l = std::sqrt(x * x + y * y + z * z);
        return rounded(v3(x / l, y / l, z / l));
    }
    double in(double lo, double hi, bool is_int) {
        const double r = u();
        double v = r < 0.1   ? lo
                   : r < 0.2 ? hi
                   : r < 0.5 ? lo + (hi - lo) * std::pow(u(), 6)
                             : lo + (hi - lo) * u();
        return is_int ? std::round(v) : static_cast<float>(v);
    }
    std::vector<Constant> params(const Module& m) {
        std::vector<Constant> out;
        for (const IrParam& p : m.params) {
            Constant c = p.def;
            if (p.lo && p.hi && p.type != Type::Bool)
                for (int k = 0; k < width(p.type); ++k)
                    c.v[k] = in(p.lo->v[0], p.hi->v[0], p.type == Type::Int);
            out.push_back(c);
        }
        return out;
    }
};

// Every instruction's value inside the range the analysis computed for it (and vectors within their
// length bound).
class Containment : public EvalObserver {
  public:
    Containment(const Function& entry, const NumericsResult& r) : entry_(entry), r_(r) {}
    void on_inst(const Function& fn, const Inst& inst, std::span<const Constant>,
                 const Constant* result) override {
        if (&fn != &entry_ || !inst.result || !result || !failure.empty()) return;
        const AbsVal& a = r_.values[inst.result];
        bool nan = false;
        double len = 0;
        for (int k = 0; k < width(result->type); ++k) {
            const double x = result->v[k];
            nan = nan || x != x;
            len += x * x;
            if (!a.c[k].contains(x)) fail(inst, *result, a);
        }
        if (is_vector(result->type) && !nan && std::sqrt(len) > a.len) fail(inst, *result, a);
    }
    std::string failure;

  private:
    void fail(const Inst& inst, const Constant& v, const AbsVal& a) {
        failure = std::string(op_name(inst.op)) + " %" + std::to_string(inst.result) + " = " + v.to_string() +
                  " outside " + range::to_string(a) + " (len " + std::to_string(a.len) + ")";
    }
    const Function& entry_;
    const NumericsResult& r_;
};

enum class Case { Lit, Below, AnyView };

// Shading inputs that satisfy the assumptions of `c`: N, V, L unit; Lit: N·L >= 0 and N·V >= 0;
// Below: N·L < 0 and N·V >= 0; AnyView: N·L >= 0, any V. Edge points first, then random ones.
EvalInputs shading(Inputs& g, const Module& m, Case c, int k) {
    EvalInputs in;
    in.params = g.params(m);
    Constant N = g.unit(), V = g.unit(), L = g.unit();
    switch (k % 8) { // edges: grazing light, L = V, L = -V in the tangent plane, mirror, normal incidence
    case 0: L = g.in_plane(N); break;
    case 1: L = V; break;
    case 2: N = v3(0, 0, 1), V = g.in_plane(N), V.v[2] = 0, L = neg(V); break;
    case 3:
        L = rounded(v3(2 * fdot(N, V) * N.v[0] - V.v[0], 2 * fdot(N, V) * N.v[1] - V.v[1],
                       2 * fdot(N, V) * N.v[2] - V.v[2]));
        break;
    case 4: L = N; break;
    case 5: V = N; break;
    case 6:
        N = v3(0, 0, 1), L = v3(0.6f, 0.8f, 2e-23f), V = v3(-0.6f, -0.8f, 2.47e-23f);
        break; // |L+V| ~ 1e-23
    default: break;
    }
    if (c != Case::AnyView && fdot(N, V) < 0) V = neg(V);
    if ((c == Case::Below) != (fdot(N, L) < 0)) L = neg(L);
    if (c == Case::Below && !(fdot(N, L) < 0)) L = neg(N);
    auto g_ = [](GlobalId id) { return static_cast<size_t>(id); };
    in.globals[g_(GlobalId::N)] = N;
    in.globals[g_(GlobalId::Ng)] = N;
    in.globals[g_(GlobalId::V)] = V;
    in.globals[g_(GlobalId::T)] = g.unit();
    in.globals[g_(GlobalId::B)] = g.unit();
    in.globals[g_(GlobalId::P)] = rounded(v3(g.u() * 20 - 10, g.u() * 20 - 10, g.u() * 20 - 10));
    in.globals[g_(GlobalId::UV)] = {Type::Vec2, {static_cast<float>(g.u()), static_cast<float>(g.u()), 0, 0}};
    in.globals[g_(GlobalId::Ambient)] =
        rounded(v3(g.in(0, 1e4, false), g.in(0, 1e4, false), g.in(0, 1e4, false)));
    in.globals[g_(GlobalId::Environment)] =
        rounded(v3(g.in(0, 1e4, false), g.in(0, 1e4, false), g.in(0, 1e4, false)));
    if (m.form == MaterialForm::Brdf) in.args = {L, V, N};
    if (k % 3 != 0) // one light, or none
        in.lights.push_back({L, rounded(v3(g.in(0, 1e4, false), g.in(0, 1e4, false), g.in(0, 1e4, false))),
                             Constant::f(k % 5 == 0 ? INFINITY : g.in(0, 100, false))});
    return in;
}

TEST(NumericsMaterials, EveryValueLiesInItsRange) {
    Inputs g;
    for (const Material& mat : all_materials()) {
        const Module m = library_module(mat.comp->lower(*mat.decl), nullptr);
        const Function& entry = m.functions[m.entry];
        for (Case c : {Case::Lit, Case::Below, Case::AnyView}) {
            if (c == Case::Below && m.form != MaterialForm::Brdf) continue;
            NumericsAssumptions a;
            a.params.resize(m.params.size());
            a.n_dot_v = c != Case::AnyView;
            if (m.form == MaterialForm::Brdf)
                a.n_dot_l = c == Case::Below ? NdotL::Negative : NdotL::NonNegative;
            const NumericsResult r = analyze_numerics(m, a);
            ASSERT_TRUE(r.analysed) << mat.name;
            for (int k = 0; k < 600; ++k) {
                const EvalInputs in = shading(g, m, c, k);
                Containment obs(entry, r);
                const EvalResult e = evaluate(m, in, m.math, &obs);
                ASSERT_TRUE(e.ok) << mat.name << ": " << e.error;
                ASSERT_TRUE(obs.failure.empty()) << mat.name << " (case " << static_cast<int>(c) << ", input "
                                                 << k << "): " << obs.failure;
                for (int j = 0; j < 3; ++j) ASSERT_TRUE(r.output.c[j].contains(e.value.v[j])) << mat.name;
            }
        }
    }
}

TEST(NumericsMaterials, NeverProvenWhereTheEvaluatorFindsAHazard) {
    Inputs g;
    int hazards = 0;
    for (const Material& mat : all_materials()) {
        const NumericsCheck chk = check_numerics(mat.comp->lower(*mat.decl), {});
        const Module m = library_module(mat.comp->lower(*mat.decl), nullptr);
        for (Case c : {Case::Lit, Case::Below}) {
            if (c == Case::Below && m.form != MaterialForm::Brdf) continue;
            for (int k = 0; k < 600; ++k) {
                const EvalResult e = evaluate(m, shading(g, m, c, k), m.math);
                ASSERT_TRUE(e.ok) << e.error;
                bool bad = false;
                for (int j = 0; j < 3; ++j)
                    bad = bad || !std::isfinite(e.value.v[j]) || (c == Case::Lit && e.value.v[j] < 0);
                hazards += bad;
                EXPECT_FALSE(bad && chk.proven)
                    << mat.name << " is proven, yet gives " << e.value.to_string();
                if (c == Case::Lit && chk.proven) {
                    for (int j = 0; j < 3; ++j)
                        EXPECT_TRUE(chk.output.c[j].contains(e.value.v[j])) << mat.name;
                }
            }
        }
    }
    EXPECT_GT(hazards, 0); // the planted materials and the grazing L ≈ -V input do reach them
}

} // namespace
} // namespace lobe
