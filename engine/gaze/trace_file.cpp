#include "engine/gaze/trace_file.hpp"

#include <charconv>
#include <cmath>
#include <map>

#include "engine/core/file.hpp"

namespace fovea::gaze {
namespace {

constexpr std::string_view kMagic = "# fovea gaze trace v1";
constexpr std::string_view kDisplayPrefix = "# display ";
constexpr std::string_view kColumns = "time_s,x_px,y_px,valid";

void appendNumber(std::string& out, double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

bool parseDouble(std::string_view text, double& value) {
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc{} && end == text.data() + text.size();
}

bool parseInt(std::string_view text, int& value) {
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc{} && end == text.data() + text.size();
}

bool parseSize(std::string_view text, glm::ivec2& size) {
  const size_t x = text.find('x');
  return x != std::string_view::npos && parseInt(text.substr(0, x), size.x) &&
         parseInt(text.substr(x + 1), size.y);
}

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> fields;
  size_t start = 0;
  while (true) {
    const size_t at = text.find(separator, start);
    fields.push_back(text.substr(start, at == std::string_view::npos ? at : at - start));
    if (at == std::string_view::npos) return fields;
    start = at + 1;
  }
}

core::Result<foveation::DisplayGeometry> parseDisplayLine(std::string_view line,
                                                          const std::string& where) {
  const auto expected = core::concat(
      "expected \"", kDisplayPrefix,
      "width_cm=W height_cm=H distance_cm=D native=WxH render=WxH\", found \"", line, "\"");
  if (!line.starts_with(kDisplayPrefix)) return core::fail(where, expected);
  std::map<std::string, std::string_view, std::less<>> fields;
  for (const auto field : split(line.substr(kDisplayPrefix.size()), ' ')) {
    if (field.empty()) continue;
    const size_t eq = field.find('=');
    if (eq == std::string_view::npos) return core::fail(where, expected);
    fields[std::string(field.substr(0, eq))] = field.substr(eq + 1);
  }
  double widthCm = 0, heightCm = 0, distanceCm = 0;
  glm::ivec2 native{}, render{};
  const bool ok = fields.size() == 5 && parseDouble(fields["width_cm"], widthCm) &&
                  parseDouble(fields["height_cm"], heightCm) &&
                  parseDouble(fields["distance_cm"], distanceCm) &&
                  parseSize(fields["native"], native) && parseSize(fields["render"], render);
  if (!ok) return core::fail(where, expected);
  return foveation::DisplayGeometry::make(widthCm, heightCm, distanceCm, native, render,
                                          where + "display");
}

}  // namespace

std::string formatTrace(const GazeTrace& trace) {
  const auto& d = trace.display;
  std::string out;
  out.reserve(64 + trace.samples.size() * 32);
  out += kMagic;
  out += '\n';
  out += core::concat(kDisplayPrefix, "width_cm=");
  appendNumber(out, d.widthCm);
  out += " height_cm=";
  appendNumber(out, d.heightCm);
  out += " distance_cm=";
  appendNumber(out, d.viewingDistanceCm);
  out += core::concat(" native=", d.nativePx.x, "x", d.nativePx.y, " render=", d.renderPx.x, "x",
                      d.renderPx.y, "\n");
  out += kColumns;
  out += '\n';
  for (const auto& sample : trace.samples) {
    appendNumber(out, sample.timeSec);
    out += ',';
    appendNumber(out, sample.positionPx.x);
    out += ',';
    appendNumber(out, sample.positionPx.y);
    out += sample.valid ? ",1\n" : ",0\n";
  }
  return out;
}

core::Result<GazeTrace> parseTrace(std::string_view text, std::string_view source) {
  GazeTrace trace;
  size_t lineNumber = 0;
  size_t start = 0;
  double previousTime = 0.0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++lineNumber;
    if (line.ends_with('\r')) line.remove_suffix(1);
    const std::string where = core::concat(source, ": line ", lineNumber, ": ");
    if (lineNumber == 1) {
      if (line != kMagic)
        return core::fail(where, "expected the header \"", kMagic, "\", found \"", line, "\"");
      continue;
    }
    if (lineNumber == 2) {
      auto display = parseDisplayLine(line, where);
      if (!display) return std::unexpected(display.error());
      trace.display = *display;
      continue;
    }
    if (lineNumber == 3) {
      if (line != kColumns)
        return core::fail(where, "expected the columns \"", kColumns, "\", found \"", line, "\"");
      continue;
    }
    if (line.empty()) continue;
    const auto fields = split(line, ',');
    if (fields.size() != 4)
      return core::fail(where, "expected 4 columns (", kColumns, "), found ", fields.size(),
                        " in \"", line, "\"");
    TraceSample sample;
    const char* names[] = {"time_s", "x_px", "y_px"};
    double* targets[] = {&sample.timeSec, &sample.positionPx.x, &sample.positionPx.y};
    for (int i = 0; i < 3; ++i)
      if (!parseDouble(fields[i], *targets[i]))
        return core::fail(where, "column ", names[i], ": expected a number, found \"", fields[i],
                          "\"");
    if (fields[3] != "0" && fields[3] != "1")
      return core::fail(where, "column valid: expected 0 or 1, found \"", fields[3], "\"");
    sample.valid = fields[3] == "1";
    if (!std::isfinite(sample.timeSec) || sample.timeSec < 0.0)
      return core::fail(where, "column time_s: expected a time >= 0, found ", fields[0]);
    if (sample.timeSec < previousTime)
      return core::fail(where, "column time_s: time goes backwards, from ", previousTime, " to ",
                        fields[0]);
    if (sample.valid && !(std::isfinite(sample.positionPx.x) && std::isfinite(sample.positionPx.y)))
      return core::fail(where, "a valid sample needs a finite position, found ", fields[1], ",",
                        fields[2]);
    previousTime = sample.timeSec;
    trace.samples.push_back(sample);
  }
  if (lineNumber < 3)
    return core::fail(source, ": line ", lineNumber + 1,
                      ": the file ends inside the header (expected 3 header lines)");
  return trace;
}

core::Result<GazeTrace> readTraceFile(const std::filesystem::path& path) {
  // 256 MiB: an hour of a 1000 Hz tracker is about 150 MB of trace; the
  // samples parsed from the largest file take at most 1 GiB (a line is at
  // least 8 bytes, a sample 32).
  constexpr std::uintmax_t kMaxTraceFileBytes = std::uintmax_t(256) << 20;
  auto text = core::readTextFile(path, kMaxTraceFileBytes, "gaze trace",
                                 "an hour at 1000 Hz is about 150 MB");
  if (!text) return std::unexpected(text.error());
  return parseTrace(*text, path.string());
}

core::Result<void> writeTraceFile(const std::filesystem::path& path, const GazeTrace& trace) {
  return core::writeFileAtomic(path, formatTrace(trace));
}

}  // namespace fovea::gaze
