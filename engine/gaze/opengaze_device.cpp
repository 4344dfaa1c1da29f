#include "engine/gaze/opengaze_device.hpp"

#include <algorithm>
#include <array>

#include "engine/core/log.hpp"
#include "engine/gaze/opengaze_protocol.hpp"
#include "engine/gaze/tcp_socket.hpp"
#include "engine/gaze/tracker_clock.hpp"

namespace fovea::gaze {

OpenGazeDevice::OpenGazeDevice(OpenGazeSettings settings)
    : StreamingGazeDevice(settings.queueCapacity, settings.clock, settings.waitSlice),
      settings_(std::move(settings)) {
  start();
}

OpenGazeDevice::~OpenGazeDevice() { stop(); }

std::string OpenGazeDevice::describe() const {
  return core::concat("opengaze ", settings_.host, ":", settings_.port);
}

void OpenGazeDevice::run(std::stop_token stop) {
  auto backoff = settings_.backoffMin;
  bool firstAttempt = true;
  while (!stop.stop_requested()) {
    if (!firstAttempt) countReconnect();
    firstAttempt = false;
    auto socket = TcpSocket::connect(settings_.host, settings_.port, settings_.connectTimeout);
    bool healthy = false;
    if (socket) {
      const std::string enable = openGazeSetCommand("ENABLE_SEND_POG_FIX", 1) +
                                 openGazeSetCommand("ENABLE_SEND_TIME", 1) +
                                 openGazeSetCommand("ENABLE_SEND_DATA", 1);
      if (auto sent = socket->sendAll(enable, settings_.connectTimeout); sent) {
        healthy = stream(stop, *socket);
      } else {
        core::logWarning(describe(), ": ", sent.error().message);
      }
    } else {
      core::logDebug(describe(), ": ", socket.error().message);
    }
    setConnected(false);
    if (stop.stop_requested()) break;
    backoff = healthy ? settings_.backoffMin : std::min(backoff * 2, settings_.backoffMax);
    sleepFor(stop, backoff);
  }
}

bool OpenGazeDevice::stream(std::stop_token stop, TcpSocket& socket) {
  LineSplitter lines(settings_.maxLineBytes);
  TrackerClockMapping trackerClock;
  std::array<char, 16384> buffer;
  bool gotPoint = false;
  std::size_t oversizedSeen = 0;
  std::uint64_t lineNumber = 0;
  double lastDataSec = now();
  setConnected(true);
  const auto onLine = [&](std::string_view line) {
    ++lineNumber;
    auto record = parseOpenGazeRecord(line);
    if (!record)
      return countMalformed(core::concat("line ", lineNumber, ": ", record.error().message));
    auto point = openGazePoint(*record);
    if (!point)
      return countMalformed(core::concat("line ", lineNumber, ": ", point.error().message));
    if (!*point) return countIgnored();  // ACK, NACK, CAL, ...: not gaze
    const double arrival = now();
    GazeSample sample;
    sample.timeSec = (*point)->trackerTimeSec
                         ? trackerClock.toSteady(*(*point)->trackerTimeSec, arrival)
                         : arrival;
    sample.positionPx = {(*point)->xFraction * settings_.screenPx.x,
                         (*point)->yFraction * settings_.screenPx.y};
    sample.valid = (*point)->valid;
    sample.confidence = sample.valid ? 1.0f : 0.0f;
    sample.source = GazeSource::opengaze;
    publish(sample);
    gotPoint = true;
  };
  while (!stop.stop_requested()) {
    beginWait();
    auto read = socket.readSome(buffer, waitSlice());
    if (!read) {
      core::logWarning(describe(), ": ", read.error().message, "; reconnecting");
      break;
    }
    if (read->status == TcpSocket::ReadStatus::closed) {
      core::logInfo(describe(), ": the tracker closed the connection; reconnecting");
      break;
    }
    const double nowSec = now();
    if (read->status == TcpSocket::ReadStatus::timeout) {
      if (nowSec - lastDataSec > std::chrono::duration<double>(settings_.stallTimeout).count()) {
        core::logWarning(describe(), ": no data for ",
                         std::chrono::duration<double>(settings_.stallTimeout).count(),
                         " s; reconnecting");
        break;
      }
      continue;
    }
    lastDataSec = nowSec;
    lines.feed(std::string_view(buffer.data(), read->bytes), onLine);
    noteBufferedBytes(lines.peakPendingBytes());
    for (; oversizedSeen < lines.oversizedLines(); ++oversizedSeen)
      countMalformed(core::concat("a line longer than ", settings_.maxLineBytes,
                                  " bytes, dropped up to its newline (fovea accepts lines of at "
                                  "most ",
                                  settings_.maxLineBytes, " bytes; a record is under 300)"));
  }
  return gotPoint;
}

}  // namespace fovea::gaze
