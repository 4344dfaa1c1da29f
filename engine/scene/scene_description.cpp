#include "engine/scene/scene_description.hpp"

#include <cmath>
#include <numbers>

#include "engine/core/data_dir.hpp"
#include "engine/core/file.hpp"
#include "engine/scene/scene_json.hpp"

namespace fovea::scene {
namespace {

constexpr float degToRad = std::numbers::pi_v<float> / 180.0f;

// Unwraps a Result into `out`, or returns its error from the calling function.
#define FOVEA_TRY_ASSIGN(out, expr)                                          \
  do {                                                                       \
    auto fovea_try_result = (expr);                                          \
    if (!fovea_try_result) return std::unexpected(fovea_try_result.error()); \
    out = std::move(*fovea_try_result);                                      \
  } while (false)

// R = Rz · Ry · Rx: rotate about X first, then Y, then Z (all in degrees).
glm::quat fromEulerDeg(const glm::vec3& deg) {
  const glm::quat x = glm::angleAxis(deg.x * degToRad, glm::vec3(1, 0, 0));
  const glm::quat y = glm::angleAxis(deg.y * degToRad, glm::vec3(0, 1, 0));
  const glm::quat z = glm::angleAxis(deg.z * degToRad, glm::vec3(0, 0, 1));
  return z * y * x;
}

// Orientation whose −Z looks from `eye` at `target`, +Y up as far as possible.
core::Result<glm::quat> lookAt(const JsonObject& o, const glm::vec3& eye, const glm::vec3& target) {
  const glm::vec3 forward = target - eye;
  if (glm::length(forward) < 1e-6f) return o.fail("look_at", "is the same point as position");
  const glm::vec3 f = glm::normalize(forward);
  glm::vec3 up(0, 1, 0);
  if (std::abs(glm::dot(f, up)) > 0.999f) up = glm::vec3(0, 0, -1);  // looking straight up/down
  const glm::vec3 right = glm::normalize(glm::cross(f, up));
  const glm::vec3 trueUp = glm::cross(right, f);
  return glm::quat_cast(glm::mat3(right, trueUp, -f));
}

// "orientation": [x, y, z, w] or "look_at": [x, y, z] (relative to `position`).
core::Result<glm::quat> readOrientation(const JsonObject& o, const glm::vec3& position) {
  std::optional<glm::vec4> q;
  std::optional<glm::vec3> target;
  FOVEA_TRY_ASSIGN(q, o.vec4("orientation"));
  FOVEA_TRY_ASSIGN(target, o.vec3("look_at"));
  if (q && target) return o.fail("", "give either \"orientation\" or \"look_at\", not both");
  if (target) return lookAt(o, position, *target);
  if (!q) return glm::quat(1, 0, 0, 0);
  const glm::quat result(q->w, q->x, q->y, q->z);  // file order x, y, z, w as in glTF
  if (glm::length(result) < 1e-6f) return o.fail("orientation", "is a zero quaternion");
  return glm::normalize(result);
}

core::Result<float> positive(const JsonObject& o, std::string_view key, float fallback) {
  std::optional<double> v;
  FOVEA_TRY_ASSIGN(v, o.number(key));
  if (!v) return fallback;
  if (*v <= 0.0) return o.fail(key, "expected a positive number, found ", *v);
  return static_cast<float>(*v);
}

core::Result<SceneGltf> readGltf(const JsonObject& o, const std::filesystem::path& sceneDir,
                                 const ScenePlaceholders& placeholders) {
  if (auto k = o.checkKeys({"file", "translation", "rotation_deg", "scale", "missing_hint"}); !k)
    return std::unexpected(k.error());
  SceneGltf g;
  std::optional<std::string> file;
  FOVEA_TRY_ASSIGN(file, o.string("file"));
  if (!file) return o.fail("", "missing key \"file\"");
  g.fileAsWritten = *file;
  auto expanded = expandScenePath(*file, sceneDir, placeholders);
  if (!expanded) return o.fail("file", expanded.error().message);
  g.file = *expanded;
  std::optional<glm::vec3> v;
  FOVEA_TRY_ASSIGN(v, o.vec3("translation"));
  if (v) g.translation = *v;
  FOVEA_TRY_ASSIGN(v, o.vec3("rotation_deg"));
  if (v) g.rotation = fromEulerDeg(*v);
  // "scale": one number (uniform) or three.
  if (o.has("scale")) {
    std::optional<double> uniform;
    if (auto n = o.number("scale"); n) {
      uniform = *n;
      g.scale = glm::vec3(static_cast<float>(*uniform));
    } else {
      auto three = o.vec3("scale");
      if (!three) return o.fail("scale", "expected a number or an array of 3 numbers");
      g.scale = **three;
    }
    if (g.scale.x <= 0 || g.scale.y <= 0 || g.scale.z <= 0)
      return o.fail("scale", "expected positive factors");
  }
  std::optional<std::string> hint;
  FOVEA_TRY_ASSIGN(hint, o.string("missing_hint"));
  if (hint) g.missingHint = *hint;
  return g;
}

core::Result<SceneLight> readLight(const JsonObject& o) {
  if (auto k = o.checkKeys({"name", "type", "color", "intensity", "position", "direction",
                            "range_m", "inner_cone_deg", "outer_cone_deg"});
      !k)
    return std::unexpected(k.error());
  SceneLight l;
  std::optional<std::string> s;
  FOVEA_TRY_ASSIGN(s, o.string("name"));
  if (s) l.name = *s;
  FOVEA_TRY_ASSIGN(s, o.string("type"));
  if (!s) return o.fail("", "missing key \"type\" (directional, point or spot)");
  if (*s == "directional") {
    l.light.type = LightType::directional;
  } else if (*s == "point") {
    l.light.type = LightType::point;
  } else if (*s == "spot") {
    l.light.type = LightType::spot;
  } else {
    return o.fail("type", "expected \"directional\", \"point\" or \"spot\", found \"", *s, "\"");
  }
  std::optional<glm::vec3> v;
  FOVEA_TRY_ASSIGN(v, o.vec3("color"));
  if (v) l.light.color = *v;
  FOVEA_TRY_ASSIGN(v, o.vec3("position"));
  if (v) l.position = *v;
  FOVEA_TRY_ASSIGN(v, o.vec3("direction"));
  if (v) {
    if (glm::length(*v) < 1e-6f) return o.fail("direction", "is a zero vector");
    l.direction = glm::normalize(*v);
  }
  std::optional<double> n;
  FOVEA_TRY_ASSIGN(n, o.number("intensity"));
  if (n) {
    if (*n < 0) return o.fail("intensity", "expected a number >= 0, found ", *n);
    l.light.intensity = static_cast<float>(*n);
  }
  FOVEA_TRY_ASSIGN(n, o.number("range_m"));
  if (n) {
    if (*n < 0) return o.fail("range_m", "expected a number >= 0 (0: unlimited), found ", *n);
    l.light.rangeM = static_cast<float>(*n);
  }
  FOVEA_TRY_ASSIGN(n, o.number("inner_cone_deg"));
  if (n) l.light.innerConeRad = static_cast<float>(*n) * degToRad;
  FOVEA_TRY_ASSIGN(n, o.number("outer_cone_deg"));
  if (n) l.light.outerConeRad = static_cast<float>(*n) * degToRad;
  if (l.light.innerConeRad < 0 || l.light.outerConeRad <= l.light.innerConeRad ||
      l.light.outerConeRad > std::numbers::pi_v<float> / 2) {
    return o.fail("outer_cone_deg", "expected 0 <= inner_cone_deg < outer_cone_deg <= 90");
  }
  return l;
}

core::Result<SceneCamera> readCamera(const JsonObject& o) {
  if (auto k =
          o.checkKeys({"name", "position", "orientation", "look_at", "vertical_fov_deg", "near_m"});
      !k)
    return std::unexpected(k.error());
  SceneCamera c;
  std::optional<std::string> s;
  FOVEA_TRY_ASSIGN(s, o.string("name"));
  if (s) c.name = *s;
  std::optional<glm::vec3> v;
  FOVEA_TRY_ASSIGN(v, o.vec3("position"));
  if (v) c.position = *v;
  FOVEA_TRY_ASSIGN(c.orientation, readOrientation(o, c.position));
  float fovDeg;
  FOVEA_TRY_ASSIGN(fovDeg, positive(o, "vertical_fov_deg", 60.0f));
  if (fovDeg >= 180.0f) return o.fail("vertical_fov_deg", "expected less than 180, found ", fovDeg);
  c.verticalFovRad = fovDeg * degToRad;
  FOVEA_TRY_ASSIGN(c.nearM, positive(o, "near_m", 0.05f));
  return c;
}

core::Result<CameraPathDescription> readCameraPath(const JsonObject& o) {
  if (auto k = o.checkKeys({"name", "keyframes"}); !k) return std::unexpected(k.error());
  CameraPathDescription path;
  std::optional<std::string> s;
  FOVEA_TRY_ASSIGN(s, o.string("name"));
  if (s) path.name = *s;
  std::vector<JsonObject> keyframes;
  FOVEA_TRY_ASSIGN(keyframes, o.objects("keyframes"));
  if (keyframes.size() < 2)
    return o.fail("keyframes", "expected at least 2 keyframes, found ", keyframes.size());
  for (const JsonObject& k : keyframes) {
    if (auto keys = k.checkKeys({"time_sec", "position", "orientation", "look_at"}); !keys)
      return std::unexpected(keys.error());
    anim::CameraKeyframe frame;
    std::optional<double> t;
    FOVEA_TRY_ASSIGN(t, k.number("time_sec"));
    if (!t) return k.fail("", "missing key \"time_sec\"");
    frame.timeSec = *t;
    if (!path.keyframes.empty() && frame.timeSec <= path.keyframes.back().timeSec) {
      return k.fail("time_sec", "expected a time after the previous keyframe's ",
                    path.keyframes.back().timeSec, ", found ", frame.timeSec);
    }
    std::optional<glm::vec3> p;
    FOVEA_TRY_ASSIGN(p, k.vec3("position"));
    if (!p) return k.fail("", "missing key \"position\"");
    frame.position = *p;
    FOVEA_TRY_ASSIGN(frame.orientation, readOrientation(k, frame.position));
    path.keyframes.push_back(frame);
  }
  return path;
}

core::Result<SceneDisplay> readDisplay(const JsonObject& o) {
  if (auto k = o.checkKeys({"width_cm", "height_cm", "distance_cm", "resolution_px"}); !k)
    return std::unexpected(k.error());
  SceneDisplay d;
  FOVEA_TRY_ASSIGN(d.widthCm, positive(o, "width_cm", d.widthCm));
  FOVEA_TRY_ASSIGN(d.heightCm, positive(o, "height_cm", d.heightCm));
  FOVEA_TRY_ASSIGN(d.distanceCm, positive(o, "distance_cm", d.distanceCm));
  std::optional<glm::vec2> r;
  FOVEA_TRY_ASSIGN(r, o.vec2("resolution_px"));
  if (r) {
    if (r->x < 1 || r->y < 1 || r->x != std::floor(r->x) || r->y != std::floor(r->y)) {
      return o.fail("resolution_px", "expected two positive whole numbers, found [", r->x, ", ",
                    r->y, "]");
    }
    d.resolutionPx = glm::ivec2(*r);
  }
  return d;
}

core::Result<SceneFeatures> readFeatures(const JsonObject& top) {
  std::vector<std::string> names;
  FOVEA_TRY_ASSIGN(names, top.strings("features"));
  SceneFeatures f;
  for (const std::string& name : names) {
    if (name == "textured") {
      f.textured = true;
    } else if (name == "specular") {
      f.specular = true;
    } else {
      return top.fail("features", "unknown feature \"", name, "\" (known: textured, specular)");
    }
  }
  return f;
}

// "ao": {"estimator": "hemisphere" | "gtao", "radius_m": M, "intensity": K},
// each value read or checked by engine/ao/ao_choice.hpp.
core::Result<ao::AoChoice> readAo(const JsonObject& o) {
  if (auto k = o.checkKeys({"estimator", "radius_m", "intensity"}); !k)
    return std::unexpected(k.error());
  ao::AoChoice choice;
  std::optional<std::string> estimator;
  FOVEA_TRY_ASSIGN(estimator, o.string("estimator"));
  if (estimator) {
    auto read = ao::readAoEstimator(*estimator);
    if (!read) return o.fail("estimator", read.error().message);
    choice.estimator = *read;
  }
  std::optional<double> n;
  FOVEA_TRY_ASSIGN(n, o.number("radius_m"));
  if (n) {
    auto radius = ao::checkAoRadiusM(*n);
    if (!radius) return o.fail("radius_m", radius.error().message);
    choice.radiusM = *radius;
  }
  FOVEA_TRY_ASSIGN(n, o.number("intensity"));
  if (n) {
    auto intensity = ao::checkAoIntensity(*n);
    if (!intensity) return o.fail("intensity", intensity.error().message);
    choice.intensity = *intensity;
  }
  return choice;
}

// A finite number or three, each >= 0: radiance.
core::Result<std::optional<glm::vec3>> radiance(const JsonObject& o, std::string_view key) {
  std::optional<glm::vec3> rgb;
  if (auto single = o.number(key); single && *single) {
    rgb = glm::vec3(static_cast<float>(**single));
  } else if (!single) {
    auto triple = o.vec3(key);
    if (!triple)
      return o.fail(key, "expected a radiance: a number or [r, g, b], each finite and >= 0");
    rgb = *triple;
  }
  if (rgb && (!glm::all(glm::greaterThanEqual(*rgb, glm::vec3(0.0f))) ||
              !std::isfinite(rgb->x + rgb->y + rgb->z)))
    return o.fail(key, "expected a radiance: each of r, g, b finite and >= 0, found [", rgb->x,
                  ", ", rgb->y, ", ", rgb->z, "]");
  return rgb;
}

// "look": {"exposure": E | "auto", "auto_exposure_key": K, "ambient": A,
// "sky_color": [r, g, b]}.
core::Result<SceneLook> readLook(const JsonObject& o) {
  if (auto k = o.checkKeys({"exposure", "auto_exposure_key", "ambient", "sky_color"}); !k)
    return std::unexpected(k.error());
  SceneLook look;
  if (auto fixed = o.number("exposure"); !fixed) {
    auto text = o.string("exposure");
    if (!text || !*text || **text != "auto")
      return o.fail("exposure", "expected a positive finite number or \"auto\"");
  } else if (*fixed) {
    if (!(**fixed > 0.0) || !std::isfinite(**fixed) || **fixed > 1e6)
      return o.fail("exposure", "expected a number in (0, 1e6] or \"auto\", found ", **fixed);
    look.exposure = static_cast<float>(**fixed);
  }
  std::optional<double> key;
  FOVEA_TRY_ASSIGN(key, o.number("auto_exposure_key"));
  if (key) {
    if (!(*key > 0.0) || *key > 1.0)
      return o.fail("auto_exposure_key",
                    "expected a number in (0, 1] (0.18 maps the log-average to middle grey), "
                    "found ",
                    *key);
    look.autoExposureKey = static_cast<float>(*key);
  }
  FOVEA_TRY_ASSIGN(look.ambient, radiance(o, "ambient"));
  FOVEA_TRY_ASSIGN(look.skyColor, radiance(o, "sky_color"));
  return look;
}

}  // namespace

core::Result<std::filesystem::path> expandScenePath(std::string_view text,
                                                    const std::filesystem::path& sceneDir,
                                                    const ScenePlaceholders& placeholders) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (text.substr(i, 2) != "${") {
      out += text[i++];
      continue;
    }
    const std::size_t close = text.find('}', i);
    if (close == std::string_view::npos) {
      return core::fail("\"", text, "\": unclosed \"${\"");
    }
    const std::string_view name = text.substr(i + 2, close - i - 2);
    const std::filesystem::path* value = nullptr;
    if (name == "build") value = &placeholders.buildDir;
    if (name == "source") value = &placeholders.sourceDir;
    if (name == "scene_dir") value = &sceneDir;
    if (value == nullptr) {
      return core::fail("\"", text, "\": unknown placeholder ${", name,
                        "} (known: ${build}, ${source}, ${scene_dir})");
    }
    if (value->empty()) {
      return core::fail("\"", text, "\": ${", name,
                        "} is not set by the program loading the scene");
    }
    out += value->string();
    i = close + 1;
  }
  std::filesystem::path path(out);
  if (path.is_relative()) path = sceneDir / path;
  return path.lexically_normal();
}

core::Result<SceneDescription> parseSceneDescription(std::string_view json,
                                                     const std::filesystem::path& file,
                                                     const ScenePlaceholders& placeholders) {
  const std::string name = file.string();
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(json);
  } catch (const nlohmann::json::exception& error) {
    // parse_error, and out_of_range for a number beyond a double (1e999).
    return core::fail(name, ": not valid JSON: ", error.what());
  }
  auto topLevel = JsonObject::from(document, name, "");
  if (!topLevel) return std::unexpected(topLevel.error());
  const JsonObject& o = *topLevel;
  if (auto k =
          o.checkKeys({"name", "description", "gltf", "lights", "cameras", "active_camera",
                       "camera_paths", "display", "default_gaze_px", "features", "ao", "look"});
      !k)
    return std::unexpected(k.error());

  SceneDescription scene;
  // Absolute, so that a file named without a folder ("cathedral.json") still
  // has one for ${scene_dir}.
  std::error_code noCurrentDir;
  std::filesystem::path sceneDir = std::filesystem::absolute(file, noCurrentDir).parent_path();
  if (noCurrentDir) sceneDir = file.parent_path();
  std::optional<std::string> s;
  FOVEA_TRY_ASSIGN(s, o.string("name"));
  scene.name = s.value_or(file.stem().string());
  FOVEA_TRY_ASSIGN(s, o.string("description"));
  if (s) scene.description = *s;

  std::vector<JsonObject> list;
  FOVEA_TRY_ASSIGN(list, o.objects("gltf"));
  for (const JsonObject& g : list) {
    SceneGltf gltf;
    FOVEA_TRY_ASSIGN(gltf, readGltf(g, sceneDir, placeholders));
    scene.gltf.push_back(std::move(gltf));
  }
  FOVEA_TRY_ASSIGN(list, o.objects("lights"));
  for (const JsonObject& l : list) {
    SceneLight light;
    FOVEA_TRY_ASSIGN(light, readLight(l));
    scene.lights.push_back(std::move(light));
  }
  FOVEA_TRY_ASSIGN(list, o.objects("cameras"));
  for (const JsonObject& c : list) {
    SceneCamera camera;
    FOVEA_TRY_ASSIGN(camera, readCamera(c));
    scene.cameras.push_back(std::move(camera));
  }
  FOVEA_TRY_ASSIGN(s, o.string("active_camera"));
  if (s) {
    bool known = false;
    for (const SceneCamera& c : scene.cameras) known = known || c.name == *s;
    if (!known) return o.fail("active_camera", "no camera is named \"", *s, "\"");
    scene.activeCamera = *s;
  }
  FOVEA_TRY_ASSIGN(list, o.objects("camera_paths"));
  for (const JsonObject& p : list) {
    CameraPathDescription path;
    FOVEA_TRY_ASSIGN(path, readCameraPath(p));
    scene.cameraPaths.push_back(std::move(path));
  }
  std::optional<JsonObject> display;
  FOVEA_TRY_ASSIGN(display, o.object("display"));
  if (display) FOVEA_TRY_ASSIGN(scene.display, readDisplay(*display));
  FOVEA_TRY_ASSIGN(scene.defaultGazePx, o.vec2("default_gaze_px"));
  if (scene.defaultGazePx) {
    const glm::vec2 g = *scene.defaultGazePx;
    const glm::vec2 size(scene.display.resolutionPx);
    if (g.x < 0 || g.y < 0 || g.x >= size.x || g.y >= size.y) {
      return o.fail("default_gaze_px", "[", g.x, ", ", g.y, "] is outside the ", size.x, " x ",
                    size.y, " display");
    }
  }
  FOVEA_TRY_ASSIGN(scene.features, readFeatures(o));
  std::optional<JsonObject> ao;
  FOVEA_TRY_ASSIGN(ao, o.object("ao"));
  if (ao) FOVEA_TRY_ASSIGN(scene.ao, readAo(*ao));
  std::optional<JsonObject> look;
  FOVEA_TRY_ASSIGN(look, o.object("look"));
  if (look) FOVEA_TRY_ASSIGN(scene.look, readLook(*look));
  return scene;
}

std::filesystem::path sourceDir() { return core::dataDir(); }

core::Result<SceneDescription> loadSceneDescription(const std::filesystem::path& file,
                                                    const std::filesystem::path& buildDir) {
  auto text = core::readTextFile(file);
  if (!text) return std::unexpected(text.error());
  return parseSceneDescription(*text, file, {buildDir, sourceDir()});
}

core::Result<void> checkSceneFilesExist(const SceneDescription& scene,
                                        const std::filesystem::path& sceneFile) {
  for (std::size_t i = 0; i < scene.gltf.size(); ++i) {
    const SceneGltf& g = scene.gltf[i];
    std::error_code ec;
    if (!std::filesystem::exists(g.file, ec)) {
      return core::fail(sceneFile.string(), ": gltf[", i, "].file: ", g.file.string(),
                        " does not exist, so scene \"", scene.name, "\" is unavailable",
                        g.missingHint.empty() ? "" : "; ", g.missingHint);
    }
  }
  return {};
}

}  // namespace fovea::scene
