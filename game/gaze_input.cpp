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

passes::FrameGaze GazeInput::update(double nowSec, const foveation::DisplayGeometry& display) {
  const gaze::Gaze gaze = tracker_->update(nowSec);
  adjustment_ = widening_.update(gaze, nowSec);
  passes::FrameGaze frame;
  frame.display = display;
  // Before the first valid sample the gaze rests at the screen centre.
  frame.gazePx =
      gaze.valid || gaze.positionPx != glm::dvec2(0.0) ? gaze.positionPx : display.centrePx();
  frame.scaleMultiplier = adjustment_.scaleMultiplier;
  frame.forceFullQuality = adjustment_.fullQuality;
  frame.foveateAtScreenCentre = adjustment_.atScreenCentre;
  return frame;
}

}  // namespace fovea::game
