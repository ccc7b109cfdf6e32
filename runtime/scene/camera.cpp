#include "runtime/scene/camera.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace lobe {

glm::mat4 Camera::view() const {
    return glm::lookAt(eye, target, up);
}

glm::mat4 Camera::projection(float aspect) const {
    if (type == Projection::Perspective) return glm::perspective(glm::radians(fov), aspect, znear, zfar);
    float h = 0.5f * height;
    float w = h * aspect;
    return glm::ortho(-w, w, -h, h, znear, zfar);
}

glm::vec3 Camera::forward() const {
    return glm::normalize(target - eye);
}

glm::vec3 Camera::view_vector(const glm::vec3& p) const {
    if (type == Projection::Orthographic) return -forward();
    glm::vec3 d = eye - p;
    float len = glm::length(d);
    return len > 0.0f ? d / len : -forward();
}

Ray Camera::ray(glm::vec2 pixel, int width, int height_px) const {
    glm::vec3 f = forward();
    glm::vec3 r = glm::normalize(glm::cross(f, up));
    glm::vec3 u = glm::cross(r, f);
    float aspect = float(width) / float(height_px);
    float nx = 2.0f * pixel.x / float(width) - 1.0f;     // NDC x
    float ny = 1.0f - 2.0f * pixel.y / float(height_px); // NDC y (image rows go down)
    if (type == Projection::Orthographic) {
        float h = 0.5f * height;
        return {eye + nx * h * aspect * r + ny * h * u, f};
    }
    float t = std::tan(0.5f * glm::radians(fov));
    return {eye, glm::normalize(f + nx * t * aspect * r + ny * t * u)};
}

} // namespace lobe
