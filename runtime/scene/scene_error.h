// The one exception type of the scene library: its what() is the complete, printable message
// ("scene.json: error: /objects/1/transfrom: unknown key (expected one of: translate, rotate, scale)").
#pragma once

#include <stdexcept>
#include <string>

namespace lobe {

class SceneError : public std::runtime_error {
  public:
    explicit SceneError(const std::string& message) : std::runtime_error(message) {}
};

} // namespace lobe
