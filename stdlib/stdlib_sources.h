// The stdlib's .lobe files, embedded into the binary at build time (stdlib/embed.cmake).
#pragma once
#include <vector>

namespace lobe {

struct EmbeddedSource {
    const char* name; // "stdlib/lambert.lobe"
    const char* text;
};

const std::vector<EmbeddedSource>& stdlib_sources();

} // namespace lobe
