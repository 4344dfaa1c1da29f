#include "engine/scene/scene_json.hpp"

#include <cmath>

namespace fovea::scene {

core::Result<JsonObject> JsonObject::from(const nlohmann::json& value, std::string file,
                                          std::string path) {
  if (!value.is_object()) {
    return core::fail(file, ": ", path.empty() ? "top level" : path, ": expected an object, found ",
                      value.type_name());
  }
  return JsonObject(value, std::move(file), std::move(path));
}

std::string JsonObject::pathOf(std::string_view key) const {
  if (key.empty()) return path_.empty() ? "top level" : path_;
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

core::Result<void> JsonObject::checkKeys(std::initializer_list<std::string_view> known) const {
  for (const auto& [key, value] : value_->items()) {
    bool found = false;
    for (std::string_view k : known) found = found || k == key;
    if (!found) {
      std::string list;
      for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      return fail("", "unknown key \"", key, "\" (known keys: ", list, ")");
    }
  }
  return {};
}

core::Result<std::optional<std::string>> JsonObject::string(std::string_view key) const {
  if (!has(key)) return std::optional<std::string>{};
  const auto& v = (*value_)[std::string(key)];
  if (!v.is_string()) return fail(key, "expected a string, found ", v.type_name());
  return std::optional<std::string>{v.get<std::string>()};
}

core::Result<std::optional<double>> JsonObject::number(std::string_view key) const {
  if (!has(key)) return std::optional<double>{};
  const auto& v = (*value_)[std::string(key)];
  if (!v.is_number()) return fail(key, "expected a number, found ", v.type_name());
  const double d = v.get<double>();
  if (!std::isfinite(d)) return fail(key, "expected a finite number, found ", d);
  return std::optional<double>{d};
}

template <int N>
core::Result<std::optional<glm::vec<N, float>>> JsonObject::vector(std::string_view key) const {
  using Vec = glm::vec<N, float>;
  if (!has(key)) return std::optional<Vec>{};
  const auto& v = (*value_)[std::string(key)];
  auto wrong = [&](const std::string& found) {
    return fail(key, "expected an array of ", N, " numbers, found ", found);
  };
  if (!v.is_array()) return wrong(v.type_name());
  if (v.size() != N) return wrong(core::concat("an array of ", v.size()));
  Vec out(0.0f);
  for (int i = 0; i < N; ++i) {
    if (!v[i].is_number()) return wrong(core::concat(v[i].type_name(), " at [", i, "]"));
    out[i] = v[i].get<float>();
    if (!std::isfinite(out[i])) return wrong("a non-finite number");
  }
  return std::optional<Vec>{out};
}

core::Result<std::optional<glm::vec2>> JsonObject::vec2(std::string_view key) const {
  return vector<2>(key);
}
core::Result<std::optional<glm::vec3>> JsonObject::vec3(std::string_view key) const {
  return vector<3>(key);
}
core::Result<std::optional<glm::vec4>> JsonObject::vec4(std::string_view key) const {
  return vector<4>(key);
}

core::Result<std::vector<std::string>> JsonObject::strings(std::string_view key) const {
  std::vector<std::string> out;
  if (!has(key)) return out;
  const auto& v = (*value_)[std::string(key)];
  if (!v.is_array()) return fail(key, "expected an array of strings, found ", v.type_name());
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_string()) {
      return core::fail(file_, ": ", pathOf(key), "[", i, "]: expected a string, found ",
                        v[i].type_name());
    }
    out.push_back(v[i].get<std::string>());
  }
  return out;
}

core::Result<std::vector<JsonObject>> JsonObject::objects(std::string_view key) const {
  std::vector<JsonObject> out;
  if (!has(key)) return out;
  const auto& v = (*value_)[std::string(key)];
  if (!v.is_array()) return fail(key, "expected an array of objects, found ", v.type_name());
  for (std::size_t i = 0; i < v.size(); ++i) {
    auto element = from(v[i], file_, core::concat(pathOf(key), "[", i, "]"));
    if (!element) return std::unexpected(element.error());
    out.push_back(*element);
  }
  return out;
}

core::Result<std::optional<JsonObject>> JsonObject::object(std::string_view key) const {
  if (!has(key)) return std::optional<JsonObject>{};
  auto element = from((*value_)[std::string(key)], file_, pathOf(key));
  if (!element) return std::unexpected(element.error());
  return std::optional<JsonObject>{*element};
}

}  // namespace fovea::scene
