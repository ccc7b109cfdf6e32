// A small XML well-formedness checker for the SVG tests (no XML library among the project's packages):
// one root element, tags nested and matched, attributes name="value" (or '...') without a raw '<', no
// duplicate attribute, character and entity references valid, nothing but whitespace, comments and
// processing instructions outside the root. Returns "" or the first problem.
#pragma once

#include <cctype>
#include <set>
#include <string>
#include <vector>

namespace lobe::tradeoff::test {

inline std::string xml_problem(const std::string& s) {
    std::vector<std::string> open;
    bool root_seen = false;
    size_t i = 0;
    auto name_char = [](char c) {
        return std::isalnum((unsigned char)c) || c == '_' || c == '-' || c == '.' || c == ':';
    };
    auto check_refs = [](const std::string& t) -> std::string {
        for (size_t k = 0; k < t.size(); ++k) {
            if (t[k] == '<') return "raw '<' in text or attribute";
            if (t[k] != '&') continue;
            size_t e = t.find(';', k);
            if (e == std::string::npos) return "unterminated reference";
            std::string ref = t.substr(k + 1, e - k - 1);
            static const std::set<std::string> named = {"amp", "lt", "gt", "quot", "apos"};
            bool num = ref.size() > 1 && ref[0] == '#';
            if (!named.count(ref) && !num) return "unknown entity &" + ref + ";";
            k = e;
        }
        return "";
    };
    while (i < s.size()) {
        if (s[i] != '<') {
            size_t e = s.find('<', i);
            std::string text = s.substr(i, e == std::string::npos ? std::string::npos : e - i);
            if (open.empty() && text.find_first_not_of(" \t\r\n") != std::string::npos)
                return "text outside the root element";
            if (std::string p = check_refs(text); !p.empty()) return p;
            i = e == std::string::npos ? s.size() : e;
            continue;
        }
        if (s.compare(i, 4, "<!--") == 0) {
            size_t e = s.find("-->", i + 4);
            if (e == std::string::npos) return "unterminated comment";
            i = e + 3;
            continue;
        }
        if (s.compare(i, 2, "<?") == 0) {
            size_t e = s.find("?>", i + 2);
            if (e == std::string::npos) return "unterminated processing instruction";
            if (root_seen || !open.empty()) return "processing instruction after the root started";
            i = e + 2;
            continue;
        }
        bool closing = i + 1 < s.size() && s[i + 1] == '/';
        size_t k = i + (closing ? 2 : 1), n0 = k;
        while (k < s.size() && name_char(s[k])) ++k;
        std::string name = s.substr(n0, k - n0);
        if (name.empty() || std::isdigit((unsigned char)name[0]) || name[0] == '-')
            return "bad tag name at " + std::to_string(i);
        if (closing) {
            while (k < s.size() && std::isspace((unsigned char)s[k])) ++k;
            if (k >= s.size() || s[k] != '>') return "bad closing tag </" + name;
            if (open.empty() || open.back() != name) return "mismatched </" + name + ">";
            open.pop_back();
            i = k + 1;
            continue;
        }
        if (open.empty() && root_seen) return "second root element <" + name + ">";
        std::set<std::string> attrs;
        for (;;) {
            size_t ws = k;
            while (k < s.size() && std::isspace((unsigned char)s[k])) ++k;
            if (k >= s.size()) return "unterminated tag <" + name;
            if (s[k] == '>' || s.compare(k, 2, "/>") == 0) break;
            if (ws == k) return "no space before an attribute in <" + name;
            size_t a0 = k;
            while (k < s.size() && name_char(s[k])) ++k;
            std::string attr = s.substr(a0, k - a0);
            if (attr.empty()) return "bad attribute in <" + name;
            if (!attrs.insert(attr).second) return "duplicate attribute " + attr + " in <" + name;
            if (k >= s.size() || s[k] != '=') return "attribute " + attr + " without '='";
            ++k;
            if (k >= s.size() || (s[k] != '"' && s[k] != '\'')) return "unquoted attribute " + attr;
            char q = s[k];
            size_t e = s.find(q, k + 1);
            if (e == std::string::npos) return "unterminated attribute " + attr;
            if (std::string p = check_refs(s.substr(k + 1, e - k - 1)); !p.empty()) return p;
            k = e + 1;
        }
        root_seen = true;
        if (s[k] == '>') {
            open.push_back(name);
            i = k + 1;
        } else
            i = k + 2;
    }
    if (!open.empty()) return "unclosed <" + open.back() + ">";
    if (!root_seen) return "no root element";
    return "";
}

} // namespace lobe::tradeoff::test
