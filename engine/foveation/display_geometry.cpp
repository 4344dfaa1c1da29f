#include "engine/foveation/display_geometry.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

namespace fovea::foveation {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

bool positiveFinite(double value) { return std::isfinite(value) && value > 0.0; }

// Splits "a,b,c" on commas, keeping empty fields so that "1,,2" is an error.
std::vector<std::string_view> splitCommas(std::string_view text) {
  std::vector<std::string_view> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    fields.push_back(text.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

}  // namespace

DisplayGeometry DisplayGeometry::paper() { return DisplayGeometry{}; }

core::Result<void> DisplayGeometry::check(std::string_view source) const {
  const struct {
    const char* name;
    double value;
  } lengths[] = {{"width", widthCm}, {"height", heightCm}, {"viewing distance", viewingDistanceCm}};
  for (const auto& length : lengths)
    if (!positiveFinite(length.value))
      return core::fail(source, ": ", length.name, " must be a positive number of cm, found ",
                        length.value);
  if (nativePx.x <= 0 || nativePx.y <= 0)
    return core::fail(source, ": native resolution must be positive, found ", nativePx.x, "x",
                      nativePx.y);
  if (renderPx.x <= 0 || renderPx.y <= 0)
    return core::fail(source, ": render resolution must be positive, found ", renderPx.x, "x",
                      renderPx.y);
  return {};
}

core::Result<DisplayGeometry> DisplayGeometry::make(double widthCm, double heightCm,
                                                    double viewingDistanceCm, glm::ivec2 nativePx,
                                                    glm::ivec2 renderPx, std::string_view source) {
  const DisplayGeometry display{widthCm, heightCm, viewingDistanceCm, nativePx, renderPx};
  if (auto checked = display.check(source); !checked) return std::unexpected(checked.error());
  return display;
}

core::Result<DisplayGeometry> DisplayGeometry::parse(std::string_view text, glm::ivec2 renderPx,
                                                     std::string_view source) {
  if (text == "paper") return paper().withRenderSize(renderPx);
  const auto fields = splitCommas(text);
  double values[3] = {};
  bool ok = fields.size() == 3;
  for (size_t i = 0; ok && i < 3; ++i) {
    const auto field = fields[i];
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), values[i]);
    ok = ec == std::errc{} && end == field.data() + field.size() && !field.empty();
  }
  if (!ok)
    return core::fail(source, ": expected \"paper\" or W_CM,H_CM,D_CM (e.g. 51,28.5,65), found \"",
                      text, "\"");
  return make(values[0], values[1], values[2], renderPx, renderPx, source);
}

DisplayGeometry DisplayGeometry::withRenderSize(glm::ivec2 size) const {
  DisplayGeometry copy = *this;
  copy.renderPx = size;
  return copy;
}

glm::dvec3 DisplayGeometry::eyeSpacePointCm(glm::dvec2 pixelPx) const {
  const glm::dvec2 fraction = pixelPx / glm::dvec2(renderPx);
  // +y down in pixels, +Y up in eye space.
  return {(fraction.x - 0.5) * widthCm, (0.5 - fraction.y) * heightCm, -viewingDistanceCm};
}

double DisplayGeometry::eccentricityDeg(glm::dvec2 pixelPx, glm::dvec2 gazePx) const {
  const glm::dvec3 a = eyeSpacePointCm(pixelPx);
  const glm::dvec3 b = eyeSpacePointCm(gazePx);
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * kDegPerRad;
}

double DisplayGeometry::degreesPerPixelX(glm::dvec2 atPx, PixelGrid grid) const {
  const double half =
      grid == PixelGrid::render ? 0.5 : 0.5 * double(renderPx.x) / double(nativePx.x);
  return eccentricityDeg(atPx - glm::dvec2(half, 0.0), atPx + glm::dvec2(half, 0.0));
}

double DisplayGeometry::degreesPerPixelY(glm::dvec2 atPx, PixelGrid grid) const {
  const double half =
      grid == PixelGrid::render ? 0.5 : 0.5 * double(renderPx.y) / double(nativePx.y);
  return eccentricityDeg(atPx - glm::dvec2(0.0, half), atPx + glm::dvec2(0.0, half));
}

double DisplayGeometry::pixelsPerDegree(glm::dvec2 atPx, PixelGrid grid) const {
  return 2.0 / (degreesPerPixelX(atPx, grid) + degreesPerPixelY(atPx, grid));
}

std::string describe(const DisplayGeometry& display) {
  return core::concat(display.widthCm, "x", display.heightCm, "cm@", display.viewingDistanceCm,
                      "cm native=", display.nativePx.x, "x", display.nativePx.y,
                      " render=", display.renderPx.x, "x", display.renderPx.y);
}

}  // namespace fovea::foveation
