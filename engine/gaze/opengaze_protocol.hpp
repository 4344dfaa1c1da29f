#pragma once
// Gazepoint Open Gaze API, the text side: the client sends
//   <SET ID="ENABLE_SEND_POG_FIX" STATE="1" />\r\n
// and the server streams records such as
//   <REC TIME="12.345" FPOGX="0.51" FPOGY="0.48" FPOGS="12.1" FPOGD="0.2" FPOGID="7" FPOGV="1"
//   />\r\n
// FPOGX/FPOGY are fractions of the screen, (0,0) top-left; FPOGV is validity.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/result.hpp"

namespace fovea::gaze {

std::string openGazeSetCommand(std::string_view id, int state);

struct OpenGazeRecord {
  std::string tag;  // REC, ACK, NACK, CAL, ...
  std::vector<std::pair<std::string, std::string>> attributes;
  std::optional<std::string_view> attribute(std::string_view name) const;
};

// Parses one `<TAG NAME="value" ... />` line; the error says what was found
// where and what was expected.
core::Result<OpenGazeRecord> parseOpenGazeRecord(std::string_view line);

struct OpenGazePoint {
  std::optional<double> trackerTimeSec;  // TIME, when sent
  double xFraction = 0.0;
  double yFraction = 0.0;
  bool valid = false;
};

// A REC with FPOGX/FPOGY; an error for a REC without them or with values
// that are not numbers. Other tags are not points: nullopt.
core::Result<std::optional<OpenGazePoint>> openGazePoint(const OpenGazeRecord& record);

// Splits a byte stream into lines at '\n' (dropping a '\r' before it). A line
// longer than maxLineBytes is dropped whole, up to its end, and counted:
// records split across reads and several records in one read both work.
class LineSplitter {
 public:
  explicit LineSplitter(std::size_t maxLineBytes = 4096) : maxLineBytes_(maxLineBytes) {}
  void feed(std::string_view bytes, const std::function<void(std::string_view)>& onLine);
  std::size_t oversizedLines() const { return oversized_; }
  // The most bytes ever held for an unfinished line: never above maxLineBytes.
  std::size_t peakPendingBytes() const { return peakPending_; }
  void reset() {
    pending_.clear();
    discarding_ = false;
  }

 private:
  std::size_t maxLineBytes_;
  std::string pending_;
  bool discarding_ = false;  // inside an oversized line, until its '\n'
  std::size_t oversized_ = 0;
  std::size_t peakPending_ = 0;
};

}  // namespace fovea::gaze
