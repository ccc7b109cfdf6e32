// Shared helpers for the llvmpipe tests: geometry in pixel coordinates and pixel access.
#pragma once

#include "runtime/gl/context.h"
#include "runtime/gl/draw.h"

#include <gtest/gtest.h>

#include <string>

namespace lobe::gl::test {

// Fails the current test (with EGL's message) if there is no llvmpipe context.
inline bool require_context() {
    std::string error;
    if (Context::get(&error)) return true;
    ADD_FAILURE() << error;
    return false;
}

constexpr const char* kPassThroughVertex = R"(#version 450 core
layout(location = 0) in vec3 position;
void main() { gl_Position = vec4(position, 1.0); }
)";

// A fragment shader writing `expression` (a vec3) as the colour.
inline std::string fragment_writing(const std::string& declarations, const std::string& expression) {
    return "#version 450 core\n" + declarations +
           "\nlayout(location = 0) out vec4 frag_color;\n"
           "void main() { frag_color = vec4(" +
           expression + ", 1.0); }\n";
}

inline Mesh positions_only(std::vector<float> xyz) {
    Mesh mesh;
    mesh.attributes = std::move(xyz);
    mesh.stride_floats = 3;
    mesh.layout = {{0, 3, 0}};
    return mesh;
}

// Covers the whole viewport with one counter-clockwise triangle.
inline Mesh fullscreen_triangle(float z = 0.0f) {
    return positions_only({-1, -1, z, 3, -1, z, -1, 3, z});
}

// NDC of a point given in pixels of a width × height image, x right, y down (row 0 = top).
inline float ndc_x(float px, int width) {
    return 2.0f * px / float(width) - 1.0f;
}
inline float ndc_y(float py, int height) {
    return 1.0f - 2.0f * py / float(height);
}

// The rectangle [x0, x1] × [y0, y1] in pixels (y down) as two counter-clockwise (in NDC) triangles sharing
// the diagonal from (x0, y0) to (x1, y1).
inline Mesh rectangle(float x0, float y0, float x1, float y1, int width, int height, float z = 0.0f) {
    const float l = ndc_x(x0, width), r = ndc_x(x1, width), t = ndc_y(y0, height), b = ndc_y(y1, height);
    // (l, t) top-left, (r, b) bottom-right; in NDC y points up.
    return positions_only({l, t, z, r, b, z, r, t, z,   // top-right half
                           l, t, z, l, b, z, r, b, z}); // bottom-left half
}

inline glm::vec3 pixel(const DrawResult& result, int width, int x, int y) {
    const size_t i = (size_t(y) * size_t(width) + size_t(x)) * 3;
    return {result.rgb[i], result.rgb[i + 1], result.rgb[i + 2]};
}

} // namespace lobe::gl::test
