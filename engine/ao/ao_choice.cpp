#include "engine/ao/ao_choice.hpp"

#include <charconv>
#include <cmath>
#include <iterator>
#include <limits>

namespace fovea::ao {
namespace {

constexpr AoEstimator kEstimators[] = {AoEstimator::hemisphere, AoEstimator::gtao};
constexpr const char* kRadiusExpected = "expected a positive finite radius in metres";
constexpr const char* kIntensityExpected =
    "expected a finite exponent >= 0 (1: the AO as estimated, 0: no AO)";

constexpr double kLargestFloat = std::numeric_limits<float>::max();

// Positive and finite as a float too (NaN fails every comparison).
bool radiusOk(double radiusM) {
  return radiusM > 0.0 && radiusM <= kLargestFloat && static_cast<float>(radiusM) > 0.0f;
}

bool intensityOk(double intensity) { return intensity >= 0.0 && intensity <= kLargestFloat; }

// The whole text as a number (no sign prefix "+", no spaces).
std::optional<double> wholeNumber(std::string_view text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end) return std::nullopt;
  return value;
}

}  // namespace

const char* aoEstimatorName(AoEstimator estimator) {
  switch (estimator) {
    case AoEstimator::hemisphere: return "hemisphere";
    case AoEstimator::gtao: return "gtao";
  }
  return "?";
}

std::optional<AoEstimator> parseAoEstimator(std::string_view name) {
  for (AoEstimator estimator : kEstimators)
    if (name == aoEstimatorName(estimator)) return estimator;
  return std::nullopt;
}

std::string aoEstimatorNames(std::string_view separator, std::string_view last) {
  std::string names;
  const std::size_t count = std::size(kEstimators);
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) names += i + 1 == count ? last : separator;
    names += aoEstimatorName(kEstimators[i]);
  }
  return names;
}

core::Result<AoEstimator> readAoEstimator(std::string_view name) {
  if (auto estimator = parseAoEstimator(name)) return *estimator;
  return core::fail("expected ", aoEstimatorNames(), ", found \"", name, "\"");
}

AoEstimator nextAoEstimator(AoEstimator estimator) {
  const std::size_t count = std::size(kEstimators);
  for (std::size_t i = 0; i < count; ++i)
    if (kEstimators[i] == estimator) return kEstimators[(i + 1) % count];
  return defaultAoEstimator;
}

core::Result<float> checkAoRadiusM(double radiusM) {
  if (!radiusOk(radiusM)) return core::fail(kRadiusExpected, ", found ", radiusM);
  return static_cast<float>(radiusM);
}

core::Result<float> checkAoIntensity(double intensity) {
  if (!intensityOk(intensity)) return core::fail(kIntensityExpected, ", found ", intensity);
  return static_cast<float>(intensity);
}

core::Result<float> readAoRadiusM(std::string_view text) {
  const std::optional<double> value = wholeNumber(text);
  if (!value || !radiusOk(*value)) return core::fail(kRadiusExpected, ", found \"", text, "\"");
  return static_cast<float>(*value);
}

core::Result<float> readAoIntensity(std::string_view text) {
  const std::optional<double> value = wholeNumber(text);
  if (!value || !intensityOk(*value))
    return core::fail(kIntensityExpected, ", found \"", text, "\"");
  return static_cast<float>(*value);
}

}  // namespace fovea::ao
