#include "runtime/cli/file_io.h"

#include "runtime/io/atomic_write.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace lobe {

std::optional<std::string> read_file(const std::string& path, std::string* error) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        *error = path + ": is a directory";
        return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        *error = path + ": " + std::strerror(errno);
        return std::nullopt;
    }
    // read in blocks up to the limit: a device such as /dev/zero never ends
    std::string text;
    char block[1 << 16];
    while (in.read(block, sizeof block) || in.gcount() > 0) {
        text.append(block, static_cast<size_t>(in.gcount()));
        if (text.size() > kMaxSourceBytes) {
            *error = path + ": larger than " + std::to_string(kMaxSourceBytes >> 20) +
                     " MiB, the most lobe reads from one source file";
            return std::nullopt;
        }
    }
    return text;
}

bool write_file_atomic(const std::string& path, const std::string& content, std::string* error) {
    return write_bytes_atomic(path, {reinterpret_cast<const unsigned char*>(content.data()), content.size()},
                              error);
}

} // namespace lobe
