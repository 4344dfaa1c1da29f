// Candles on the altar and on candle stands, and lamps hanging in the nave.
// Each is a group of named nodes (wax or glass, brass, flame) and one
// KHR_lights_punctual point light named "light_" + the candle's name.
#include <numbers>
#include <string>

#include "tools/assets/cathedral_layout.hpp"
#include "tools/assets/cathedral_parts.hpp"
#include "tools/assets/primitives.hpp"

namespace fovea::assets::cathedral {
namespace {

constexpr glm::vec3 kCandleColor{1.0f, 0.66f, 0.32f};
constexpr glm::vec3 kLampColor{1.0f, 0.8f, 0.55f};

void lathe(BuildContext& c, const std::string& part, Material material,
           const std::vector<glm::dvec2>& profile, const glm::dvec3& base, int segments) {
  TriangleList solid;
  addLathe(solid, profile, base, segments);
  c.parts.add(part, material, std::move(solid));
}

// A wax candle standing at `base` with its flame on top; returns the light position.
glm::dvec3 addCandle(BuildContext& c, const std::string& name, const glm::dvec3& base,
                     double radius, double height, float intensityCd, float rangeM) {
  const int round = scaledSegments(20, c.detail, 6);
  lathe(c, name, wax, {{0, 0}, {radius, 0}, {radius, height}, {0, height}}, base, round);
  const glm::dvec3 top = base + glm::dvec3(0.0, height, 0.0);
  lathe(c, name + "_flame", flame,
        {{0, 0.004}, {0.008, 0.01}, {0.012, 0.02}, {0.01, 0.034}, {0.005, 0.048}, {0, 0.058}}, top,
        scaledSegments(12, c.detail, 5));
  scene::ExportPointLight light;
  light.name = "light_" + name;
  light.position = glm::vec3(top + glm::dvec3(0.0, 0.025, 0.0));
  light.color = kCandleColor;
  light.intensityCd = intensityCd;
  light.rangeM = rangeM;
  c.lights.push_back(light);
  return top;
}

void buildAltarCandles(BuildContext& c) {
  const double xs[] = {-1.1, -0.75, -0.4, 0.4, 0.75, 1.1};
  const double clothTop = 1.62;
  for (int i = 0; i < 6; ++i) {
    const std::string name = "candle_altar_" + std::to_string(i);
    const glm::dvec3 base{xs[i], clothTop, kAltarZ - 0.25};
    lathe(c, name + "_stick", brass,
          {{0, 0},
           {0.07, 0},
           {0.07, 0.015},
           {0.03, 0.03},
           {0.015, 0.06},
           {0.015, 0.2},
           {0.03, 0.21},
           {0.045, 0.23},
           {0.045, 0.24},
           {0, 0.24}},
          base, scaledSegments(24, c.detail, 6));
    addCandle(c, name, base + glm::dvec3(0, 0.24, 0), 0.022, c.random.uniform(0.18, 0.3), 3.0f,
              8.0f);
  }
}

void buildCandleStands(BuildContext& c) {
  const glm::dvec3 places[] = {{-3.0, kChancelHeight, -30.2},
                               {3.0, kChancelHeight, -30.2},
                               {-2.2, kChancelHeight, -33.0},
                               {2.2, kChancelHeight, -33.0}};
  for (int i = 0; i < 4; ++i) {
    const std::string name = "candle_stand_" + std::to_string(i);
    lathe(c, name + "_stand", brass,
          {{0, 0},
           {0.22, 0},
           {0.22, 0.03},
           {0.12, 0.06},
           {0.05, 0.12},
           {0.03, 0.2},
           {0.035, 0.6},
           {0.05, 0.65},
           {0.03, 0.7},
           {0.025, 1.3},
           {0.06, 1.33},
           {0.1, 1.36},
           {0.1, 1.38},
           {0, 1.38}},
          places[i], scaledSegments(32, c.detail, 8));
    addCandle(c, name, places[i] + glm::dvec3(0, 1.38, 0), 0.035, c.random.uniform(0.35, 0.5), 5.0f,
              10.0f);
  }
}

void buildNaveLamps(BuildContext& c) {
  const double bottom = 7.0;
  const double vaultCrown = kVaultSpring + kNaveInnerX;
  for (int k = 0; k < kBays - 1; ++k) {
    const std::string name = "lamp_nave_" + std::to_string(k);
    const glm::dvec3 base{0.0, bottom, -(k + 1) * kBayLength};
    // Brass: a bowl under the globe, a crown above it and the chain to the vault.
    const int round = scaledSegments(48, c.detail, 8);
    lathe(c, name + "_frame", brass,
          {{0, 0}, {0.05, 0}, {0.12, 0.04}, {0.2, 0.1}, {0.24, 0.16}, {0.24, 0.18}, {0, 0.18}},
          base, round);
    lathe(c, name + "_frame", brass,
          {{0, 0.5},
           {0.14, 0.5},
           {0.14, 0.53},
           {0.06, 0.58},
           {0.015, 0.6},
           {0.015, vaultCrown - bottom + 0.1},
           {0, vaultCrown - bottom + 0.1}},
          base, round);
    // The glowing globe between bowl and crown.
    std::vector<glm::dvec2> globe{{0.0, 0.17}};
    const int rings = scaledSegments(12, c.detail, 4);
    for (int r = 1; r < rings; ++r) {
      const double a = std::numbers::pi * r / rings;
      globe.push_back({0.18 * std::sin(a), 0.34 - 0.17 * std::cos(a)});
    }
    globe.push_back({0.0, 0.51});
    lathe(c, name, lampGlass, globe, base, round);
    scene::ExportPointLight light;
    light.name = "light_" + name;
    light.position = glm::vec3(base + glm::dvec3(0.0, 0.34, 0.0));
    light.color = kLampColor;
    light.intensityCd = 60.0f;
    light.rangeM = 20.0f;
    c.lights.push_back(light);
  }
}

}  // namespace

void buildLights(BuildContext& context) {
  buildAltarCandles(context);
  buildCandleStands(context);
  buildNaveLamps(context);
}

}  // namespace fovea::assets::cathedral
