#include "engine/gaze/opengaze_protocol.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

namespace fovea::gaze {
namespace {

bool isNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::string shown(std::string_view text) {
  constexpr std::size_t kMax = 60;
  std::string out;
  for (char c : text.substr(0, kMax)) out += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  if (text.size() > kMax) out += "...";
  return out;
}

std::optional<double> parseNumber(std::string_view text) {
  double value = 0.0;
  if (text.empty()) return std::nullopt;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{} || end != text.data() + text.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

}  // namespace

std::string openGazeSetCommand(std::string_view id, int state) {
  return core::concat("<SET ID=\"", id, "\" STATE=\"", state, "\" />\r\n");
}

std::optional<std::string_view> OpenGazeRecord::attribute(std::string_view name) const {
  for (const auto& [key, value] : attributes)
    if (key == name) return value;
  return std::nullopt;
}

core::Result<OpenGazeRecord> parseOpenGazeRecord(std::string_view line) {
  while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back())))
    line.remove_suffix(1);
  size_t at = 0;
  while (at < line.size() && std::isspace(static_cast<unsigned char>(line[at]))) ++at;
  const auto failAt = [&](const char* expected) {
    return core::fail("column ", at + 1, ": expected ", expected, ", found \"",
                      shown(line.substr(at)), "\" in \"", shown(line), "\"");
  };
  if (at >= line.size() || line[at] != '<') return failAt("'<' starting a record");
  ++at;
  OpenGazeRecord record;
  const size_t tagStart = at;
  while (at < line.size() && isNameChar(line[at])) ++at;
  if (at == tagStart) return failAt("a tag name such as REC");
  record.tag = std::string(line.substr(tagStart, at - tagStart));
  while (true) {
    const size_t spaceStart = at;
    while (at < line.size() && line[at] == ' ') ++at;
    if (line.substr(at) == "/>") return record;
    if (at == spaceStart || at >= line.size()) return failAt("' NAME=\"value\"' or '/>'");
    const size_t nameStart = at;
    while (at < line.size() && isNameChar(line[at])) ++at;
    if (at == nameStart) return failAt("an attribute name");
    std::string name(line.substr(nameStart, at - nameStart));
    if (line.substr(at, 2) != "=\"") return failAt("=\" after the attribute name");
    at += 2;
    const size_t valueEnd = line.find('"', at);
    if (valueEnd == std::string_view::npos) return failAt("a closing '\"'");
    record.attributes.emplace_back(std::move(name), std::string(line.substr(at, valueEnd - at)));
    at = valueEnd + 1;
  }
}

core::Result<std::optional<OpenGazePoint>> openGazePoint(const OpenGazeRecord& record) {
  if (record.tag != "REC") return std::optional<OpenGazePoint>{};
  const auto x = record.attribute("FPOGX"), y = record.attribute("FPOGY");
  if (!x || !y)
    return core::fail("REC without FPOGX/FPOGY (expected both after ENABLE_SEND_POG_FIX)");
  OpenGazePoint point;
  const auto xValue = parseNumber(*x), yValue = parseNumber(*y);
  if (!xValue || !yValue)
    return core::fail("FPOGX/FPOGY: expected numbers, found \"", shown(*x), "\", \"", shown(*y),
                      "\"");
  point.xFraction = *xValue;
  point.yFraction = *yValue;
  if (const auto valid = record.attribute("FPOGV")) {
    if (*valid != "0" && *valid != "1")
      return core::fail("FPOGV: expected 0 or 1, found \"", shown(*valid), "\"");
    point.valid = *valid == "1";
  } else {
    point.valid = true;  // trackers that do not send FPOGV only send valid points
  }
  if (const auto time = record.attribute("TIME")) {
    point.trackerTimeSec = parseNumber(*time);
    if (!point.trackerTimeSec)
      return core::fail("TIME: expected seconds, found \"", shown(*time), "\"");
  }
  return std::optional<OpenGazePoint>{point};
}

void LineSplitter::feed(std::string_view bytes,
                        const std::function<void(std::string_view)>& onLine) {
  while (!bytes.empty()) {
    const size_t newline = bytes.find('\n');
    const std::string_view piece = bytes.substr(0, newline);
    if (!discarding_) {
      if (pending_.size() + piece.size() > maxLineBytes_) {
        ++oversized_;
        pending_.clear();
        discarding_ = true;
      } else {
        pending_ += piece;
        peakPending_ = std::max(peakPending_, pending_.size());
      }
    }
    if (newline == std::string_view::npos) return;
    bytes.remove_prefix(newline + 1);
    if (!discarding_) {
      std::string_view line = pending_;
      if (line.ends_with('\r')) line.remove_suffix(1);
      if (!line.empty()) onLine(line);
    }
    pending_.clear();
    discarding_ = false;
  }
}

}  // namespace fovea::gaze
