#include "game/cathedral_props.hpp"

#include <cmath>
#include <numbers>

#include "engine/scene/light.hpp"
#include "engine/scene/node_name.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::game {
namespace {

bool startsWith(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}

// The lamp in the middle of the nave swings; its chain hangs from the vault.
constexpr const char* kSwingingLamp = "lamp_nave_2";
constexpr const char* kSwingingLight = "light_lamp_nave_2";
constexpr float kPivotY = 12.0f;

}  // namespace

float candleFlicker(double t, std::size_t seed) {
  const double phase = 1.7 * static_cast<double>(seed);
  const double wave = 0.5 * std::sin(7.3 * t + phase) + 0.3 * std::sin(13.1 * t + 2.0 * phase) +
                      0.2 * std::sin(23.7 * t + 3.0 * phase);  // in [−1, 1]
  return static_cast<float>(0.9 + 0.15 * wave);
}

float lampSwingAngle(double t) {
  return static_cast<float>(0.12 * std::sin(2.0 * std::numbers::pi * t / 3.2));
}

CathedralProps CathedralProps::find(ecs::World& world) {
  CathedralProps props;
  std::vector<std::pair<std::string, ecs::Entity>> named;
  world.view<scene::NodeName>().each(
      [&](ecs::Entity e, const scene::NodeName& name) { named.emplace_back(name.value, e); });
  for (const auto& [name, entity] : named) {
    if (!startsWith(name, "light_candle_") || !world.has<scene::Light>(entity)) continue;
    Candle candle;
    candle.name = name.substr(6);  // "candle_altar_0"
    candle.light = entity;
    candle.intensity = world.get<scene::Light>(entity).intensity;
    candle.positionM = glm::vec3(world.get<scene::Transform>(entity).world[3]);
    for (const auto& [other, e] : named)
      if (other == candle.name + "_flame") candle.flame = e;
    props.candles_.push_back(candle);
  }
  for (Candle& candle : props.candles_) {
    world.get<scene::Light>(candle.light).intensity = 0.0f;
    if (!candle.flame.isNull()) world.get<scene::Transform>(candle.flame).scale = glm::vec3(0.0f);
  }
  for (const auto& [name, entity] : named) {
    if (name != kSwingingLamp && name != std::string(kSwingingLamp) + "_frame" &&
        name != kSwingingLight)
      continue;
    const auto& transform = world.get<scene::Transform>(entity);
    props.swinging_.push_back({entity, transform.translation, transform.rotation});
    if (name == kSwingingLight)
      props.pivot_ = glm::vec3(transform.translation.x, kPivotY, transform.translation.z);
  }
  return props;
}

void CathedralProps::light(ecs::World& world, std::size_t index) {
  Candle& candle = candles_.at(index);
  candle.lit = true;
  if (!candle.flame.isNull()) world.get<scene::Transform>(candle.flame).scale = glm::vec3(1.0f);
}

void CathedralProps::animate(ecs::World& world, double t) {
  for (std::size_t i = 0; i < candles_.size(); ++i)
    if (candles_[i].lit)
      world.get<scene::Light>(candles_[i].light).intensity =
          candles_[i].intensity * candleFlicker(t, i);
  // Rotating about the pivot: p' = pivot + R (p − pivot), for the mesh
  // nodes (whose vertices are in world space, translation 0) and the light.
  const glm::quat swing = glm::angleAxis(lampSwingAngle(t), glm::vec3(1, 0, 0));
  for (const SwingingPart& part : swinging_) {
    auto& transform = world.get<scene::Transform>(part.entity);
    transform.translation = pivot_ + swing * (part.translation - pivot_);
    transform.rotation = swing * part.rotation;
  }
}

}  // namespace fovea::game
