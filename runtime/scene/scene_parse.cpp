// parse_scene / load_scene: JSON text -> checked Scene (format: docs/scene.md).
#include "runtime/scene/json_reader.h"
#include "runtime/scene/scene.h"

#include "lang/brdf_import.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace lobe {

namespace {

using detail::JsonReader;
namespace fs = std::filesystem;

// The rasterizer's sample grid is limited to this many samples per side (see docs/rasterizer.md).
constexpr int kMaxSampleGrid = 16384;
constexpr int kMaxTessellation = 4096;
constexpr int kMaxEnvSamples = 32768; // with the lobe scheme two loops of 16384: within kMaxLoopIterations
constexpr float kInf = INFINITY;

template <class E> struct Choice {
    std::string_view name;
    E value;
};

template <class E> E choose(const JsonReader& r, std::initializer_list<Choice<E>> choices, const char* what) {
    std::string s = r.string();
    std::string names;
    for (const auto& c : choices) {
        if (c.name == s) return c.value;
        names += (names.empty() ? "" : ", ") + std::string(c.name);
    }
    r.fail("unknown " + std::string(what) + " '" + s + "' (expected one of: " + names + ")");
}

Shading parse_shading(const JsonReader& r) {
    return choose<Shading>(
        r, {{"flat", Shading::Flat}, {"gouraud", Shading::Gouraud}, {"phong", Shading::Phong}},
        "shading mode");
}

bool ends_with_icase(std::string_view s, std::string_view suffix) {
    if (s.size() < suffix.size()) return false;
    return std::equal(
        suffix.begin(), suffix.end(), s.end() - std::ptrdiff_t(suffix.size()),
        [](char a, char b) { return std::tolower((unsigned char)a) == std::tolower((unsigned char)b); });
}

fs::path resolve(const fs::path& dir, const std::string& p) {
    return (dir / p).lexically_normal();
}

// What is wrong with a path beyond its absence ("" when it is just not there).
std::string why_not(const std::error_code& ec) {
    return ec && ec != std::errc::no_such_file_or_directory ? " (" + ec.message() + ")" : "";
}

Image parse_image(const JsonReader& r) {
    r.expect_keys({"width", "height", "background", "samples"});
    Image img;
    if (auto v = r.find("width")) img.width = v->integer(1, kMaxSampleGrid);
    if (auto v = r.find("height")) img.height = v->integer(1, kMaxSampleGrid);
    if (auto v = r.find("background")) img.background = v->color();
    if (auto v = r.find("samples")) {
        img.samples = v->integer(1, 256);
        int k = int(std::lround(std::sqrt(double(img.samples))));
        if (k * k != img.samples)
            v->fail("must be a perfect square: 1, 4, 9, 16, ... (got " + v->excerpt() + ")");
        if (std::max(img.width, img.height) * k > kMaxSampleGrid)
            v->fail("image size x sqrt(samples) must be <= " + std::to_string(kMaxSampleGrid));
    }
    return img;
}

Camera parse_camera(const JsonReader& r) {
    Camera cam;
    r.expect_object();
    if (auto v = r.find("type"))
        cam.type = choose<Projection>(
            *v, {{"perspective", Projection::Perspective}, {"orthographic", Projection::Orthographic}},
            "camera type");
    if (cam.type == Projection::Perspective)
        r.expect_keys({"type", "eye", "target", "up", "fov", "near", "far"});
    else
        r.expect_keys({"type", "eye", "target", "up", "height", "near", "far"});
    cam.eye = r.at("eye").vec3();
    if (auto v = r.find("target")) cam.target = v->vec3();
    if (auto v = r.find("up")) cam.up = v->vec3();
    if (auto v = r.find("fov")) cam.fov = v->number_in(0.0f, 180.0f, true, true);
    if (auto v = r.find("height")) cam.height = v->number_in(0.0f, kInf, true, false);
    if (auto v = r.find("near"))
        cam.znear = cam.type == Projection::Perspective ? v->number_in(0.0f, kInf, true, false) : v->number();
    if (auto v = r.find("far")) cam.zfar = v->number();
    if (!(cam.zfar > cam.znear)) {
        std::ostringstream msg;
        msg << "far (" << cam.zfar << ") must be greater than near (" << cam.znear << ")";
        auto v = r.find("far");
        (v ? *v : r).fail(msg.str());
    }
    glm::vec3 f = cam.target - cam.eye;
    if (glm::length(f) == 0.0f)
        (r.find("target") ? *r.find("target") : r).fail("target must differ from eye");
    if (glm::length(glm::cross(glm::normalize(f), cam.up)) < 1e-6f * glm::length(cam.up) ||
        glm::length(cam.up) == 0.0f)
        (r.find("up") ? *r.find("up") : r).fail("up must be non-zero and not parallel to the view direction");
    return cam;
}

glm::vec3 nonzero_direction(const JsonReader& r) {
    glm::vec3 d = r.vec3();
    if (glm::length(d) == 0.0f) r.fail("direction must be non-zero");
    return d;
}

Light parse_light(const JsonReader& r) {
    Light l;
    r.expect_object();
    l.type = choose<LightType>(r.at("type"),
                               {{"directional", LightType::Directional},
                                {"point", LightType::Point},
                                {"spot", LightType::Spot},
                                {"ambient", LightType::Ambient},
                                {"environment", LightType::Environment}},
                               "light type");
    switch (l.type) {
    case LightType::Directional: r.expect_keys({"type", "direction", "color", "intensity"}); break;
    case LightType::Point: r.expect_keys({"type", "position", "color", "intensity", "attenuation"}); break;
    case LightType::Spot:
        r.expect_keys({"type", "position", "direction", "angle", "softness", "inner_angle", "color",
                       "intensity", "attenuation"});
        break;
    case LightType::Ambient:
    case LightType::Environment: r.expect_keys({"type", "color", "intensity"}); break;
    }
    if (auto v = r.find("color")) l.color = v->color();
    if (auto v = r.find("intensity")) l.intensity = v->number_in(0.0f, kInf, false, false);
    if (l.type == LightType::Directional || l.type == LightType::Spot)
        l.direction = nonzero_direction(r.at("direction"));
    if (l.type == LightType::Point || l.type == LightType::Spot) {
        l.position = r.at("position").vec3();
        if (auto v = r.find("attenuation"))
            l.attenuation = choose<Attenuation>(
                *v, {{"none", Attenuation::None}, {"inverse-square", Attenuation::InverseSquare}},
                "attenuation");
    }
    if (l.type == LightType::Spot) {
        if (auto v = r.find("angle")) l.angle = v->number_in(0.0f, 90.0f, true, false);
        auto soft = r.find("softness");
        auto inner = r.find("inner_angle");
        if (soft && inner) inner->fail("give either softness or inner_angle, not both");
        float softness = soft ? soft->number_in(0.0f, 1.0f, false, false) : 0.1f;
        l.inner_angle = inner ? inner->number_in(0.0f, l.angle, false, false) : l.angle * (1.0f - softness);
    }
    return l;
}

MaterialRef parse_material(const JsonReader& r, const fs::path& dir) {
    r.expect_keys({"shader", "params"});
    MaterialRef m;
    JsonReader shader = r.at("shader");
    std::string s = shader.string();
    bool is_path = s.find('/') != std::string::npos || s.find('\\') != std::string::npos ||
                   ends_with_icase(s, ".lobe") || is_brdf_path(s);
    if (is_path) {
        m.file = resolve(dir, s);
        // the error_code form: a name too long for the file system made the throwing one escape
        // parse_scene (found by fuzz_scene)
        std::error_code ec;
        if (!fs::is_regular_file(m.file, ec))
            shader.fail("shader file not found: " + m.file.string() + why_not(ec));
    } else {
        bool ident = !s.empty() && !std::isdigit((unsigned char)s[0]) &&
                     std::all_of(s.begin(), s.end(),
                                 [](char c) { return std::isalnum((unsigned char)c) || c == '_'; });
        if (!ident)
            shader.fail("'" + s + "' is neither a stdlib material name nor a path to a .lobe or .brdf file");
        m.stdlib = s;
    }
    if (auto p = r.find("params")) {
        p->expect_object();
        m.params = p->value();
    }
    return m;
}

Transform parse_transform(const JsonReader& r) {
    r.expect_keys({"translate", "rotate", "scale"});
    Transform t;
    if (auto v = r.find("translate")) t.translate = v->vec3();
    if (auto v = r.find("rotate")) t.rotate = v->vec3();
    if (auto v = r.find("scale")) {
        t.scale = v->value().is_number() ? glm::vec3(v->number()) : v->vec3();
        if (t.scale.x == 0.0f || t.scale.y == 0.0f || t.scale.z == 0.0f) v->fail("scale must be non-zero");
    }
    return t;
}

Object parse_object(const JsonReader& r, const Scene& scene) {
    Object o;
    r.expect_object();
    JsonReader mesh = r.at("mesh");
    std::string name = mesh.string();
    if (name == "sphere") {
        o.kind = MeshKind::Sphere;
        r.expect_keys(
            {"mesh", "material", "shading", "transform", "radius", "subdivisions", "segments", "rings"});
    } else if (name == "plane" || name == "cube") {
        o.kind = name == "plane" ? MeshKind::Plane : MeshKind::Cube;
        r.expect_keys({"mesh", "material", "shading", "transform", "size", "subdivisions"});
    } else if (name == "torus") {
        o.kind = MeshKind::Torus;
        r.expect_keys({"mesh", "material", "shading", "transform", "major_radius", "minor_radius", "segments",
                       "rings"});
    } else if (ends_with_icase(name, ".obj")) {
        o.kind = MeshKind::Obj;
        r.expect_keys({"mesh", "material", "shading", "transform"});
        o.file = resolve(scene.dir, name);
        std::error_code ec;
        if (!fs::is_regular_file(o.file, ec))
            mesh.fail("mesh file not found: " + o.file.string() + why_not(ec));
    } else {
        mesh.fail("unknown mesh '" + name +
                  "' (expected one of: sphere, plane, cube, torus, or a path to an .obj file)");
    }

    MeshParams& p = o.params;
    if (auto v = r.find("radius")) p.radius = v->number_in(0.0f, kInf, true, false);
    if (auto v = r.find("size")) p.size = v->number_in(0.0f, kInf, true, false);
    if (auto v = r.find("major_radius")) p.major_radius = v->number_in(0.0f, kInf, true, false);
    if (auto v = r.find("minor_radius")) p.minor_radius = v->number_in(0.0f, kInf, true, false);
    if (auto v = r.find("segments")) p.segments = v->integer(3, kMaxTessellation);
    if (auto v = r.find("rings")) p.rings = v->integer(o.kind == MeshKind::Torus ? 3 : 2, kMaxTessellation);
    if (auto v = r.find("subdivisions")) {
        if (o.kind == MeshKind::Sphere) {
            if (r.find("segments") || r.find("rings"))
                v->fail("give either subdivisions or segments/rings, not both");
            p.segments = v->integer(3, kMaxTessellation);
            p.rings = std::max(2, p.segments / 2);
        } else {
            p.subdivisions = v->integer(1, kMaxTessellation);
        }
    }

    JsonReader mat = r.at("material");
    o.material = mat.string();
    if (!scene.materials.count(o.material)) {
        std::string defined;
        for (const auto& [k, m] : scene.materials) defined += (defined.empty() ? "" : ", ") + k;
        mat.fail("unknown material '" + o.material + "' (" +
                 (defined.empty() ? std::string("no materials are defined") : "defined: " + defined) + ")");
    }
    if (auto v = r.find("shading")) o.shading = parse_shading(*v);
    if (auto v = r.find("transform")) o.transform = parse_transform(*v);
    return o;
}

// nlohmann reports the byte offset just past the offending character; turn it into line:column.
std::string location_of(std::string_view text, size_t byte) {
    size_t pos = std::min(byte == 0 ? 0 : byte - 1, text.size());
    size_t line = 1, line_start = 0;
    for (size_t i = 0; i < pos; ++i)
        if (text[i] == '\n') ++line, line_start = i + 1;
    return std::to_string(line) + ":" + std::to_string(pos - line_start + 1);
}

// Drops nlohmann's "[json.exception.parse_error.101] parse error at line 3, column 5: " prefix.
std::string strip_nlohmann_prefix(std::string msg) {
    size_t col = msg.find(", column ");
    if (col != std::string::npos) {
        size_t colon = msg.find(": ", col);
        if (colon != std::string::npos) return msg.substr(colon + 2);
    }
    size_t bracket = msg.find("] ");
    return bracket == std::string::npos ? msg : msg.substr(bracket + 2);
}

// JSON keeps the last of two equal keys in an object; a scene that says a thing twice is an error
// (the first value would be dropped without a word). nlohmann reports keys through its parser
// callback, with no position: the error names the object by its JSON pointer.
class DuplicateKeyCheck {
  public:
    explicit DuplicateKeyCheck(std::string name) : name_(std::move(name)) {}
    bool operator()(int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        using E = nlohmann::json::parse_event_t;
        switch (event) {
        case E::object_start: frames_.push_back({true}); break;
        case E::array_start: frames_.push_back({false}); break;
        case E::object_end:
        case E::array_end:
            frames_.pop_back();
            element_done();
            break;
        case E::key: {
            Frame& f = frames_.back();
            const std::string key = parsed.get<std::string>();
            if (!f.keys.insert(key).second)
                throw SceneError(name_ + ": error: " + pointer() + ": duplicate key '" + key +
                                 "' (JSON would keep only the last; write it once)");
            f.key = key;
            break;
        }
        case E::value: element_done(); break;
        }
        return true;
    }

  private:
    struct Frame {
        bool object;
        std::set<std::string> keys{};
        std::string key{};
        size_t index = 0;
    };
    void element_done() {
        if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;
    }
    std::string pointer() const { // of the innermost object (RFC 6901 escapes)
        std::string p;
        for (size_t i = 0; i + 1 < frames_.size(); ++i) {
            std::string c = frames_[i].object ? frames_[i].key : std::to_string(frames_[i].index);
            std::string esc;
            for (char ch : c) esc += ch == '~' ? "~0" : ch == '/' ? "~1" : std::string(1, ch);
            p += "/" + esc;
        }
        return p.empty() ? "/" : p;
    }
    std::string name_;
    std::vector<Frame> frames_;
};

} // namespace

Scene parse_scene(std::string_view text, fs::path dir, std::string_view name_view) {
    std::string name(name_view);
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(text.begin(), text.end(), DuplicateKeyCheck(name), true,
                                    /*ignore_comments=*/true);
    } catch (const nlohmann::json::parse_error& e) {
        throw SceneError(name + ":" + location_of(text, e.byte) +
                         ": error: " + strip_nlohmann_prefix(e.what()));
    } catch (const nlohmann::json::out_of_range& e) {
        // "number overflow parsing '1e400'": no position from nlohmann, so find the number's text
        std::string msg = strip_nlohmann_prefix(e.what()), where;
        const size_t a = msg.find('\''), b = a == std::string::npos ? a : msg.find('\'', a + 1);
        if (b != std::string::npos)
            if (size_t at = text.find(msg.substr(a + 1, b - a - 1)); at != std::string_view::npos)
                where = ":" + location_of(text, at + 1);
        throw SceneError(name + where + ": error: " + msg + " (beyond the range of a double)");
    }
    Scene scene;
    scene.dir = fs::absolute(dir.empty() ? fs::current_path() : dir).lexically_normal();
    JsonReader root(doc, "", name);
    root.expect_keys({"image", "camera", "shading", "math", "env_samples", "env_scheme", "tessellation",
                      "negative_radiance", "lights", "materials", "objects"});
    if (auto v = root.find("image")) scene.image = parse_image(*v);
    if (auto v = root.find("math"))
        scene.quality.math = choose<MathPolicy>(
            *v, {{"exact", MathPolicy::Exact}, {"fast", MathPolicy::Fast}, {"double", MathPolicy::Double}},
            "math policy");
    if (auto v = root.find("env_samples")) scene.quality.env_samples = v->integer(1, kMaxEnvSamples);
    if (auto v = root.find("env_scheme")) {
        const std::string name = v->string();
        if (auto s = env_scheme_from_name(name))
            scene.quality.env_scheme = *s;
        else
            v->fail("unknown environment sampling scheme '" + name + "' (schemes: " + env_scheme_names() +
                    ")");
    }
    if (auto v = root.find("tessellation")) {
        scene.quality.tessellation = v->number();
        if (!(scene.quality.tessellation >= 0.125 && scene.quality.tessellation <= 16))
            v->fail("tessellation must be in [0.125, 16]");
    }
    if (auto v = root.find("negative_radiance"))
        scene.clamp_negative = choose<bool>(*v, {{"keep", false}, {"clamp", true}}, "negative_radiance");
    scene.camera = parse_camera(root.at("camera"));
    if (auto v = root.find("shading")) scene.shading = parse_shading(*v);
    if (auto v = root.find("lights"))
        for (const JsonReader& l : v->elements()) scene.lights.push_back(parse_light(l));
    if (auto v = root.find("materials"))
        for (const auto& [key, m] : v->members()) {
            if (key.empty()) m.fail("material names must be non-empty");
            scene.materials.emplace(key, parse_material(m, scene.dir));
        }
    for (const JsonReader& o : root.at("objects").elements()) scene.objects.push_back(parse_object(o, scene));
    return scene;
}

Scene load_scene(const fs::path& path) {
    // A material source given where a scene belongs is the likeliest slip; JSON's "invalid literal"
    // at 1:1 would not say what to do instead.
    const std::string ext = path.extension().string();
    if (ext == ".lobe" || ext == ".brdf")
        throw SceneError(path.string() +
                         ": error: this is a material source, not a scene (a JSON file, "
                         "docs/scene.md); to see it on a lit sphere: `lobe plot " +
                         path.string() +
                         " --sphere -o OUT.png`, or name it as a material's \"shader\" in a scene");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SceneError(path.string() + ": error: cannot open scene file");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw SceneError(path.string() + ": error: cannot read scene file");
    fs::path dir = fs::absolute(path).parent_path();
    return parse_scene(text.str(), dir, path.string());
}

const char* to_string(Shading s) {
    switch (s) {
    case Shading::Flat: return "flat";
    case Shading::Gouraud: return "gouraud";
    case Shading::Phong: return "phong";
    }
    return "?";
}

const char* to_string(LightType t) {
    switch (t) {
    case LightType::Directional: return "directional";
    case LightType::Point: return "point";
    case LightType::Spot: return "spot";
    case LightType::Ambient: return "ambient";
    case LightType::Environment: return "environment";
    }
    return "?";
}

} // namespace lobe
