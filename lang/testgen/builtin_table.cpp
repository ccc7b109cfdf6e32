#include "lang/testgen/builtin_table.h"

#include <cctype>
#include <set>

namespace lobe::testgen {
namespace {

Ty code_type(const std::string& c, Ty g) {
    if (c == "G") return g;
    if (c == "f") return Ty::Float;
    if (c == "v3") return Ty::Vec3;
    if (c == "i") return Ty::Int;
    if (c == "b") return Ty::Bool;
    return Ty::Void; // J, B and vectors-only signatures ('>'): see below
}

// The generator has no ivecN or bvecN, and keeps the programs it made before they came: of the J and B
// forms it takes ldexp's exponent and isnan/isinf's result at G = float (the forms that existed), not
// the int overloads of abs, min, ... nor mix with a bool selector.
Ty sig_type(const std::string& c, Ty g, bool is_result, bool has_g) {
    if (g == Ty::Float && has_g && c == "J" && !is_result) return Ty::Int;
    if (g == Ty::Float && has_g && c == "B" && is_result) return Ty::Bool;
    return code_type(c, g);
}

} // namespace

// Every signature of lang/builtins.def, for each G.
const std::vector<Callable>& builtin_table() {
    static const std::vector<Callable> table = [] {
        struct Row {
            const char* name;
            const char* sigs;
        };
        static const Row rows[] = {
#define BUILTIN(name, op, sigs, doc) {name, sigs},
#include "lang/builtins.def"
        };
        std::vector<Callable> out;
        std::set<std::string> seen; // G(G,G) and G(G,f) coincide for G = float
        for (const Row& r : rows) {
            std::string all = r.sigs;
            for (size_t at = 0; at <= all.size();) {
                size_t bar = all.find('|', at);
                if (bar == std::string::npos) bar = all.size();
                const std::string sig = all.substr(at, bar - at);
                at = bar + 1;
                const size_t open = sig.find('(');
                const std::string ret = sig.substr(0, open);
                std::vector<std::string> args;
                std::string cur;
                for (size_t i = open + 1; i < sig.size(); ++i) {
                    if (sig[i] == ',' || sig[i] == ')') {
                        if (!cur.empty()) args.push_back(cur);
                        cur.clear();
                    } else {
                        cur += sig[i];
                    }
                }
                const bool generic = sig.find_first_of("GJB") != std::string::npos;
                for (Ty g : {Ty::Float, Ty::Vec2, Ty::Vec3, Ty::Vec4}) {
                    const bool has_g = sig.find('G') != std::string::npos;
                    Callable c{r.name, sig_type(ret, g, true, has_g), {}};
                    std::string key = std::string(r.name) + ty_name(c.ret);
                    for (const std::string& a : args) {
                        c.args.push_back(sig_type(a, g, false, has_g));
                        key += std::string(",") + ty_name(c.args.back());
                    }
                    bool typed = c.ret != Ty::Void;
                    for (Ty t : c.args) typed = typed && t != Ty::Void;
                    if (typed && seen.insert(key).second) out.push_back(c);
                    if (!generic) break;
                }
            }
        }
        return out;
    }();
    return table;
}

const std::vector<std::string>& builtin_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        std::set<std::string> seen;
        for (const Callable& c : builtin_table())
            if (seen.insert(c.name).second) out.push_back(c.name);
        return out;
    }();
    return names;
}

std::vector<std::string> builtins_used(const std::string& source) {
    std::vector<std::string> out;
    for (const std::string& n : builtin_names()) {
        const std::string call = n + "(";
        for (size_t at = source.find(call); at != std::string::npos; at = source.find(call, at + 1)) {
            const char before = at ? source[at - 1] : ' ';
            if (!std::isalnum(static_cast<unsigned char>(before)) && before != '_') {
                out.push_back(n);
                break;
            }
        }
    }
    return out;
}

} // namespace lobe::testgen
