#pragma once
// The living parts of the scene, found by glTF node name: candles that start
// dark and light up (flame shown, point light on and flickering) when the
// objective says so, and a nave lamp swinging on its chain so AO has
// moving geometry. Scenes without these nodes simply have none.
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/ecs/world.hpp"

namespace fovea::game {

struct Candle {
  std::string name;           // e.g. "candle_altar_0"
  glm::vec3 positionM{0.0f};  // the flame, for the gaze test
  ecs::Entity light = ecs::nullEntity;
  ecs::Entity flame = ecs::nullEntity;  // hidden (scale 0) until lit
  float intensity = 0.0f;               // the glTF's
  bool lit = false;
};

struct SwingingPart {
  ecs::Entity entity;
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
};

class CathedralProps {
 public:
  // Puts every candle out and remembers the swinging lamp's parts.
  static CathedralProps find(ecs::World& world);
  std::vector<Candle>& candles() { return candles_; }
  void light(ecs::World& world, std::size_t candle);
  // Flicker of lit candles and the lamp's swing at time t; then the caller
  // refreshes world transforms and bounds.
  void animate(ecs::World& world, double timeSec);
  bool hasSwingingLamp() const { return !swinging_.empty(); }

 private:
  std::vector<Candle> candles_;
  std::vector<SwingingPart> swinging_;
  glm::vec3 pivot_{0.0f};
};

// The flicker multiplier of candle `seed` at time t: in [0.75, 1.05],
// sums of incommensurate sines so it never visibly repeats.
float candleFlicker(double timeSec, std::size_t seed);
// The pendulum angle (radians) of the lamp at time t.
float lampSwingAngle(double timeSec);

}  // namespace fovea::game
