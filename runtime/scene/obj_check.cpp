#include "runtime/scene/obj_check.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

#include "runtime/scene/scene_error.h"

namespace lobe {
namespace {

bool is_space(char c) {
    return c == ' ' || c == '\t';
}

struct LineScanner {
    std::string_view line;
    size_t at = 0;
    // The next whitespace-separated token, "" at the end (or at a comment unless `comments` is false).
    std::string_view next(bool comments = true) {
        while (at < line.size() && is_space(line[at])) ++at;
        if (at >= line.size() || (comments && line[at] == '#')) return {};
        const size_t start = at;
        while (at < line.size() && !is_space(line[at])) ++at;
        return line.substr(start, at - start);
    }
    size_t column_of(std::string_view token) const { return size_t(token.data() - line.data()) + 1; }
};

} // namespace

// Calls f(line, line number) for each line.
template <class F> void for_each_line(std::string_view text, F&& f) {
    size_t line_no = 0;
    for (size_t pos = 0; pos <= text.size();) {
        size_t end = pos;
        while (end < text.size() && text[end] != '\n' && text[end] != '\r') ++end;
        f(text.substr(pos, end - pos), ++line_no);
        if (end >= text.size()) break;
        pos = end + (text[end] == '\r' && end + 1 < text.size() && text[end + 1] == '\n' ? 2 : 1);
    }
}

void check_obj_text(std::string_view text, const std::filesystem::path& path) {
    // positive indices may name elements defined further down; negative ones count back from here
    long long totals[3] = {0, 0, 0}, counts[3] = {0, 0, 0}; // v, vt, vn
    for_each_line(text, [&](std::string_view line, size_t) {
        LineScanner s{line};
        const std::string_view kw = s.next();
        if (kw == "v" || kw == "vt" || kw == "vn") ++totals[kw == "v" ? 0 : kw == "vt" ? 1 : 2];
    });
    for_each_line(text, [&](std::string_view line, size_t line_no) {
        LineScanner s{line};
        auto fail = [&](std::string_view token, const std::string& what) {
            throw SceneError(path.string() + ":" + std::to_string(line_no) + ":" +
                             std::to_string(s.column_of(token)) + ": error: " + what);
        };
        const std::string_view kw = s.next();
        if (kw == "v" || kw == "vt" || kw == "vn") {
            ++counts[kw == "v" ? 0 : kw == "vt" ? 1 : 2];
            // tinyobjloader reads the coordinates lobe uses (x y z; u; x y z) whatever they are: a
            // '#' there is no comment to it but a number that fails to parse and reads as 0, and a
            // missing one reads as 0 too, silently
            const int needed = kw == "vt" ? 1 : 3;
            for (int read = 0;; ++read) {
                const std::string_view t = s.next(read >= needed);
                if (t.empty()) {
                    if (read < needed)
                        fail(line.substr(line.size()), "'" + std::string(kw) + "' has " +
                                                           std::to_string(read) + " coordinates, needs " +
                                                           std::to_string(needed));
                    break;
                }
                if (t[0] == '#')
                    fail(t, "a comment where '" + std::string(kw) + "' needs coordinate " +
                                std::to_string(read + 1) + " of " + std::to_string(needed));
                const std::string token(t);
                char* stop = nullptr;
                errno = 0;
                const double x = std::strtod(token.c_str(), &stop);
                // (strtod reads hexadecimal floats, which OBJ has not and tinyobjloader reads otherwise)
                if (stop != token.c_str() + token.size() || token.find_first_of("xX") != std::string::npos)
                    fail(t, "'" + token + "' is not a number (in '" + std::string(kw) + "')");
                if (!std::isfinite(x) || !std::isfinite(static_cast<float>(x)))
                    fail(t,
                         "vertex data '" + token + "' is not a finite float (in '" + std::string(kw) + "')");
            }
        } else if (kw == "f" || kw == "l" || kw == "p") {
            for (std::string_view t = s.next(); !t.empty(); t = s.next()) {
                // i, i/j, i//k, i/j/k: position, texture coordinate, normal
                size_t field = 0, start = 0;
                for (size_t k = 0; k <= t.size(); ++k) {
                    if (k < t.size() && t[k] != '/') continue;
                    const std::string part(t.substr(start, k - start));
                    if (!part.empty()) {
                        if (field > 2)
                            fail(t, "face vertex '" + std::string(t) + "' has more than three indices");
                        char* stop = nullptr;
                        errno = 0;
                        const long long i = std::strtoll(part.c_str(), &stop, 10);
                        static const char* kWhat[] = {"vertex", "texture coordinate", "normal"};
                        static const char* kPlural[] = {"vertices", "texture coordinates", "normals"};
                        if (stop != part.c_str() + part.size() || errno == ERANGE)
                            fail(t, "'" + part + "' is not an index");
                        if (i == 0 || i > totals[field])
                            fail(t, std::string(kWhat[field]) + " index " + part + " is outside 1.." +
                                        std::to_string(totals[field]) + " (the file defines " +
                                        std::to_string(totals[field]) + " " + kPlural[field] + ")");
                        if (i < -counts[field])
                            fail(t, std::string(kWhat[field]) + " index " + part + " reaches back past the " +
                                        std::to_string(counts[field]) + " " + kPlural[field] +
                                        " defined so far");
                    }
                    ++field;
                    start = k + 1;
                }
            }
        }
    });
}

} // namespace lobe
