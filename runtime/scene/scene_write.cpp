// scene_to_json: the inverse of parse_scene (every value written explicitly, paths absolute).
#include "runtime/scene/scene.h"

namespace lobe {

namespace {

using nlohmann::json;

json vec(const glm::vec3& v) {
    return json::array({v.x, v.y, v.z});
}

json light_to_json(const Light& l) {
    json j = {{"type", to_string(l.type)}, {"color", vec(l.color)}, {"intensity", l.intensity}};
    if (l.type == LightType::Directional || l.type == LightType::Spot) j["direction"] = vec(l.direction);
    if (l.type == LightType::Point || l.type == LightType::Spot) {
        j["position"] = vec(l.position);
        j["attenuation"] = l.attenuation == Attenuation::None ? "none" : "inverse-square";
    }
    if (l.type == LightType::Spot) {
        j["angle"] = l.angle;
        j["inner_angle"] = l.inner_angle;
    }
    return j;
}

json object_to_json(const Object& o) {
    json j;
    const MeshParams& p = o.params;
    switch (o.kind) {
    case MeshKind::Sphere:
        j = {{"mesh", "sphere"}, {"radius", p.radius}, {"segments", p.segments}, {"rings", p.rings}};
        break;
    case MeshKind::Plane: j = {{"mesh", "plane"}, {"size", p.size}, {"subdivisions", p.subdivisions}}; break;
    case MeshKind::Cube: j = {{"mesh", "cube"}, {"size", p.size}, {"subdivisions", p.subdivisions}}; break;
    case MeshKind::Torus:
        j = {{"mesh", "torus"},
             {"major_radius", p.major_radius},
             {"minor_radius", p.minor_radius},
             {"segments", p.segments},
             {"rings", p.rings}};
        break;
    case MeshKind::Obj: j = {{"mesh", o.file.string()}}; break;
    }
    j["material"] = o.material;
    if (o.shading) j["shading"] = to_string(*o.shading);
    j["transform"] = {{"translate", vec(o.transform.translate)},
                      {"rotate", vec(o.transform.rotate)},
                      {"scale", vec(o.transform.scale)}};
    return j;
}

} // namespace

json scene_to_json(const Scene& s) {
    json j;
    j["image"] = {{"width", s.image.width},
                  {"height", s.image.height},
                  {"background", vec(s.image.background)},
                  {"samples", s.image.samples}};
    const Camera& c = s.camera;
    json cam = {{"type", c.type == Projection::Perspective ? "perspective" : "orthographic"},
                {"eye", vec(c.eye)},
                {"target", vec(c.target)},
                {"up", vec(c.up)},
                {"near", c.znear},
                {"far", c.zfar}};
    if (c.type == Projection::Perspective)
        cam["fov"] = c.fov;
    else
        cam["height"] = c.height;
    j["camera"] = cam;
    j["shading"] = to_string(s.shading);
    j["math"] = std::string(policy_name(s.quality.math));
    j["env_samples"] = s.quality.env_samples;
    j["env_scheme"] = std::string(env_scheme_name(s.quality.env_scheme));
    j["tessellation"] = s.quality.tessellation;
    j["negative_radiance"] = s.clamp_negative ? "clamp" : "keep";
    j["lights"] = json::array();
    for (const Light& l : s.lights) j["lights"].push_back(light_to_json(l));
    j["materials"] = json::object();
    for (const auto& [name, m] : s.materials)
        j["materials"][name] = {{"shader", m.is_stdlib() ? m.stdlib : m.file.string()}, {"params", m.params}};
    j["objects"] = json::array();
    for (const Object& o : s.objects) j["objects"].push_back(object_to_json(o));
    return j;
}

} // namespace lobe
