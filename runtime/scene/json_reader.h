// Checked, path-aware reading of a JSON document for the scene loader: every accessor either returns a
// valid value or throws a SceneError "<name>: error: <json pointer>: <what is wrong>".
#pragma once

#include <glm/glm.hpp>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lobe::detail {

class JsonReader {
  public:
    JsonReader(const nlohmann::json& value, std::string path, const std::string& name)
        : value_(&value), path_(std::move(path)), name_(&name) {}

    const nlohmann::json& value() const { return *value_; }
    const std::string& path() const { return path_; }
    [[noreturn]] void fail(const std::string& message) const;

    // Object access. expect_keys also checks that this is an object.
    void expect_keys(std::initializer_list<std::string_view> allowed) const;
    void expect_object() const;
    std::optional<JsonReader> find(std::string_view key) const;
    JsonReader at(std::string_view key) const; // required key
    std::vector<std::pair<std::string, JsonReader>> members() const;

    // Arrays.
    std::vector<JsonReader> elements() const;

    // Scalars.
    float number() const; // finite
    float number_in(float lo, float hi, bool lo_open, bool hi_open) const;
    int integer(int lo, int hi) const;
    bool boolean() const;
    std::string string() const;
    glm::vec3 vec3() const;  // array of 3 numbers
    glm::vec3 color() const; // 3 numbers >= 0

    // A short printable form of the value for messages.
    std::string excerpt() const;

  private:
    JsonReader child(std::string_view key) const;
    const nlohmann::json* value_;
    std::string path_;
    const std::string* name_;
};

// "a, b, c" for messages.
std::string join(std::initializer_list<std::string_view> words);

} // namespace lobe::detail
