#include "runtime/scene/json_reader.h"

#include "runtime/scene/scene_error.h"

#include <cmath>
#include <sstream>

namespace lobe::detail {

namespace {

// RFC 6901: '~' -> "~0", '/' -> "~1".
std::string escape_pointer(std::string_view key) {
    std::string out;
    for (char c : key) {
        if (c == '~')
            out += "~0";
        else if (c == '/')
            out += "~1";
        else
            out += c;
    }
    return out;
}

std::string format_number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

const char* article_type(const nlohmann::json& v) {
    switch (v.type()) {
    case nlohmann::json::value_t::object: return "an object";
    case nlohmann::json::value_t::array: return "an array";
    case nlohmann::json::value_t::string: return "a string";
    case nlohmann::json::value_t::boolean: return "a boolean";
    case nlohmann::json::value_t::null: return "null";
    default: return "a number";
    }
}

} // namespace

std::string join(std::initializer_list<std::string_view> words) {
    std::string out;
    for (std::string_view w : words) {
        if (!out.empty()) out += ", ";
        out += w;
    }
    return out;
}

void JsonReader::fail(const std::string& message) const {
    std::string where = path_.empty() ? std::string() : path_ + ": ";
    throw SceneError(*name_ + ": error: " + where + message);
}

std::string JsonReader::excerpt() const {
    std::string s = value_->dump();
    if (s.size() > 40) s = s.substr(0, 37) + "...";
    return s;
}

void JsonReader::expect_object() const {
    if (!value_->is_object()) fail(std::string("expected an object, got ") + article_type(*value_));
}

void JsonReader::expect_keys(std::initializer_list<std::string_view> allowed) const {
    expect_object();
    for (const auto& [key, v] : value_->items()) {
        bool known = false;
        for (std::string_view a : allowed) known = known || a == key;
        if (!known) child(key).fail("unknown key (expected one of: " + join(allowed) + ")");
    }
}

JsonReader JsonReader::child(std::string_view key) const {
    return JsonReader(value_->at(std::string(key)), path_ + "/" + escape_pointer(key), *name_);
}

std::optional<JsonReader> JsonReader::find(std::string_view key) const {
    expect_object();
    if (!value_->contains(key)) return std::nullopt;
    return child(key);
}

JsonReader JsonReader::at(std::string_view key) const {
    auto r = find(key);
    if (!r) fail("missing required key '" + std::string(key) + "'");
    return *r;
}

std::vector<std::pair<std::string, JsonReader>> JsonReader::members() const {
    expect_object();
    std::vector<std::pair<std::string, JsonReader>> out;
    for (const auto& [key, v] : value_->items()) out.emplace_back(key, child(key));
    return out;
}

std::vector<JsonReader> JsonReader::elements() const {
    if (!value_->is_array()) fail(std::string("expected an array, got ") + article_type(*value_));
    std::vector<JsonReader> out;
    for (size_t i = 0; i < value_->size(); ++i)
        out.emplace_back((*value_)[i], path_ + "/" + std::to_string(i), *name_);
    return out;
}

float JsonReader::number() const {
    if (!value_->is_number())
        fail(std::string("expected a number, got ") + article_type(*value_) + " (" + excerpt() + ")");
    float v = float(value_->get<double>());
    if (!std::isfinite(v)) fail("number out of range (" + excerpt() + ")");
    return v;
}

float JsonReader::number_in(float lo, float hi, bool lo_open, bool hi_open) const {
    float v = number();
    bool ok = (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    if (ok) return v;
    std::string range;
    if (std::isinf(hi))
        range = std::string(lo_open ? "> " : ">= ") + format_number(lo);
    else
        range = std::string("in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
                (hi_open ? ")" : "]");
    fail("must be " + range + " (got " + excerpt() + ")");
}

int JsonReader::integer(int lo, int hi) const {
    if (!value_->is_number())
        fail(std::string("expected an integer, got ") + article_type(*value_) + " (" + excerpt() + ")");
    double d = value_->get<double>();
    if (d != std::floor(d)) fail("expected an integer (got " + excerpt() + ")");
    if (d < lo || d > hi)
        fail("must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got " + excerpt() + ")");
    return int(d);
}

bool JsonReader::boolean() const {
    if (!value_->is_boolean()) fail(std::string("expected a boolean, got ") + article_type(*value_));
    return value_->get<bool>();
}

std::string JsonReader::string() const {
    if (!value_->is_string())
        fail(std::string("expected a string, got ") + article_type(*value_) + " (" + excerpt() + ")");
    return value_->get<std::string>();
}

glm::vec3 JsonReader::vec3() const {
    if (!value_->is_array() || value_->size() != 3) {
        std::string got = value_->is_array() ? std::to_string(value_->size()) + " elements"
                                             : std::string(article_type(*value_));
        fail("expected an array of 3 numbers (got " + got + ")");
    }
    std::vector<JsonReader> e = elements();
    return {e[0].number(), e[1].number(), e[2].number()};
}

glm::vec3 JsonReader::color() const {
    glm::vec3 c = vec3();
    std::vector<JsonReader> e = elements();
    for (int i = 0; i < 3; ++i)
        if (c[i] < 0.0f) e[size_t(i)].fail("must be >= 0 (got " + e[size_t(i)].excerpt() + ")");
    return c;
}

} // namespace lobe::detail
