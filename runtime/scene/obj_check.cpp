#include "runtime/scene/obj_check.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <thread>

#include "runtime/raster/parallel.h"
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

// A token as a NUL-terminated string for strtod / strtoll, on the stack when it is short (most are):
// one std::string per number was a tenth of the check's time on a large file.
class CString {
  public:
    explicit CString(std::string_view t) {
        if (t.size() < sizeof small_) {
            std::memcpy(small_, t.data(), t.size());
            small_[t.size()] = '\0';
            p_ = small_;
        } else {
            large_.assign(t);
            p_ = large_.c_str();
        }
        end_ = p_ + t.size();
    }
    const char* c_str() const { return p_; }
    const char* end() const { return end_; }

  private:
    char small_[64];
    std::string large_;
    const char* p_;
    const char* end_;
};

// strtod's reading of the whole token: false where it stops early. std::from_chars (libstdc++'s
// fast_float, several times faster) gives strtod's value wherever it reads the whole token; what it
// reads otherwise or not at all ('+1', hexadecimal, overflow) goes to strtod itself.
bool read_double(std::string_view t, double& x) {
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), x);
    if (ec == std::errc() && end == t.data() + t.size()) return true;
    const CString token(t);
    char* stop = nullptr;
    x = std::strtod(token.c_str(), &stop);
    return stop == token.end();
}

// strtoll's reading of the whole token in base 10, false where it stops early or overflows; the
// same split between std::from_chars and strtoll.
bool read_index(std::string_view t, long long& i) {
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), i);
    if (ec == std::errc() && end == t.data() + t.size()) return true;
    const CString digits(t);
    char* stop = nullptr;
    errno = 0;
    i = std::strtoll(digits.c_str(), &stop, 10);
    return stop == digits.end() && errno != ERANGE;
}

// Calls f(line, line number) for each line of the chunk. The empty line after the text's final line
// end is a line of its own (the file's last); a chunk other than the last ends after a '\n', and
// what follows it is the next chunk's first line.
template <class F> void for_each_line(const ObjChunk& chunk, bool last, F&& f) {
    const std::string_view text = chunk.text;
    size_t line_no = chunk.first_line;
    for (size_t pos = 0; pos <= text.size();) {
        if (pos == text.size() && !last) break;
        size_t end = pos;
        while (end < text.size() && text[end] != '\n' && text[end] != '\r') ++end;
        f(text.substr(pos, end - pos), line_no++);
        if (end >= text.size()) break;
        pos = end + (text[end] == '\r' && end + 1 < text.size() && text[end + 1] == '\n' ? 2 : 1);
    }
}

// Chunks of about kObjChunkBytes, each ending after a '\n' (the last at the end of the text).
std::vector<ObjChunk> split_at_lines(std::string_view text) {
    std::vector<ObjChunk> chunks;
    size_t begin = 0;
    do {
        size_t end = text.size();
        if (text.size() - begin > kObjChunkBytes) {
            const size_t nl = text.find('\n', begin + kObjChunkBytes);
            if (nl != std::string_view::npos) end = nl + 1;
        }
        ObjChunk c;
        c.text = text.substr(begin, end - begin);
        chunks.push_back(c);
        begin = end;
    } while (begin < text.size());
    return chunks;
}

int keyword_kind(std::string_view kw) { // 0: v, 1: vt, 2: vn, -1: anything else
    return kw == "v" ? 0 : kw == "vt" ? 1 : kw == "vn" ? 2 : -1;
}

// Checks the chunk's lines; returns the first error's message. Clears chunk.plain_triangles for a
// line that obj_chunks.h does not read.
std::optional<std::string> check_chunk(ObjChunk& chunk, bool last, const long long totals[3],
                                       const std::filesystem::path& path) {
    // positive indices may name elements defined further down; negative ones count back from here
    long long counts[3] = {chunk.before[0], chunk.before[1], chunk.before[2]};
    std::optional<std::string> error;
    for_each_line(chunk, last, [&](std::string_view line, size_t line_no) {
        if (error) return;
        LineScanner s{line};
        auto fail = [&](std::string_view token, const std::string& what) {
            error = path.string() + ":" + std::to_string(line_no) + ":" + std::to_string(s.column_of(token)) +
                    ": error: " + what;
        };
        const std::string_view kw = s.next();
        if (const int kind = keyword_kind(kw); kind >= 0) {
            ++counts[kind];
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
                    return;
                }
                if (t[0] == '#')
                    return fail(t, "a comment where '" + std::string(kw) + "' needs coordinate " +
                                       std::to_string(read + 1) + " of " + std::to_string(needed));
                double x;
                // (strtod reads hexadecimal floats, which OBJ has not and tinyobjloader reads otherwise)
                if (!read_double(t, x) || t.find_first_of("xX") != std::string_view::npos)
                    return fail(t, "'" + std::string(t) + "' is not a number (in '" + std::string(kw) + "')");
                if (!std::isfinite(x) || !std::isfinite(static_cast<float>(x)))
                    return fail(t, "vertex data '" + std::string(t) + "' is not a finite float (in '" +
                                       std::string(kw) + "')");
            }
        } else if (kw == "f" || kw == "l" || kw == "p") {
            int corners = 0;
            bool plain = kw == "f";
            for (std::string_view t = s.next(); !t.empty(); t = s.next()) {
                ++corners;
                // i, i/j, i//k, i/j/k: position, texture coordinate, normal
                size_t field = 0, start = 0;
                bool empty[4] = {false, false, false, false};
                for (size_t k = 0; k <= t.size(); ++k) {
                    if (k < t.size() && t[k] != '/') continue;
                    const std::string_view part = t.substr(start, k - start);
                    if (field < 4) empty[field] = part.empty();
                    if (!part.empty()) {
                        if (field > 2)
                            return fail(t,
                                        "face vertex '" + std::string(t) + "' has more than three indices");
                        long long i;
                        const bool read = read_index(part, i);
                        static const char* kWhat[] = {"vertex", "texture coordinate", "normal"};
                        static const char* kPlural[] = {"vertices", "texture coordinates", "normals"};
                        const std::string p(part);
                        if (!read) return fail(t, "'" + p + "' is not an index");
                        if (i == 0 || i > totals[field])
                            return fail(t, std::string(kWhat[field]) + " index " + p + " is outside 1.." +
                                               std::to_string(totals[field]) + " (the file defines " +
                                               std::to_string(totals[field]) + " " + kPlural[field] + ")");
                        if (i < -counts[field])
                            return fail(t, std::string(kWhat[field]) + " index " + p +
                                               " reaches back past the " + std::to_string(counts[field]) +
                                               " " + kPlural[field] + " defined so far");
                    }
                    ++field;
                    start = k + 1;
                }
                // i, i/j, i//k or i/j/k (tinyobjloader reads "1/" or "/1" otherwise than its raw reader)
                plain = plain && !empty[0] &&
                        (field == 1 || (field == 2 && !empty[1]) || (field == 3 && !empty[2]));
            }
            if (!plain || corners != 3 || !s.next(false).empty()) chunk.plain_triangles = false;
        } else if (!(kw.empty() || kw == "o" || kw == "g" || kw == "s")) {
            chunk.plain_triangles = false;
        }
    });
    return error;
}

} // namespace

ObjSummary check_obj_text(std::string_view text, const std::filesystem::path& path, int threads) {
    ObjSummary sum;
    sum.chunks = split_at_lines(text);
    const int n = int(sum.chunks.size());
    const int workers = threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
    std::vector<size_t> lines(static_cast<size_t>(n), 0);
    raster::detail::parallel_for(workers, n, [&](int c, int) {
        ObjChunk& chunk = sum.chunks[size_t(c)];
        for_each_line(chunk, c + 1 == n, [&](std::string_view line, size_t) {
            ++lines[size_t(c)];
            LineScanner s{line};
            const std::string_view kw = s.next();
            if (const int kind = keyword_kind(kw); kind >= 0) ++chunk.counts[kind];
            chunk.faces += kw == "f";
        });
    });
    size_t line = 1;
    for (ObjChunk& c : sum.chunks) {
        c.first_line = line;
        line += lines[size_t(&c - sum.chunks.data())];
        for (int k = 0; k < 3; ++k) c.before[k] = sum.totals[k], sum.totals[k] += c.counts[k];
    }
    std::vector<std::optional<std::string>> errors(static_cast<size_t>(n));
    raster::detail::parallel_for(workers, n, [&](int c, int) {
        errors[size_t(c)] = check_chunk(sum.chunks[size_t(c)], c + 1 == n, sum.totals, path);
    });
    for (const auto& e : errors)
        if (e) throw SceneError(*e);
    for (const ObjChunk& c : sum.chunks) sum.plain_triangles = sum.plain_triangles && c.plain_triangles;
    return sum;
}

} // namespace lobe
