#include "tools/bench/scene_setup.hpp"

#include <cmath>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/scene/aabb.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::tools {
namespace {

scene::Aabb sceneBounds(ecs::World& world) {
  scene::Aabb bounds;
  world.view<scene::MeshRenderer>().each(
      [&](const scene::MeshRenderer& renderer) { bounds.extend(renderer.worldBounds); });
  return bounds;
}

}  // namespace

core::Result<glm::vec3> parseVec3(const std::string& text, const std::string& option) {
  std::istringstream in(text);
  glm::vec3 v;
  char comma1 = 0, comma2 = 0;
  if (!(in >> v.x >> comma1 >> v.y >> comma2 >> v.z) || comma1 != ',' || comma2 != ',' ||
      !in.eof() || !std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
    return core::fail(option, ": expected X,Y,Z (three numbers), found \"", text, "\"");
  return v;
}

core::Result<double> parsePositive(const std::string& text, const std::string& option,
                                   double maximum) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !(value > 0.0) || !(value <= maximum))
    return core::fail(option, ": expected a number in (0, ", maximum, "], found \"", text, "\"");
  return value;
}

core::Result<int> wholeNumberOption(const cli::Args& args, const std::string& name, int fallback) {
  const auto text = args.value(name);
  if (!text) return fallback;
  auto n = parsePositive(*text, "--" + name, 1 << 20);
  if (!n || *n != static_cast<int>(*n))
    return core::fail("--", name, ": expected a whole number from 1 to 1048576, found \"", *text,
                      "\"");
  return static_cast<int>(*n);
}

core::Result<ChosenCamera> chooseCamera(const cli::Args& args, LoadedScene& loaded) {
  ChosenCamera camera;
  if (auto fov = args.value("fov")) {
    auto degrees = parsePositive(*fov, "--fov", 179.0);
    if (!degrees) return std::unexpected(degrees.error());
    camera.verticalFovRad = static_cast<float>(*degrees * std::numbers::pi / 180.0);
  }
  const auto eye = args.value("eye");
  const auto lookAt = args.value("look-at");
  const auto index = args.value("camera");
  if (eye.has_value() != lookAt.has_value())
    return core::fail("--eye and --look-at go together; give both or neither");
  if (eye) {
    if (index) return core::fail("--camera and --eye/--look-at exclude each other");
    auto from = parseVec3(*eye, "--eye");
    if (!from) return std::unexpected(from.error());
    auto to = parseVec3(*lookAt, "--look-at");
    if (!to) return std::unexpected(to.error());
    if (glm::length(*to - *from) < 1e-6f) return core::fail("--look-at: the same point as --eye");
    const glm::vec3 forward = glm::normalize(*to - *from);
    const glm::vec3 up = std::abs(forward.y) > 0.999f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
    camera.world = glm::inverse(glm::lookAt(*from, *to, up));
    camera.what = "--eye " + *eye + " --look-at " + *lookAt;
    return camera;
  }
  ecs::Entity entity = ecs::nullEntity;
  if (index) {
    char* end = nullptr;
    const long n = std::strtol(index->c_str(), &end, 10);
    if (end == index->c_str() || *end != '\0' || n < 0 ||
        n >= static_cast<long>(loaded.cameras.size()))
      return core::fail("--camera: expected a camera index from 0 to ",
                        static_cast<long>(loaded.cameras.size()) - 1, " (the scene has ",
                        loaded.cameras.size(), " cameras), found \"", *index, "\"");
    entity = loaded.cameras[static_cast<std::size_t>(n)];
    camera.what = "camera " + *index;
  } else if (auto* active = loaded.world.tryResource<scene::ActiveCamera>()) {
    entity = active->entity;
    camera.what = "the active camera";
  } else if (!loaded.cameras.empty()) {
    entity = loaded.cameras.front();
    camera.what = "camera 0";
  }
  if (!entity.isNull()) {
    const auto& component = loaded.world.get<scene::Camera>(entity);
    if (!args.value("fov")) camera.verticalFovRad = component.verticalFovRad;
    camera.nearM = component.nearM;
    camera.world = loaded.world.get<scene::Transform>(entity).world;
    return camera;
  }
  // No camera anywhere: look at the bounds' centre from the front, slightly
  // above, far enough that the bounding sphere fits the vertical field.
  const scene::Aabb bounds = sceneBounds(loaded.world);
  if (bounds.isEmpty()) return core::fail("--scene: nothing to draw and no camera");
  const float radius = std::max(0.5f * glm::length(bounds.size()), 1e-3f);
  const float distance = radius / std::sin(0.5f * camera.verticalFovRad);
  const glm::vec3 center = bounds.center();
  const glm::vec3 from = center + distance * glm::normalize(glm::vec3(0.0f, 0.35f, 1.0f));
  camera.world = glm::inverse(glm::lookAt(from, center, glm::vec3(0, 1, 0)));
  camera.nearM = std::max(distance - radius, radius * 1e-3f) * 0.5f;
  camera.what = "a camera framing the bounds";
  return camera;
}

ChosenCamera sceneCamera(LoadedScene& loaded, std::size_t index) {
  const ecs::Entity entity = loaded.cameras.at(index);
  const auto& component = loaded.world.get<scene::Camera>(entity);
  ChosenCamera camera;
  camera.verticalFovRad = component.verticalFovRad;
  camera.nearM = component.nearM;
  camera.world = loaded.world.get<scene::Transform>(entity).world;
  camera.what = "camera " + std::to_string(index);
  return camera;
}

}  // namespace fovea::tools
