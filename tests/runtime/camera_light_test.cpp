// Camera matrices and rays; light attenuation and spot falloff.
#include "runtime/scene/camera.h"
#include "runtime/scene/light.h"

#include <cmath>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

namespace lobe {
namespace {

glm::vec3 ndc(const Camera& c, float aspect, glm::vec3 p) {
    glm::vec4 q = c.projection(aspect) * c.view() * glm::vec4(p, 1.0f);
    return glm::vec3(q) / q.w;
}

Camera perspective() {
    Camera c;
    c.eye = {1, 2, 6};
    c.target = {0, 1, 0};
    c.fov = 50.0f;
    c.znear = 0.5f;
    c.zfar = 20.0f;
    return c;
}

TEST(Camera, PerspectiveConventions) {
    Camera c = perspective();
    EXPECT_LT(glm::length(glm::vec2(ndc(c, 1.5f, c.target))), 1e-6f); // target at the centre
    glm::vec3 f = c.forward();
    EXPECT_NEAR(ndc(c, 1.5f, c.eye + 0.5f * f).z, -1.0f, 1e-5f); // near plane -> -1 (GL clip z in [-w, w])
    EXPECT_NEAR(ndc(c, 1.5f, c.eye + 20.0f * f).z, 1.0f, 1e-4f);
    // The vertical field of view: a point at half the fov above the axis lands on the top edge.
    glm::vec3 r = glm::normalize(glm::cross(f, c.up)), u = glm::cross(r, f);
    float t = std::tan(glm::radians(25.0f));
    EXPECT_NEAR(ndc(c, 1.5f, c.eye + 3.0f * (f + t * u)).y, 1.0f, 1e-5f);
    EXPECT_NEAR(ndc(c, 1.5f, c.eye + 3.0f * (f + 1.5f * t * r)).x, 1.0f, 1e-5f);
}

TEST(Camera, RaysThroughPixelsProjectBack) {
    for (Projection type : {Projection::Perspective, Projection::Orthographic}) {
        Camera c = perspective();
        c.type = type;
        c.height = 3.0f;
        const int w = 40, h = 30;
        for (glm::vec2 px : {glm::vec2(0.5f, 0.5f), glm::vec2(39.5f, 12.25f), glm::vec2(20.0f, 15.0f)}) {
            Ray ray = c.ray(px, w, h);
            EXPECT_NEAR(glm::length(ray.direction), 1.0f, 1e-6f);
            glm::vec3 p = ndc(c, float(w) / float(h), ray.origin + 4.0f * ray.direction);
            glm::vec2 image((p.x + 1.0f) * 0.5f * float(w),
                            (1.0f - p.y) * 0.5f * float(h)); // row 0 at the top
            EXPECT_LT(glm::length(image - px), 1e-3f);
        }
    }
}

TEST(Camera, ViewVector) {
    Camera c = perspective();
    glm::vec3 p(0.3f, -0.2f, 0.1f);
    EXPECT_LT(glm::length(c.view_vector(p) - glm::normalize(c.eye - p)), 1e-6f);
    c.type = Projection::Orthographic;
    EXPECT_EQ(c.view_vector(p), -c.forward());
    EXPECT_EQ(c.view_vector(glm::vec3(5, 5, 5)), -c.forward());
}

// What a scene light delivers at p: the one light model (lang/light_model.h) on the light's desc().
LightSample illuminate(const Light& l, const glm::vec3& p) {
    return sample_light(l.desc(), p.x, p.y, p.z);
}

TEST(Light, DirectionalAndPoint) {
    Light d;
    d.direction = {0, -2, 0};
    LightSample s = illuminate(d, {3, 1, 2});
    EXPECT_EQ(s.L, glm::vec3(0, 1, 0));
    EXPECT_TRUE(std::isinf(s.distance));

    Light p;
    p.type = LightType::Point;
    p.position = {0, 4, 0};
    p.intensity = 32.0f;
    p.color = {1.0f, 0.5f, 0.25f};
    s = illuminate(p, {0, 0, 0});
    EXPECT_EQ(s.L, glm::vec3(0, 1, 0));
    EXPECT_EQ(s.distance, 4.0f);
    EXPECT_EQ(s.color, glm::vec3(2.0f, 1.0f, 0.5f)); // 32 / 4^2
    p.attenuation = Attenuation::None;
    EXPECT_EQ(illuminate(p, {0, 0, 0}).color, glm::vec3(32.0f, 16.0f, 8.0f));
    p.attenuation = Attenuation::InverseSquare;
    EXPECT_TRUE(std::isfinite(illuminate(p, p.position).color.x)); // on the light: finite
}

TEST(Light, SpotFalloffIsSmooth) {
    Light l;
    l.type = LightType::Spot;
    l.angle = 30.0f;
    l.inner_angle = 20.0f;
    auto at = [&](float deg) { return spot_falloff(l.desc(), std::cos(glm::radians(deg))); };
    EXPECT_EQ(at(0.0f), 1.0f);
    EXPECT_EQ(at(19.0f), 1.0f);
    EXPECT_EQ(at(31.0f), 0.0f);
    float prev = 1.0f;
    for (float deg = 20.0f; deg <= 30.0f; deg += 0.5f) {
        EXPECT_LE(at(deg), prev);
        prev = at(deg);
    }
    // smoothstep in cos: half way in cosine gives exactly 1/2.
    float mid = std::acos(0.5f * (std::cos(glm::radians(20.0f)) + std::cos(glm::radians(30.0f))));
    EXPECT_NEAR(spot_falloff(l.desc(), std::cos(mid)), 0.5f, 1e-5f);
    // A quarter of the way from the outer cone: smoothstep(0.25) = 0.15625 (linear would be 0.25).
    float c_in = std::cos(glm::radians(20.0f)), c_out = std::cos(glm::radians(30.0f));
    EXPECT_NEAR(spot_falloff(l.desc(), c_out + 0.25f * (c_in - c_out)), 0.15625f, 1e-5f);
    l.inner_angle = 30.0f; // softness 0: a hard edge
    EXPECT_EQ(at(29.9f), 1.0f);
    EXPECT_EQ(at(30.1f), 0.0f);
    // Through the light model: along the axis, full inverse-square radiance; outside the cone, none.
    l.inner_angle = 20.0f;
    l.position = {0, 2, 0};
    l.direction = {0, -1, 0};
    EXPECT_EQ(illuminate(l, {0, 0, 0}).color, glm::vec3(0.25f));
    EXPECT_EQ(illuminate(l, {2, 0, 0}).color, glm::vec3(0.0f));
}

} // namespace
} // namespace lobe
