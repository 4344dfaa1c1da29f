// A Pupil Labs Core message as it arrives on the SUB socket: a topic frame
// and a msgpack payload frame, through the decoder's limits and shape checks.
//
// Input: the topic up to the first '\n', the payload after it (no '\n': all
// of it is the payload of a "gaze.3d.01." message).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "engine/gaze/pupil_protocol.hpp"
#include "tests/fuzz/fuzz_check.hpp"

using namespace fovea;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input = fuzz::asText(data, size);
  const std::size_t newline = input.find('\n');
  const std::string_view topic =
      newline == std::string_view::npos ? "gaze.3d.01." : input.substr(0, newline);
  const std::string_view payload =
      newline == std::string_view::npos ? input : input.substr(newline + 1);
  auto points = gaze::parsePupilMessage(topic, payload);
  if (!points) {
    FUZZ_CHECK(!points.error().message.empty());
    return 0;
  }
  for (const gaze::PupilPoint& point : *points) {
    FUZZ_CHECK(std::isfinite(point.normPos.x) && std::isfinite(point.normPos.y));
    FUZZ_CHECK(std::isfinite(point.confidence));
    if (point.trackerTimeSec) FUZZ_CHECK(std::isfinite(*point.trackerTimeSec));
  }
  return 0;
}
