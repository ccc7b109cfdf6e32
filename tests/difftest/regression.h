// Regression cases of the differential test: a reduced program and the point where the back ends
// disagreed, as one .lobe file under tests/difftest/regressions/ (the header is a comment, so the file
// stays valid lobe):
//   // difftest regression: seed 123, interp -O2 vs eval (fast)
//   // detail: interpreter (...), evaluator (...)
//   // point: 0x1p+0 ... (P, N, V, uv: 11 hex floats, exact; one line per point, in batch order)
//   // expect: agree            (or "disagree": a known bug, reported; the replay then checks it persists)
//   material g { ... }
#pragma once
#include <span>
#include <string>
#include <vector>

#include "tests/difftest/backends.h"

namespace lobe::difftest {

struct Regression {
    std::string file;
    std::string header; // the first line after "difftest regression: "
    std::string detail;
    std::vector<Point> points;
    bool expect_disagree = false;
    std::string source; // the whole file
};

std::string write_regression(const std::string& dir, uint64_t seed, const Finding& f,
                             std::span<const Point> points,
                             const std::string& source); // returns the path
bool read_regression(const std::string& path, Regression* r, std::string* error);
std::string point_hex(const Point& p);

} // namespace lobe::difftest
