#include "engine/gaze/pupil_protocol.hpp"

#include <cmath>
#include <exception>
#include <string>

#define MSGPACK_NO_BOOST
#include <msgpack.hpp>

namespace fovea::gaze {
namespace {

std::string_view asText(const msgpack::object& object) {
  if (object.type == msgpack::type::STR) return {object.via.str.ptr, object.via.str.size};
  if (object.type == msgpack::type::BIN) return {object.via.bin.ptr, object.via.bin.size};
  return {};
}

const msgpack::object* findKey(const msgpack::object& map, std::string_view key) {
  if (map.type != msgpack::type::MAP) return nullptr;
  for (std::uint32_t i = 0; i < map.via.map.size; ++i)
    if (asText(map.via.map.ptr[i].key) == key) return &map.via.map.ptr[i].val;
  return nullptr;
}

std::optional<double> asNumber(const msgpack::object* object) {
  if (!object) return std::nullopt;
  double value = 0.0;
  switch (object->type) {
    case msgpack::type::FLOAT32:
    case msgpack::type::FLOAT64: value = object->via.f64; break;
    case msgpack::type::POSITIVE_INTEGER: value = double(object->via.u64); break;
    case msgpack::type::NEGATIVE_INTEGER: value = double(object->via.i64); break;
    default: return std::nullopt;
  }
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

// One gaze datum: a map with norm_pos [x, y], confidence and (optionally) timestamp.
core::Result<PupilPoint> parseDatum(const msgpack::object& datum, const std::string& where) {
  if (datum.type != msgpack::type::MAP) return core::fail(where, ": expected a map");
  const msgpack::object* normPos = findKey(datum, "norm_pos");
  if (!normPos || normPos->type != msgpack::type::ARRAY || normPos->via.array.size != 2)
    return core::fail(where, ": expected \"norm_pos\" as an array of 2 numbers");
  const auto x = asNumber(&normPos->via.array.ptr[0]);
  const auto y = asNumber(&normPos->via.array.ptr[1]);
  if (!x || !y) return core::fail(where, ".norm_pos: expected 2 finite numbers");
  const auto confidence = asNumber(findKey(datum, "confidence"));
  if (!confidence) return core::fail(where, ": expected \"confidence\" as a number");
  PupilPoint point;
  point.normPos = {*x, *y};
  point.confidence = *confidence;
  point.trackerTimeSec = asNumber(findKey(datum, "timestamp"));
  return point;
}

}  // namespace

core::Result<std::vector<PupilPoint>> parsePupilMessage(std::string_view topic,
                                                        std::string_view payload) {
  const bool surfaces = topic.starts_with("surfaces.");
  if (!surfaces && !topic.starts_with("gaze.")) return std::vector<PupilPoint>{};
  const std::string where = core::concat("topic \"", topic, "\"");
  if (payload.size() > kMaxPupilPayloadBytes)
    return core::fail(where, ": payload of ", payload.size(), " bytes, expected at most ",
                      kMaxPupilPayloadBytes);
  msgpack::object_handle handle;
  try {
    // Limits keep a hostile payload from allocating much: arrays, maps,
    // strings, binaries, extensions, nesting depth.
    const msgpack::unpack_limit limits(4096, 256, 65536, 65536, 1024, 16);
    std::size_t offset = 0;
    handle = msgpack::unpack(payload.data(), payload.size(), offset, nullptr, nullptr, limits);
    if (offset != payload.size())
      return core::fail(where, ": ", payload.size() - offset, " bytes after the msgpack value");
  } catch (const std::exception& error) {
    return core::fail(where, ": not a msgpack value (", error.what(), ")");
  }
  const msgpack::object& root = handle.get();
  if (root.type != msgpack::type::MAP) return core::fail(where, ": expected a msgpack map");
  std::vector<PupilPoint> points;
  if (!surfaces) {
    auto point = parseDatum(root, where);
    if (!point) return std::unexpected(point.error());
    points.push_back(*point);
    return points;
  }
  const msgpack::object* gazes = findKey(root, "gaze_on_surfaces");
  if (!gazes || gazes->type != msgpack::type::ARRAY)
    return core::fail(where, ": expected \"gaze_on_surfaces\" as an array");
  for (std::uint32_t i = 0; i < gazes->via.array.size; ++i) {
    auto point =
        parseDatum(gazes->via.array.ptr[i], core::concat(where, ".gaze_on_surfaces[", i, "]"));
    if (!point) return std::unexpected(point.error());
    points.push_back(*point);
  }
  return points;
}

}  // namespace fovea::gaze
