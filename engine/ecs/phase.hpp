#pragma once
// The phases of a frame, run in this order. Within a phase, systems run in
// the order they were added.
#include <array>
#include <cstddef>

namespace fovea::ecs {

enum class Phase { input, gaze, simulation, animation, render };

inline constexpr std::array<Phase, 5> allPhases{Phase::input, Phase::gaze, Phase::simulation,
                                                Phase::animation, Phase::render};

constexpr const char* phaseName(Phase phase) {
  switch (phase) {
    case Phase::input: return "input";
    case Phase::gaze: return "gaze";
    case Phase::simulation: return "simulation";
    case Phase::animation: return "animation";
    case Phase::render: return "render";
  }
  return "?";
}

}  // namespace fovea::ecs
