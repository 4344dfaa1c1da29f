#pragma once
// Typed reading of a JSON object for scene files: every getter checks the
// type, and checkKeys rejects keys it does not know. Messages read
// "<file>: <path>: expected ..., found ...", e.g.
// "cathedral.json: lights[2].color: expected an array of 3 numbers, found string".
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "engine/core/result.hpp"

namespace fovea::scene {

class JsonObject {
 public:
  // Fails unless `value` is an object.
  static core::Result<JsonObject> from(const nlohmann::json& value, std::string file,
                                       std::string path);

  core::Result<void> checkKeys(std::initializer_list<std::string_view> known) const;
  bool has(std::string_view key) const { return value_->contains(key); }

  // Each returns nullopt when the key is absent and an error on a wrong type.
  core::Result<std::optional<std::string>> string(std::string_view key) const;
  core::Result<std::optional<double>> number(std::string_view key) const;
  core::Result<std::optional<glm::vec2>> vec2(std::string_view key) const;
  core::Result<std::optional<glm::vec3>> vec3(std::string_view key) const;
  core::Result<std::optional<glm::vec4>> vec4(std::string_view key) const;
  core::Result<std::vector<std::string>> strings(std::string_view key) const;
  // The elements of an array of objects (empty when absent).
  core::Result<std::vector<JsonObject>> objects(std::string_view key) const;
  core::Result<std::optional<JsonObject>> object(std::string_view key) const;

  // A failure at this object or one of its keys.
  template <class... Parts>
  std::unexpected<core::Error> fail(std::string_view key, const Parts&... parts) const {
    return core::fail(file_, ": ", pathOf(key), ": ", parts...);
  }
  std::string pathOf(std::string_view key) const;
  const std::string& file() const { return file_; }

 private:
  JsonObject(const nlohmann::json& value, std::string file, std::string path)
      : value_(&value), file_(std::move(file)), path_(std::move(path)) {}
  template <int N>
  core::Result<std::optional<glm::vec<N, float>>> vector(std::string_view key) const;

  const nlohmann::json* value_;
  std::string file_;
  std::string path_;
};

}  // namespace fovea::scene
