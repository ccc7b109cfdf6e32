#include "lang/builtins.h"

#include <map>
#include <stdexcept>

namespace lobe {
namespace {

struct Table {
    std::vector<BuiltinOverload> all;
    std::map<std::string_view, std::vector<const BuiltinOverload*>, std::less<>> by_name;
    std::vector<std::string> names;
};

// Expands one signature string ("G(G,f)|...") into concrete overloads.
void expand(std::string_view name, Op op, std::string_view sigs, std::string_view doc,
            std::vector<BuiltinOverload>& out, bool has_out = false, Op out_op = Op::Const) {
    auto type_of = [](std::string_view t, Type g) {
        if (t == "G") return g;
        if (t == "J") return vector_of(Type::Int, width(g));
        if (t == "B") return vector_of(Type::Bool, width(g));
        if (t == "f") return Type::Float;
        if (t == "v3") return Type::Vec3;
        if (t == "i") return Type::Int;
        if (t == "b") return Type::Bool;
        throw std::logic_error("bad builtin signature type");
    };
    while (!sigs.empty()) {
        size_t bar = sigs.find('|');
        std::string_view sig = sigs.substr(0, bar);
        sigs = bar == std::string_view::npos ? std::string_view{} : sigs.substr(bar + 1);
        const bool vectors_only = !sig.empty() && sig[0] == '>';
        if (vectors_only) sig.remove_prefix(1);
        const bool generic = sig.find_first_of("GJB") != std::string_view::npos;
        for (int w = vectors_only ? 2 : 1; w <= (generic ? 4 : 1); ++w) {
            Type g = vec_type(w);
            size_t open = sig.find('(');
            BuiltinOverload b{name, op, type_of(sig.substr(0, open), g), {}, doc, has_out, out_op};
            std::string_view args = sig.substr(open + 1, sig.size() - open - 2);
            while (!args.empty()) {
                size_t comma = args.find(',');
                b.args.push_back(type_of(args.substr(0, comma), g));
                args = comma == std::string_view::npos ? std::string_view{} : args.substr(comma + 1);
            }
            // G(G,f) at G = float duplicates G(G,G): keep the first
            bool dup = false;
            for (const auto& o : out)
                if (o.name == b.name && o.args == b.args) dup = true;
            if (!dup) out.push_back(std::move(b));
        }
    }
}

const Table& table() {
    static const Table t = [] {
        Table t;
#define BUILTIN(name, op, sigs, doc) expand(name, Op::op, sigs, doc, t.all);
#define BUILTIN_OUT(name, op, out_op, sigs, doc) expand(name, Op::op, sigs, doc, t.all, true, Op::out_op);
#include "lang/builtins.def"
        for (const auto& b : t.all) {
            auto& v = t.by_name[b.name];
            if (v.empty()) t.names.emplace_back(b.name);
            v.push_back(&b);
        }
        return t;
    }();
    return t;
}

} // namespace

const std::vector<const BuiltinOverload*>& builtin_overloads(std::string_view name) {
    static const std::vector<const BuiltinOverload*> none;
    auto it = table().by_name.find(name);
    return it == table().by_name.end() ? none : it->second;
}

const BuiltinOverload& builtin(int index) {
    return table().all[index];
}
int builtin_index(const BuiltinOverload* b) {
    return static_cast<int>(b - table().all.data());
}
const std::vector<std::string>& builtin_names() {
    return table().names;
}

std::vector<ParamQual> builtin_quals(const BuiltinOverload& b) {
    std::vector<ParamQual> q(b.args.size(), ParamQual::In);
    if (b.has_out) q.back() = ParamQual::Out;
    return q;
}

std::string signature_text(std::string_view name, Type ret, const std::vector<Type>& args,
                           const std::vector<ParamQual>& quals) {
    std::string s = std::string(type_name(ret)) + " " + std::string(name) + "(";
    for (size_t i = 0; i < args.size(); ++i) {
        s += i ? ", " : "";
        if (i < quals.size() && copies_out(quals[i])) s += std::string(param_qual_name(quals[i])) + " ";
        s += std::string(type_name(args[i]));
    }
    return s + ")";
}

} // namespace lobe
