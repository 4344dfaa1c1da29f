#include "game/gaze_input.hpp"

namespace fovea::game {

core::Result<GazeInput> GazeInput::open(const std::string& deviceText,
                                        const foveation::DisplayGeometry& display,
                                        gaze::Clock clock, gaze::CursorPositionCallback cursor) {
  auto spec = gaze::parseGazeDeviceSpec(deviceText);
  if (!spec) return core::fail("--gaze: ", spec.error().message);
  gaze::GazeDeviceContext context;
  context.display = display;
  context.clock = std::move(clock);
  context.cursor = std::move(cursor);
  auto device = gaze::openGazeDevice(*spec, context);
  if (!device) return core::fail("--gaze ", deviceText, ": ", device.error().message);
  return GazeInput(std::make_unique<gaze::GazeTracker>(std::move(*device), display));
}

}  // namespace fovea::game
