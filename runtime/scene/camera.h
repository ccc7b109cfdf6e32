// Scene camera: OpenGL conventions (right-handed view space looking down -Z, clip z in [-w, w]).
#pragma once

#include <glm/glm.hpp>

namespace lobe {

enum class Projection { Perspective, Orthographic };

struct Ray {
    glm::vec3 origin;
    glm::vec3 direction; // unit length
};

struct Camera {
    Projection type = Projection::Perspective;
    glm::vec3 eye{0.0f, 0.0f, 5.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fov = 40.0f;    // perspective: vertical field of view in degrees, in (0, 180)
    float height = 2.0f;  // orthographic: world-space height of the view
    float znear = 0.1f;   // "near" in the scene file
    float zfar = 1000.0f; // "far" in the scene file

    glm::mat4 view() const;                   // world -> view (glm::lookAt)
    glm::mat4 projection(float aspect) const; // view -> clip; aspect = width / height
    glm::vec3 forward() const;                // unit vector from eye toward target
    // V at world point P: unit vector toward the viewer. Perspective: normalize(eye - P); orthographic:
    // the constant -forward() (all view rays are parallel).
    glm::vec3 view_vector(const glm::vec3& p) const;
    // The primary ray through image position `pixel` (image coordinates: x right, y down, row 0 at the top,
    // pixel centres at +0.5) of a width x height image. Orthographic rays start on the plane through eye.
    Ray ray(glm::vec2 pixel, int width, int height) const;

    bool operator==(const Camera&) const = default;
};

} // namespace lobe
