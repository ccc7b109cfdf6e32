#include "runtime/io/atomic_write.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

namespace lobe {

bool write_bytes_atomic(const std::string& path, std::span<const unsigned char> bytes, std::string* error) {
    namespace fs = std::filesystem;
    const fs::path target(path);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::string tmp = (dir / ("." + target.filename().string() + ".tmpXXXXXX")).string();
    const int fd = mkstemp(tmp.data());
    if (fd < 0) {
        *error = path + ": cannot create a file in '" + dir.string() + "': " + std::strerror(errno);
        return false;
    }
    auto fail = [&](const char* what) {
        *error = path + ": " + what + ": " + std::strerror(errno);
        ::close(fd);
        ::unlink(tmp.c_str());
        return false;
    };
    const unsigned char* p = bytes.data();
    size_t left = bytes.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            return fail("write failed");
        }
        p += n;
        left -= static_cast<size_t>(n);
    }
    if (::fchmod(fd, 0644) != 0) return fail("cannot set permissions");
    // fsync on a regular file; a pipe or device (not renamed onto anyway) may refuse it harmlessly
    if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) return fail("write failed");
    if (::close(fd) != 0) {
        *error = path + ": write failed: " + std::strerror(errno);
        ::unlink(tmp.c_str());
        return false;
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        *error = path + ": cannot write: " + std::strerror(errno);
        ::unlink(tmp.c_str());
        return false;
    }
    return true;
}

} // namespace lobe
