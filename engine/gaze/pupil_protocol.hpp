#pragma once
// Pupil Labs Core network API, the message side. Gaze arrives on a SUB
// socket as multipart messages [topic, msgpack payload, ...]:
//   topic "gaze.3d.01." : {"norm_pos": [x, y], "confidence": c, "timestamp": t, ...}
//   topic "surfaces.NAME": {"gaze_on_surfaces": [{"norm_pos": [x, y], "confidence": c,
//                                                "timestamp": t, ...}, ...], ...}
// norm_pos has its origin at the bottom-left (of the world camera image or
// of the surface), +y up.
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include "engine/core/result.hpp"

namespace fovea::gaze {

struct PupilPoint {
  std::optional<double> trackerTimeSec;
  glm::dvec2 normPos{};
  double confidence = 0.0;
};

// 1 MiB: a gaze datum is a few hundred bytes and a surface message holds the
// few gazes since the last world frame. Inside a payload, msgpack lengths
// (str, bin, array, map) that claim more than is there or more than the
// unpack limits are refused before anything is allocated.
constexpr std::size_t kMaxPupilPayloadBytes = 1 << 20;

// The points in one message; an empty list for topics that carry no gaze.
// Errors (not msgpack, wrong shape, missing keys, oversized) say what and where.
core::Result<std::vector<PupilPoint>> parsePupilMessage(std::string_view topic,
                                                        std::string_view payload);

}  // namespace fovea::gaze
