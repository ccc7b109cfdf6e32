// difftest: generates random lobe materials (generator.h), runs each on the reference evaluator (-O0 and
// -O2), the batched interpreter and, with --gl, llvmpipe, in every arithmetic policy, and reports every
// disagreement beyond docs/glsl.md's tolerances; a disagreement is reduced (reducer.h) and, with --keep
// DIR, written as a regression case. --replay DIR re-checks the cases of a folder. docs/testing.md.
//   difftest --seed S --count N [--points K] [--gl | --gl-every M] [--keep DIR] [--no-reduce]
//   difftest --print S          the program of seed S
//   difftest --replay DIR
#include "tests/difftest/backends.h"
#include "tests/difftest/features.h"
#include "lang/testgen/builtin_table.h"
#include "lang/testgen/generator.h"
#include "tests/difftest/gl_backend.h"
#include "tests/difftest/reducer.h"
#include "tests/difftest/regression.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <string>

using namespace lobe;
using namespace lobe::difftest;

namespace {

struct Args {
    uint64_t seed = 1;
    long long count = 100;
    int points = 16;
    int gl_every = 0; // 0: no GL; 1: every program; M: every M-th
    std::string keep, replay;
    bool reduce = true, verbose = false, print = false, require_features = false;
    double min_acceptance = 1.0;
};

void usage() {
    std::fprintf(
        stderr,
        "usage: difftest [--seed S] [--count N] [--points K] [--gl | --gl-every M] [--keep DIR]\n"
        "                [--no-reduce] [--min-acceptance F] [--require-features] [--verbose] | --print S | "
        "--replay DIR\n");
    std::exit(2);
}

Args parse(int argc, char** argv) {
    Args a;
    for (int i = 1; i < argc; ++i) {
        const std::string k = argv[i];
        auto next = [&]() -> const char* {
            if (i + 1 >= argc) usage();
            return argv[++i];
        };
        if (k == "--seed")
            a.seed = std::strtoull(next(), nullptr, 10);
        else if (k == "--count")
            a.count = std::atoll(next());
        else if (k == "--points")
            a.points = std::atoi(next());
        else if (k == "--gl")
            a.gl_every = 1;
        else if (k == "--gl-every")
            a.gl_every = std::atoi(next());
        else if (k == "--keep")
            a.keep = next();
        else if (k == "--replay")
            a.replay = next();
        else if (k == "--no-reduce")
            a.reduce = false;
        else if (k == "--min-acceptance")
            a.min_acceptance = std::atof(next());
        else if (k == "--require-features")
            a.require_features = true;
        else if (k == "--verbose")
            a.verbose = true;
        else if (k == "--print")
            a.print = true, a.seed = std::strtoull(next(), nullptr, 10);
        else
            usage();
    }
    if (a.count < 0 || a.points < 1 || a.gl_every < 0) usage();
    return a;
}

int replay(const std::string& dir, bool gl) {
    int files = 0, failed = 0;
    std::vector<std::filesystem::path> paths;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.path().extension() == ".lobe") paths.push_back(e.path());
    std::sort(paths.begin(), paths.end());
    for (const auto& path : paths) {
        ++files;
        Regression r;
        std::string err;
        if (!read_regression(path.string(), &r, &err)) {
            std::printf("FAIL %s\n", err.c_str());
            ++failed;
            continue;
        }
        Checks checks;
        checks.gl = gl && r.header.find("gl ") != std::string::npos;
        checks.mask_llvmpipe_bugs = false; // a case is exact about what it expects
        const Outcome o = run_program(r.source, r.points, checks);
        const bool disagrees = !o.findings.empty();
        if (!o.accepted) {
            std::printf("FAIL %s: sema rejects it\n%s", path.string().c_str(), o.diagnostics.c_str());
            ++failed;
        } else if (disagrees != r.expect_disagree) {
            ++failed;
            std::printf("FAIL %s: expected to %s, but it %s\n", path.string().c_str(),
                        r.expect_disagree ? "disagree (a known bug)" : "agree",
                        disagrees ? "disagrees" : "agrees (fixed? say '// expect: agree')");
            for (const Finding& f : o.findings)
                std::printf("  %s (%s): %s\n", f.check.c_str(), f.policy.c_str(), f.detail.c_str());
        } else {
            std::printf("ok   %s%s\n", path.filename().string().c_str(),
                        r.expect_disagree ? " (known disagreement)" : "");
            for (const Finding& f : o.findings)
                std::printf("  %s (%s): %s\n", f.check.c_str(), f.policy.c_str(), f.detail.c_str());
        }
    }
    std::printf("difftest replay: %d cases, %d failed\n", files, failed);
    return failed ? 1 : 0;
}

} // namespace

int main(int argc, char** argv) {
    const Args a = parse(argc, argv);
    if (a.print) {
        std::printf("%s\n", render(generate(a.seed)).c_str());
        return 0;
    }
    bool gl = a.gl_every > 0;
    if (gl && !gl_available()) {
        std::fprintf(stderr, "difftest: no llvmpipe context; the GL share is skipped\n");
        gl = false;
    }
    if (!a.replay.empty()) return replay(a.replay, gl);
    const auto t0 = std::chrono::steady_clock::now();
    long long accepted = 0, points = 0, comparisons = 0, gl_programs = 0, gl_points = 0, gl_exempt = 0,
              bad = 0;
    std::set<std::string> covered;
    std::map<std::string, long long> exempt_why;
    std::vector<long long> feature_programs(features().size(), 0);
    for (long long n = 0; n < a.count; ++n) {
        const uint64_t seed = a.seed + uint64_t(n);
        const Node tree = generate(seed);
        const std::string source = render(tree);
        Checks checks;
        checks.gl = gl && n % a.gl_every == 0;
        const std::vector<Point> pts = make_points(seed, a.points);
        const Outcome o = run_program(source, pts, checks);
        if (!o.accepted) {
            std::printf("seed %llu: REJECTED by sema (a generator bug)\n%s\n%s\n", (unsigned long long)seed,
                        o.diagnostics.c_str(), a.verbose ? source.c_str() : "");
            continue;
        }
        ++accepted;
        for (const std::string& b : builtins_used(source)) covered.insert(b);
        for (size_t k = 0; k < features().size(); ++k) feature_programs[k] += features()[k].used(source);
        points += o.points;
        comparisons += o.comparisons;
        gl_programs += checks.gl;
        gl_points += o.gl_points;
        gl_exempt += o.gl_exempt;
        for (const auto& [why, n] : o.gl_exempt_why) exempt_why[why] += n;
        if (o.findings.empty()) continue;
        ++bad;
        const Finding f = o.findings.front();
        std::printf("seed %llu: %zu disagreement(s); first: %s (%s) at point %d: %s\n",
                    (unsigned long long)seed, o.findings.size(), f.check.c_str(), f.policy.c_str(), f.point,
                    f.detail.c_str());
        if (f.point >= 0) std::printf("  point: %s\n", describe(pts[size_t(f.point)]).c_str());
        if (!a.reduce || f.point < 0) {
            std::printf("%s\n", source.c_str());
            continue;
        }
        const std::vector<Point>& one = pts; // all of them: a lane's value may depend on its batch
        Checks focus;
        focus.mask_llvmpipe_bugs = false;
        focus.cpu = !f.check.starts_with("gl");
        focus.gl = !focus.cpu;
        for (MathPolicy p : {MathPolicy::Exact, MathPolicy::Fast, MathPolicy::Double})
            if (policy_name(p) == f.policy) focus.policies = 1u << unsigned(p);
        ReduceStats rs;
        const Node small = reduce(
            tree,
            [&](const std::string& s) {
                const Outcome r = run_program(s, one, focus);
                for (const Finding& g : r.findings)
                    if (g.check == f.check) return true;
                return false;
            },
            3000, &rs);
        const std::string reduced = render(small);
        const Outcome ro = run_program(reduced, one, focus);
        const Finding rf = ro.findings.empty() ? f : ro.findings.front();
        std::printf("  reduced %d -> %d nodes in %d tries:\n%s\n  %s\n", rs.nodes_before, rs.nodes_after,
                    rs.tries, reduced.c_str(), rf.detail.c_str());
        if (!a.keep.empty())
            std::printf("  wrote %s\n", write_regression(a.keep, seed, rf, one, reduced).c_str());
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double rate = a.count ? double(accepted) / double(a.count) : 1.0;
    std::printf("difftest: seeds %llu..%llu: %lld programs, %lld accepted by sema (%.1f%%), %lld points, "
                "%lld comparisons, GL: %lld programs, %lld points (%lld exempt), %lld programs disagree; "
                "builtins covered %zu/%zu; %.1f s (%.1f programs/s)\n",
                (unsigned long long)a.seed, (unsigned long long)(a.seed + uint64_t(a.count) - 1), a.count,
                accepted, 100.0 * rate, points, comparisons, gl_programs, gl_points, gl_exempt, bad,
                covered.size(), builtin_names().size(), secs, secs > 0 ? double(a.count) / secs : 0.0);
    if (!exempt_why.empty()) {
        std::printf("difftest: GL points exempt by rule:");
        for (const auto& [why, n] : exempt_why) std::printf(" %s %lld;", why.c_str(), n);
        std::printf("\n");
    }
    bool missing = false;
    std::printf("difftest: programs using:");
    for (size_t k = 0; k < features().size(); ++k) {
        std::printf(" %s %.1f%%;", features()[k].name,
                    accepted ? 100.0 * double(feature_programs[k]) / double(accepted) : 0.0);
        missing = missing || feature_programs[k] == 0;
    }
    std::printf("\n");
    if (missing && a.require_features)
        std::printf("difftest: a feature was never generated (--require-features)\n");
    return bad || rate < a.min_acceptance || (missing && a.require_features) ? 1 : 0;
}
