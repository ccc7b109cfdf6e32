// File helpers for the CLI: whole-file reads with clear errors, and atomic writes (a temporary
// file in the same folder, then rename) so a failure never leaves a half-written output.
#pragma once
#include <optional>
#include <string>

namespace lobe {

// The largest source file lobe reads (a material is a few KiB; this bounds what a device or a
// runaway generator can make it hold).
constexpr size_t kMaxSourceBytes = size_t(16) << 20;
// The file's bytes, or nullopt with *error = "PATH: why" (missing, a directory, over kMaxSourceBytes).
std::optional<std::string> read_file(const std::string& path, std::string* error);
// runtime/io/atomic_write.h for text: complete or absent, fsync'd.
bool write_file_atomic(const std::string& path, const std::string& content, std::string* error);

} // namespace lobe
