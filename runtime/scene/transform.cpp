#include "runtime/scene/transform.h"

#include <glm/gtc/matrix_transform.hpp>

namespace lobe {

glm::mat4 Transform::matrix() const {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), translate);
    m = glm::rotate(m, glm::radians(rotate.z), glm::vec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(rotate.y), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(rotate.x), glm::vec3(1, 0, 0));
    return glm::scale(m, scale);
}

} // namespace lobe
