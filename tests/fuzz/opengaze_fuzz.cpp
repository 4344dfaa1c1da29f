// An Open Gaze byte stream as the client receives it: split into lines
// (records split across reads and several records in one read), each line
// parsed as a record and, for REC, read as a gaze point.
//
// Input: the first byte sets the size of the reads the stream arrives in
// (1 to 256 bytes); the rest is the stream.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "engine/gaze/opengaze_protocol.hpp"
#include "tests/fuzz/fuzz_check.hpp"

using namespace fovea;

namespace {

constexpr std::size_t kMaxLineBytes = 4096;  // the device's limit

void parseLine(std::string_view line) {
  FUZZ_CHECK(line.size() <= kMaxLineBytes);
  FUZZ_CHECK(line.find('\n') == std::string_view::npos);
  auto record = gaze::parseOpenGazeRecord(line);
  if (!record) {
    FUZZ_CHECK(!record.error().message.empty());
    return;
  }
  FUZZ_CHECK(!record->tag.empty());
  auto point = gaze::openGazePoint(*record);
  if (!point || !*point) return;
  FUZZ_CHECK(std::isfinite((*point)->xFraction) && std::isfinite((*point)->yFraction));
  if ((*point)->trackerTimeSec) FUZZ_CHECK(std::isfinite(*(*point)->trackerTimeSec));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t readBytes = std::size_t{data[0]} + 1;
  const std::string_view stream = fuzz::asText(data + 1, size - 1);
  gaze::LineSplitter splitter(kMaxLineBytes);
  for (std::size_t at = 0; at < stream.size(); at += readBytes)
    splitter.feed(stream.substr(at, readBytes), parseLine);
  return 0;
}
