// Device strings: every accepted form, and errors listing the accepted forms.
#include "engine/gaze/device_spec.hpp"

#include <gtest/gtest.h>

namespace fovea::gaze {
namespace {

TEST(DeviceSpec, AcceptedForms) {
  EXPECT_TRUE(std::holds_alternative<MouseSpec>(parseGazeDeviceSpec("mouse").value()));
  EXPECT_EQ(std::get<TraceSpec>(parseGazeDeviceSpec("trace:a/b:c.csv").value()).path, "a/b:c.csv");
  EXPECT_EQ(std::get<SyntheticSpec>(parseGazeDeviceSpec("synthetic").value()).seed, 1u);
  EXPECT_EQ(std::get<SyntheticSpec>(parseGazeDeviceSpec("synthetic:42").value()).seed, 42u);
  const auto openGazeDefault = std::get<OpenGazeSpec>(parseGazeDeviceSpec("opengaze").value());
  EXPECT_EQ(openGazeDefault.host, "127.0.0.1");
  EXPECT_EQ(openGazeDefault.port, 4242);
  const auto openGaze =
      std::get<OpenGazeSpec>(parseGazeDeviceSpec("opengaze:tracker.lan:5000").value());
  EXPECT_EQ(openGaze.host, "tracker.lan");
  EXPECT_EQ(openGaze.port, 5000);
  const auto pupilDefault = std::get<PupilSpec>(parseGazeDeviceSpec("pupil").value());
  EXPECT_EQ(pupilDefault.port, 50020);
  EXPECT_EQ(pupilDefault.surface, "");
  const auto pupil =
      std::get<PupilSpec>(parseGazeDeviceSpec("pupil:10.0.0.2:50021:screen").value());
  EXPECT_EQ(pupil.host, "10.0.0.2");
  EXPECT_EQ(pupil.port, 50021);
  EXPECT_EQ(pupil.surface, "screen");
}

TEST(DeviceSpec, ErrorsListTheAcceptedForms) {
  const std::pair<const char*, const char*> cases[] = {
      {"", "unknown device \"\""},
      {"eyelink", "unknown device \"eyelink\""},
      {"mouse:1", "mouse takes no arguments"},
      {"trace:", "trace needs a file name"},
      {"synthetic:x", "the seed must be a whole number, found \"x\""},
      {"synthetic:-3", "the seed must be a whole number"},
      {"opengaze:host", "opengaze takes HOST:PORT"},
      {"opengaze:host:0", "the port must be 1..65535, found \"0\""},
      {"opengaze:host:70000", "the port must be 1..65535"},
      {"opengaze::4242", "the host is empty"},
      {"pupil:h:1:s:x", "pupil takes HOST:PORT or HOST:PORT:SURFACE"},
      {"pupil:h:1:", "the surface name is empty"},
  };
  for (const auto& [text, why] : cases) {
    auto parsed = parseGazeDeviceSpec(text);
    ASSERT_FALSE(parsed) << text;
    const std::string& message = parsed.error().message;
    EXPECT_NE(message.find(std::string("gaze device \"") + text + "\""), std::string::npos)
        << message;
    EXPECT_NE(message.find(why), std::string::npos) << message;
    EXPECT_NE(
        message.find("expected one of mouse, trace:FILE, synthetic[:SEED], opengaze[:HOST:PORT], "
                     "pupil[:HOST:PORT[:SURFACE]]"),
        std::string::npos)
        << message;
  }
}

TEST(DeviceSpec, MouseNeedsACursorAndReadsIt) {
  GazeDeviceContext context;
  auto noWindow = openGazeDevice(MouseSpec{}, context);
  ASSERT_FALSE(noWindow);
  EXPECT_NE(noWindow.error().message.find("no window"), std::string::npos);
  std::optional<glm::dvec2> cursor = glm::dvec2(12.5, 40.0);
  context.cursor = [&] { return cursor; };
  context.clock = [] { return 7.0; };
  auto mouse = openGazeDevice(MouseSpec{}, context);
  ASSERT_TRUE(mouse);
  std::vector<GazeSample> out;
  (*mouse)->poll(out);
  cursor.reset();  // the cursor left the window
  (*mouse)->poll(out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0], (GazeSample{7.0, {12.5, 40.0}, true, 1.0f, GazeSource::mouse}));
  EXPECT_FALSE(out[1].valid);
}

TEST(DeviceSpec, TraceFileErrorsPassThrough) {
  auto device = openGazeDevice(TraceSpec{"/nonexistent.csv"}, GazeDeviceContext{});
  ASSERT_FALSE(device);
  EXPECT_NE(device.error().message.find("/nonexistent.csv: file not found"), std::string::npos);
}

}  // namespace
}  // namespace fovea::gaze
