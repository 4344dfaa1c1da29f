#include "engine/gaze/device_spec.hpp"

#include <charconv>
#include <vector>

#include "engine/core/log.hpp"
#include "engine/gaze/opengaze_device.hpp"
#include "engine/gaze/pupil_device.hpp"
#include "engine/gaze/trace_device.hpp"

namespace fovea::gaze {
namespace {

std::vector<std::string_view> splitColons(std::string_view text) {
  std::vector<std::string_view> parts;
  size_t start = 0;
  while (true) {
    const size_t colon = text.find(':', start);
    parts.push_back(text.substr(start, colon == std::string_view::npos ? colon : colon - start));
    if (colon == std::string_view::npos) return parts;
    start = colon + 1;
  }
}

template <class Number>
bool parseWhole(std::string_view text, Number& value) {
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc{} && end == text.data() + text.size();
}

std::unexpected<core::Error> badSpec(std::string_view text, std::string_view why) {
  return core::fail("gaze device \"", text, "\": ", why, "; expected one of ", kDeviceForms);
}

core::Result<std::pair<std::string, int>> hostAndPort(std::string_view text, std::string_view host,
                                                      std::string_view port) {
  int number = 0;
  if (host.empty()) return badSpec(text, "the host is empty");
  if (!parseWhole(port, number) || number <= 0 || number > 65535)
    return badSpec(text, core::concat("the port must be 1..65535, found \"", port, "\""));
  return std::pair{std::string(host), number};
}

}  // namespace

core::Result<GazeDeviceSpec> parseGazeDeviceSpec(std::string_view text) {
  const size_t colon = text.find(':');
  const std::string_view kind = text.substr(0, colon);
  const std::string_view rest = colon == std::string_view::npos ? "" : text.substr(colon + 1);
  const bool hasRest = colon != std::string_view::npos;
  if (kind == "mouse") {
    if (hasRest) return badSpec(text, "mouse takes no arguments");
    return MouseSpec{};
  }
  if (kind == "trace") {
    if (rest.empty()) return badSpec(text, "trace needs a file name");
    return TraceSpec{std::string(rest)};
  }
  if (kind == "synthetic") {
    SyntheticSpec spec;
    if (hasRest && !parseWhole(rest, spec.seed))
      return badSpec(text, core::concat("the seed must be a whole number, found \"", rest, "\""));
    return spec;
  }
  if (kind == "opengaze") {
    OpenGazeSpec spec;
    if (!hasRest) return spec;
    const auto parts = splitColons(rest);
    if (parts.size() != 2) return badSpec(text, "opengaze takes HOST:PORT");
    auto address = hostAndPort(text, parts[0], parts[1]);
    if (!address) return std::unexpected(address.error());
    std::tie(spec.host, spec.port) = *address;
    return spec;
  }
  if (kind == "pupil") {
    PupilSpec spec;
    if (!hasRest) return spec;
    const auto parts = splitColons(rest);
    if (parts.size() != 2 && parts.size() != 3)
      return badSpec(text, "pupil takes HOST:PORT or HOST:PORT:SURFACE");
    auto address = hostAndPort(text, parts[0], parts[1]);
    if (!address) return std::unexpected(address.error());
    std::tie(spec.host, spec.port) = *address;
    if (parts.size() == 3) {
      if (parts[2].empty()) return badSpec(text, "the surface name is empty");
      spec.surface = std::string(parts[2]);
    }
    return spec;
  }
  return badSpec(text, core::concat("unknown device \"", kind, "\""));
}

core::Result<std::unique_ptr<GazeDevice>> openGazeDevice(const GazeDeviceSpec& spec,
                                                         const GazeDeviceContext& context) {
  using Made = core::Result<std::unique_ptr<GazeDevice>>;
  struct Maker {
    const GazeDeviceContext& context;
    Made operator()(const MouseSpec&) const {
      if (!context.cursor)
        return core::fail(
            "gaze device \"mouse\": no window to read the cursor from (use "
            "synthetic or a tracker when running headless)");
      return std::make_unique<MouseGazeDevice>(context.cursor, context.clock);
    }
    Made operator()(const TraceSpec& trace) const {
      auto loaded = readTraceFile(trace.path);
      if (!loaded) return std::unexpected(loaded.error());
      if (loaded->display.renderPx != context.display.renderPx)
        core::logWarning("trace ", trace.path, ": recorded at ", loaded->display.renderPx.x, "x",
                         loaded->display.renderPx.y, ", replayed in a ", context.display.renderPx.x,
                         "x", context.display.renderPx.y, " window; positions are not rescaled");
      return std::make_unique<TraceReplayDevice>(std::move(*loaded), trace.path, context.clock);
    }
    Made operator()(const SyntheticSpec& synthetic) const {
      SyntheticObserverSettings settings = context.synthetic;
      settings.seed = synthetic.seed;
      return std::make_unique<SyntheticGazeDevice>(context.display, settings, context.clock);
    }
    Made operator()(const OpenGazeSpec& openGaze) const {
      OpenGazeSettings settings;
      settings.host = openGaze.host;
      settings.port = openGaze.port;
      settings.screenPx = context.display.renderPx;
      return std::make_unique<OpenGazeDevice>(settings);
    }
    Made operator()(const PupilSpec& pupil) const {
      PupilSettings settings;
      settings.host = pupil.host;
      settings.port = pupil.port;
      settings.surface = pupil.surface;
      settings.screenPx = context.display.renderPx;
      return std::make_unique<PupilDevice>(settings);
    }
  };
  return std::visit(Maker{context}, spec);
}

}  // namespace fovea::gaze
