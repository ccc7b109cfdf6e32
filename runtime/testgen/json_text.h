// Numbers in the bundle's JSON (docs/testing.md, "Test bundles"): JSON has no NaN or infinity, so a
// non-finite value is the string "nan", "inf" or "-inf" wherever a number may stand. Floats are written
// with 9 significant digits (they read back exactly), doubles with 17.
#pragma once
#include <cmath>
#include <cstdio>
#include <string>

namespace lobe::testgen {

inline std::string json_number(double x, int digits) {
    if (std::isnan(x)) return "\"nan\"";
    if (std::isinf(x)) return x > 0 ? "\"inf\"" : "\"-inf\"";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    return buf;
}
inline std::string json_float(float x) {
    return json_number(double(x), 9);
}
inline std::string json_double(double x) {
    return json_number(x, 17);
}

// A JSON string literal (the generated names and reasons are ASCII; quotes, backslashes and control
// characters are escaped).
inline std::string json_string(const std::string& s) {
    std::string o = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\')
            o += '\\', o += c;
        else if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            o += buf;
        } else
            o += c;
    }
    return o + "\"";
}

} // namespace lobe::testgen
