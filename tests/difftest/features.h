// Which of the generator's language features a generated program uses (docs/testing.md, "What is
// generated"): counted over a run and printed, so the mix of frequencies is measured, not assumed;
// `--require-features` fails a run in which one of them never occurs.
#pragma once
#include <string>
#include <vector>

namespace lobe::difftest {

struct Feature {
    const char* name;
    bool (*used)(const std::string& source);
};

const std::vector<Feature>& features();

} // namespace lobe::difftest
