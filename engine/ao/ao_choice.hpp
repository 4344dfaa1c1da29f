#pragma once
// What a user chooses about AO, whatever the path they choose it by (a scene
// file's "ao" object, `fovea render` and `fovea-walk` options, the game's HUD
// and keys): the estimator, the radius and the intensity. Each value has one
// reader or check here, so every path accepts and refuses the same values
// with the same words; callers put the place in front ("cathedral.json: ao:
// estimator: ...", "--ao-radius: ...").
#include <optional>
#include <string>
#include <string_view>

#include "engine/core/result.hpp"

namespace fovea::ao {

// What estimates the AO under the gaze budget: hemisphere = the paper's
// normal-oriented hemisphere SSAO; gtao = the horizon-based estimator
// (passes/gtao.hpp). Both read the same AO input and feed the same blur.
enum class AoEstimator { hemisphere, gtao };

// The estimator a program uses when nobody chose one: the one line to change
// when the measurement (issue 15) decides.
inline constexpr AoEstimator defaultAoEstimator = AoEstimator::gtao;

const char* aoEstimatorName(AoEstimator estimator);
std::optional<AoEstimator> parseAoEstimator(std::string_view name);  // "hemisphere", "gtao"
// Every name, as the error messages list them ("hemisphere or gtao"), or
// with other separators (("|", "|"): "hemisphere|gtao", for --help).
std::string aoEstimatorNames(std::string_view separator = ", ", std::string_view last = " or ");
// The name read, or "expected hemisphere or gtao, found \"x\"".
core::Result<AoEstimator> readAoEstimator(std::string_view name);
// The next estimator in a cycle through all of them (the game's key).
AoEstimator nextAoEstimator(AoEstimator estimator);

// The AO radius in metres: positive and finite, else
// "expected a positive finite radius in metres, found -1".
core::Result<float> checkAoRadiusM(double radiusM);
// The exponent the lighting applies to AO (ambient · AO^intensity): finite
// and >= 0 (1: the AO as estimated, 0: no AO), else an error saying so.
core::Result<float> checkAoIntensity(double intensity);
// The same from a command line's text, the whole of which must be the
// number: "--ao-radius: expected a positive finite radius in metres, found \"x\"".
core::Result<float> readAoRadiusM(std::string_view text);
core::Result<float> readAoIntensity(std::string_view text);

// A choice as given: each value absent unless the scene file or the command
// line set it (the node's defaults, passes::GdSsaoSettings, stand otherwise).
struct AoChoice {
  std::optional<AoEstimator> estimator;
  std::optional<float> radiusM;
  std::optional<float> intensity;
};

}  // namespace fovea::ao
