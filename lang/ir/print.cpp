#include "lang/ir/print.h"

#include <map>
#include <set>
#include <sstream>

namespace lobe {
namespace {

const char* kGlobalNames[] = {
#define GLOBAL(id, name, type, surface_only, doc) name,
#include "lang/globals.def"
};
const char* kLightFieldNames[] = {
#define LIGHT_FIELD(id, name, type, doc) name,
#include "lang/globals.def"
};

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

class Printer {
  public:
    Printer(const Module& m, const Function& f) : m_(m), f_(f) {}

    std::string run() {
        ids_.assign(f_.values.size(), 0);
        out_ << "func @" << f_.name << "(";
        for (size_t k = 0; k < f_.arg_count(); ++k) {
            ValueId v = static_cast<ValueId>(k + 1);
            ids_[v] = ++next_;
            out_ << (k ? ", " : "") << "%" << ids_[v] << ": " << type_name(f_.type_of(v)) << " "
                 << f_.arg_names[k];
        }
        out_ << ") -> " << type_name(f_.ret) << " {\n";
        std::set<std::string> used;
        for (const auto& v : f_.vars) {
            std::string n = "$" + v.name;
            for (int k = 2; used.count(n); ++k) n = "$" + v.name + "." + std::to_string(k);
            used.insert(n);
            var_names_.push_back(n);
            out_ << "  var " << n << ": " << type_name(v.type) << "\n";
        }
        region(f_.body, 1);
        out_ << "}\n";
        return out_.str();
    }

  private:
    std::string val(ValueId v) {
        if (v >= ids_.size() || ids_[v] == 0) return "%?" + std::to_string(v);
        return "%" + std::to_string(ids_[v]);
    }
    std::string var(int k) const {
        return k >= 0 && k < static_cast<int>(var_names_.size()) ? var_names_[k] : "$?" + std::to_string(k);
    }
    std::string func_name(int k) const {
        return k >= 0 && k < static_cast<int>(m_.functions.size()) ? "@" + m_.functions[k].name : "@?";
    }

    void region(const Region& r, int depth) {
        for (const auto& i : r.insts) inst(i, depth);
    }

    void inst(const Inst& i, int depth) {
        std::string pad(2 * depth, ' ');
        out_ << pad;
        if (i.result) {
            ids_[i.result] = ++next_;
            out_ << val(i.result) << ": " << type_name(i.type) << " = ";
        }
        out_ << op_name(i.op);
        std::string imm;
        switch (i.op) {
        case Op::Const: imm = i.konst.to_string(); break;
        case Op::Param:
            imm = i.imm >= 0 && i.imm < static_cast<int>(m_.params.size()) ? m_.params[i.imm].name : "?";
            break;
        case Op::Global: imm = kGlobalNames[i.imm]; break;
        case Op::LightField: imm = kLightFieldNames[i.imm]; break;
        case Op::Load:
        case Op::Store: imm = var(i.imm); break;
        case Op::LoadGlobalVar:
        case Op::StoreGlobalVar:
            imm = i.imm >= 0 && i.imm < static_cast<int>(m_.global_vars.size())
                      ? "$$" + m_.global_vars[i.imm].name
                      : "?";
            break;
        case Op::Call: imm = func_name(i.imm); break;
        case Op::Swizzle:
        case Op::Insert: imm = "." + swizzle_text(i.imm); break;
        case Op::Loop: imm = "max " + std::to_string(i.imm); break;
        default: break;
        }
        bool first = true;
        if (!imm.empty()) out_ << " " << imm, first = false;
        for (ValueId a : i.args) {
            out_ << (first ? " " : ", ") << val(a);
            first = false;
        }
        if (i.regions.empty()) {
            out_ << "\n";
            return;
        }
        out_ << " {\n";
        region(i.regions[0], depth + 1);
        if (i.op == Op::If && !i.regions[1].insts.empty()) {
            out_ << pad << "} else {\n";
            region(i.regions[1], depth + 1);
        } else if (i.op == Op::Loop && !i.regions[1].insts.empty()) {
            out_ << pad << "} latch {\n";
            region(i.regions[1], depth + 1);
        }
        out_ << pad << "}\n";
    }

    const Module& m_;
    const Function& f_;
    std::ostringstream out_;
    std::vector<uint32_t> ids_;
    uint32_t next_ = 0;
    std::vector<std::string> var_names_;
};

} // namespace

std::string print_function(const Module& m, const Function& f) {
    return Printer(m, f).run();
}

std::string print_module(const Module& m) {
    std::ostringstream out;
    out << "material " << m.material << " (" << (m.form == MaterialForm::Brdf ? "brdf" : "surface")
        << " form, entry @" << m.functions[m.entry].name;
    if (m.sample_fn >= 0 && m.pdf_fn >= 0)
        out << ", sampling @" << m.functions[m.sample_fn].name << " @" << m.functions[m.pdf_fn].name;
    out << ")\n";
    for (const auto& p : m.params) {
        out << "param " << p.name << ": " << type_name(p.type) << " = " << p.def.to_string();
        if (p.lo && p.hi) out << " in [" << p.lo->to_string() << ", " << p.hi->to_string() << "]";
        if (!p.doc.empty()) out << " " << quoted(p.doc);
        out << "\n";
    }
    for (size_t k = 0; k < m.functions.size(); ++k) {
        out << "\n";
        out << print_function(m, m.functions[k]);
    }
    return out.str();
}

} // namespace lobe
