// File helpers for the CLI: whole-file reads with clear errors, and atomic writes (a temporary
// file in the same folder, then rename) so a failure never leaves a half-written output.
#pragma once
#include <optional>
#include <string>

namespace lobe {

std::optional<std::string> read_file(const std::string& path, std::string* error);
bool write_file_atomic(const std::string& path, const std::string& content, std::string* error);

} // namespace lobe
