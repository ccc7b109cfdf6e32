#include "tests/difftest/regression.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace lobe::difftest {

std::string point_hex(const Point& p) {
    std::string s;
    char buf[32];
    for (float x :
         {p.P[0], p.P[1], p.P[2], p.N[0], p.N[1], p.N[2], p.V[0], p.V[1], p.V[2], p.uv[0], p.uv[1]}) {
        std::snprintf(buf, sizeof buf, "%s%a", s.empty() ? "" : " ", double(x));
        s += buf;
    }
    return s;
}

std::string write_regression(const std::string& dir, uint64_t seed, const Finding& f,
                             std::span<const Point> points, const std::string& source) {
    std::filesystem::create_directories(dir);
    std::string name = f.check;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    const std::string path = dir + "/seed" + std::to_string(seed) + "_" + name + "_" + f.policy + ".lobe";
    std::ofstream out(path);
    out << "// difftest regression: seed " << seed << ", " << f.check << " (" << f.policy << ")\n"
        << "// detail: " << f.detail << "\n"
        << "// at point " << f.point << " of " << points.size() << "\n";
    for (const Point& p : points) out << "// point: " << point_hex(p) << "\n";
    out << "// expect: disagree\n" << source << "\n";
    return path;
}

bool read_regression(const std::string& path, Regression* r, std::string* error) {
    std::ifstream in(path);
    if (!in) return *error = "cannot read " + path, false;
    std::stringstream all;
    all << in.rdbuf();
    r->file = path;
    r->source = all.str();
    std::istringstream lines(r->source);
    bool expect = false;
    for (std::string line; std::getline(lines, line);) {
        auto value = [&](const char* key) -> const char* {
            const std::string k = std::string("// ") + key;
            return line.starts_with(k) ? line.c_str() + k.size() : nullptr;
        };
        if (const char* v = value("difftest regression: ")) r->header = v;
        if (const char* v = value("detail: ")) r->detail = v;
        if (const char* v = value("expect: ")) {
            expect = true;
            r->expect_disagree = std::string(v).starts_with("disagree");
        }
        if (const char* v = value("point: ")) {
            std::istringstream vs(v);
            std::vector<float> xs;
            for (std::string t; vs >> t;) xs.push_back(std::strtof(t.c_str(), nullptr));
            if (xs.size() != 11) return *error = path + ": a point needs 11 values", false;
            Point p;
            std::copy(xs.begin(), xs.begin() + 3, p.P);
            std::copy(xs.begin() + 3, xs.begin() + 6, p.N);
            std::copy(xs.begin() + 6, xs.begin() + 9, p.V);
            std::copy(xs.begin() + 9, xs.end(), p.uv);
            r->points.push_back(p);
        }
    }
    if (r->points.empty() || !expect)
        return *error = path + ": needs '// point:' and '// expect:' lines", false;
    return true;
}

} // namespace lobe::difftest
