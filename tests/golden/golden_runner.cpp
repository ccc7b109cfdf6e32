// Golden test runner: each test is a lobe source file that carries its own expectations.
//
//   // RUN: ir %s --passes inline,fold        (optional; default: check %s)
//   ... source ...
//   // ---- expected (golden_runner --update rewrites this block) ----
//   // exit: 1
//   // <every line the command printed on stdout and stderr>
//
// The command runs in the file's folder with %s replaced by the file's name, so diagnostics read
// `name.lobe:3:12: error: ...`. `%t` is a fresh temporary folder for the files a command writes
// (removed afterwards; printed back as `%t`, so expectations do not name it). With --update the block is
// regenerated from the actual output (never edit expectations by hand: rerun, then review the diff).
#include <stdlib.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

static const std::string kMarker = "// ---- expected (golden_runner --update rewrites this block) ----";

static std::string rstrip(std::string s) {
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.pop_back();
    return s;
}

static std::vector<std::string> split_lines(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream ss(text);
    for (std::string line; std::getline(ss, line);) out.push_back(rstrip(line));
    while (!out.empty() && out.back().empty()) out.pop_back();
    return out;
}

static std::string shell_quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

struct Result {
    int exit = 0;
    std::vector<std::string> lines;
};

static Result run(const std::string& lobe, const fs::path& file, const std::string& args) {
    std::string cmd = "cd " + shell_quote(file.parent_path().string()) + " && NO_COLOR=1 " +
                      shell_quote(lobe) + " " + args + " 2>&1";
    Result r;
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return {127, {"golden_runner: cannot run " + cmd}};
    std::string out;
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    int status = pclose(p);
    r.exit = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.lines = split_lines(out);
    return r;
}

static int one(const std::string& lobe, const fs::path& file, bool update) {
    std::ifstream in(file);
    if (!in) {
        std::cerr << file << ": cannot read\n";
        return 1;
    }
    std::vector<std::string> src;
    for (std::string line; std::getline(in, line);) src.push_back(line);
    std::string args = "check %s";
    size_t marker = src.size();
    for (size_t k = 0; k < src.size(); ++k) {
        if (src[k].rfind("// RUN: ", 0) == 0 && args == "check %s") args = src[k].substr(8);
        if (rstrip(src[k]) == kMarker) {
            marker = k;
            break;
        }
    }
    for (size_t at; (at = args.find("%s")) != std::string::npos;)
        args.replace(at, 2, shell_quote(file.filename().string()));
    std::string tmp;
    if (args.find("%t") != std::string::npos) {
        char templ[] = "/tmp/lobe_golden_XXXXXX";
        if (!mkdtemp(templ)) {
            std::cerr << file.string() << ": cannot create a temporary folder\n";
            return 1;
        }
        tmp = templ;
        for (size_t at; (at = args.find("%t")) != std::string::npos;) args.replace(at, 2, tmp);
    }
    Result r = run(lobe, file, args);
    if (!tmp.empty()) {
        std::error_code ec;
        fs::remove_all(tmp, ec);
        for (std::string& l : r.lines)
            for (size_t at; (at = l.find(tmp)) != std::string::npos;) l.replace(at, tmp.size(), "%t");
    }
    std::vector<std::string> actual = {"// exit: " + std::to_string(r.exit)};
    for (const auto& l : r.lines) actual.push_back(rstrip(l.empty() ? "//" : "// " + l));

    if (update) {
        std::ofstream outf(file, std::ios::trunc);
        size_t end = marker;
        while (end > 0 && rstrip(src[end - 1]).empty()) --end;
        for (size_t k = 0; k < end; ++k) outf << src[k] << "\n";
        outf << "\n" << kMarker << "\n";
        for (const auto& l : actual) outf << l << "\n";
        std::cout << "updated " << file.string() << "\n";
        return 0;
    }
    if (marker == src.size()) {
        std::cerr << file.string()
                  << ": no expectation block; run golden_runner --update and review the result\n";
        return 1;
    }
    std::vector<std::string> expected;
    for (size_t k = marker + 1; k < src.size(); ++k) expected.push_back(rstrip(src[k]));
    while (!expected.empty() && expected.back().empty()) expected.pop_back();
    if (expected == actual) return 0;
    std::cerr << file.string() << ": output differs from the expectation (- expected, + actual):\n";
    size_t n = std::max(expected.size(), actual.size());
    for (size_t k = 0; k < n; ++k) {
        const std::string* e = k < expected.size() ? &expected[k] : nullptr;
        const std::string* a = k < actual.size() ? &actual[k] : nullptr;
        if (e && a && *e == *a)
            std::cerr << "  " << *e << "\n";
        else {
            if (e) std::cerr << "- " << *e << "\n";
            if (a) std::cerr << "+ " << *a << "\n";
        }
    }
    return 1;
}

int main(int argc, char** argv) {
    std::string lobe;
    bool update = false;
    std::vector<fs::path> files;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--update")
            update = true;
        else if (a == "--lobe" && i + 1 < argc)
            lobe = fs::absolute(argv[++i]).string();
        else if (fs::is_directory(a)) {
            for (const auto& e : fs::recursive_directory_iterator(a))
                if (e.path().extension() == ".lobe") files.push_back(fs::absolute(e.path()));
        } else
            files.push_back(fs::absolute(a));
    }
    if (lobe.empty() || files.empty()) {
        std::cerr << "usage: golden_runner --lobe PATH [--update] FILE|DIR...\n";
        return 2;
    }
    std::sort(files.begin(), files.end());
    int failed = 0;
    for (const auto& f : files) failed += one(lobe, f, update);
    if (update)
        std::cout << files.size() << " updated; review them with `git diff`\n";
    else if (files.size() > 1)
        std::cout << files.size() - failed << " passed, " << failed << " failed\n";
    return failed ? 1 : 0;
}
