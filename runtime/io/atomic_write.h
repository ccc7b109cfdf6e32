// Every file lobe writes (images, GLSL, SPIR-V, IR, reports) goes through here: the bytes are
// written to a hidden temporary file in the target's folder, every write() checked, fsync'd (a
// full disk can report ENOSPC only there), closed (checked), and renamed over the target only then.
// On any failure the temporary is removed and the target is left as it was.
#pragma once
#include <span>
#include <string>

namespace lobe {

// Returns false with *error = "PATH: why" on failure.
bool write_bytes_atomic(const std::string& path, std::span<const unsigned char> bytes, std::string* error);

} // namespace lobe
