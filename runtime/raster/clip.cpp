#include "runtime/raster/clip.h"

namespace lobe::raster::detail {

float plane_distance(uint32_t plane_bit, const glm::vec4& v) {
    switch (plane_bit) {
    case kPlaneRight: return v.w - v.x;
    case kPlaneLeft: return v.w + v.x;
    case kPlaneTop: return v.w - v.y;
    case kPlaneBottom: return v.w + v.y;
    case kPlaneNear: return v.w + v.z;
    case kPlaneFar: return v.w - v.z;
    default: return v.w - kMinW; // kPlaneW
    }
}

uint32_t outcode(const glm::vec4& v) {
    uint32_t code = 0;
    for (uint32_t i = 0; i < kPlaneCount; ++i)
        if (!(plane_distance(1u << i, v) >= 0.0f)) code |= 1u << i;
    return code;
}

namespace {

// Mesa's LINTERP(t, from, to) = from + t * (to - from), on every component.
ClipVertex lerp(const ClipVertex& from, const ClipVertex& to, float t) {
    return {from.pos + t * (to.pos - from.pos), from.bary + t * (to.bary - from.bary), true};
}

// The point where the edge a -> b (distances da, db of different signs) crosses the plane.
ClipVertex crossing(const ClipVertex& a, float da, const ClipVertex& b, float db) {
    float denom = db - da;
    if (db < 0.0f) // going out
        return -db < da ? lerp(b, a, db / denom) : lerp(a, b, -da / denom);
    return -da < db ? lerp(a, b, -da / denom) : lerp(b, a, db / denom); // coming back in
}

} // namespace

int clip_polygon(ClipVertex* poly, int n, uint32_t planes) {
    ClipVertex tmp[kMaxPolygon];
    for (uint32_t i = 0; i < kPlaneCount && n >= 3; ++i) {
        uint32_t bit = 1u << i;
        if (!(planes & bit)) continue;
        int m = 0;
        for (int k = 0; k < n; ++k) {
            const ClipVertex& a = poly[k];
            const ClipVertex& b = poly[(k + 1) % n];
            float da = plane_distance(bit, a.pos), db = plane_distance(bit, b.pos);
            bool ain = da >= 0.0f, bin = db >= 0.0f;
            if (ain) tmp[m++] = a;
            if (ain != bin) tmp[m++] = crossing(a, da, b, db);
        }
        for (int k = 0; k < m; ++k) poly[k] = tmp[k];
        n = m;
    }
    return n >= 3 ? n : 0;
}

} // namespace lobe::raster::detail
