#include "engine/gaze/pupil_device.hpp"

#include <algorithm>
#include <charconv>
#include <optional>

#include <zmq.hpp>

#include "engine/core/log.hpp"
#include "engine/gaze/pupil_protocol.hpp"
#include "engine/gaze/tracker_clock.hpp"

namespace fovea::gaze {
namespace {

constexpr int kReconnectMs = 10;

std::string endpoint(const std::string& host, int port) {
  return core::concat("tcp://", host, ":", port);
}

}  // namespace

PupilDevice::PupilDevice(PupilSettings settings)
    : StreamingGazeDevice(settings.queueCapacity, settings.clock, settings.waitSlice),
      settings_(std::move(settings)) {
  start();
}

bool PupilDevice::waitReadable(zmq::socket_t& socket, std::stop_token stop,
                               std::chrono::milliseconds timeout) {
  const double deadline = now() + std::chrono::duration<double>(timeout).count();
  while (!stop.stop_requested()) {
    beginWait();
    zmq::pollitem_t item{socket.handle(), 0, ZMQ_POLLIN, 0};
    zmq::poll(&item, 1, waitSlice());
    if (item.revents & ZMQ_POLLIN) return true;
    if (now() >= deadline) return false;
  }
  return false;
}

PupilDevice::~PupilDevice() { stop(); }

std::string PupilDevice::describe() const {
  return core::concat("pupil ", settings_.host, ":", settings_.port, " ", topic());
}

std::string PupilDevice::topic() const {
  return settings_.surface.empty() ? std::string("gaze.") : "surfaces." + settings_.surface;
}

void PupilDevice::run(std::stop_token stop) {
  zmq::context_t context(1);
  auto backoff = settings_.backoffMin;
  bool firstAttempt = true;
  const std::string subscription = topic();
  while (!stop.stop_requested()) {
    if (!firstAttempt) countReconnect();
    firstAttempt = false;
    bool healthy = false;
    try {
      // A REQ socket that timed out is stuck waiting for its reply, so each
      // attempt uses a new one.
      zmq::socket_t request(context, zmq::socket_type::req);
      request.set(zmq::sockopt::linger, 0);
      // ZeroMQ retries a refused connection every 100 ms by default: the whole
      // budget for finding a tracker that came back (issue 18).
      request.set(zmq::sockopt::reconnect_ivl, kReconnectMs);
      request.connect(endpoint(settings_.host, settings_.port));
      request.send(zmq::str_buffer("SUB_PORT"), zmq::send_flags::dontwait);
      std::optional<int> subPort;
      if (waitReadable(request, stop, settings_.requestTimeout)) {
        zmq::message_t reply;
        if (request.recv(reply, zmq::recv_flags::dontwait)) {
          const std::string_view text(static_cast<const char*>(reply.data()), reply.size());
          int port = 0;
          const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), port);
          if (ec == std::errc{} && end == text.data() + text.size() && port > 0 && port < 65536)
            subPort = port;
          else
            countMalformed(core::concat("SUB_PORT reply: expected a port number, found \"",
                                        text.substr(0, 40), "\""));
        }
      } else if (!stop.stop_requested()) {
        core::logDebug(describe(), ": Pupil Remote did not answer SUB_PORT");
      }
      if (subPort) {
        zmq::socket_t subscriber(context, zmq::socket_type::sub);
        subscriber.set(zmq::sockopt::linger, 0);
        // Hostile peers: libzmq reads a frame's declared length first and
        // drops the connection when it is above maxMessageBytes, before
        // allocating (a frame claiming 4 GB costs nothing); parsePupilMessage
        // then refuses payloads above kMaxPupilPayloadBytes with a message.
        subscriber.set(zmq::sockopt::reconnect_ivl, kReconnectMs);
        subscriber.set(zmq::sockopt::maxmsgsize, settings_.maxMessageBytes);
        subscriber.set(zmq::sockopt::subscribe, subscription);
        subscriber.connect(endpoint(settings_.host, *subPort));
        setConnected(true);
        TrackerClockMapping trackerClock;
        double lastMessageSec = now();
        const double stallSec = std::chrono::duration<double>(settings_.stallTimeout).count();
        while (!stop.stop_requested()) {
          if (!waitReadable(subscriber, stop, waitSlice())) {
            if (now() - lastMessageSec > stallSec) break;
            continue;
          }
          std::vector<zmq::message_t> frames;
          zmq::message_t frame;
          while (subscriber.recv(frame, zmq::recv_flags::dontwait)) {
            frames.push_back(std::move(frame));
            if (!frames.back().more()) break;
          }
          if (frames.empty()) continue;
          lastMessageSec = now();
          std::size_t messageBytes = 0;
          for (const zmq::message_t& part : frames) messageBytes += part.size();
          noteBufferedBytes(messageBytes);
          if (frames.size() < 2) {
            countMalformed(core::concat("a message of ", frames.size(),
                                        " frame(s), expected [topic, payload]"));
            continue;
          }
          const std::string_view topicText(static_cast<const char*>(frames[0].data()),
                                           frames[0].size());
          auto points = parsePupilMessage(
              topicText, {static_cast<const char*>(frames[1].data()), frames[1].size()});
          if (!points) {
            countMalformed(points.error().message);
            continue;
          }
          if (points->empty()) countIgnored();
          for (const PupilPoint& point : *points) {
            const double arrival = now();
            GazeSample sample;
            sample.timeSec = point.trackerTimeSec
                                 ? trackerClock.toSteady(*point.trackerTimeSec, arrival)
                                 : arrival;
            // norm_pos: bottom-left origin, +y up -> window pixels, top-left, +y down.
            sample.positionPx = {point.normPos.x * settings_.screenPx.x,
                                 (1.0 - point.normPos.y) * settings_.screenPx.y};
            sample.confidence = float(std::clamp(point.confidence, 0.0, 1.0));
            sample.valid = point.confidence >= settings_.minConfidence;
            sample.source = GazeSource::pupil;
            publish(sample);
            healthy = true;
          }
        }
        if (!stop.stop_requested())
          core::logWarning(describe(), ": no gaze for ", stallSec, " s; asking Pupil Remote again");
      }
    } catch (const zmq::error_t& error) {
      core::logWarning(describe(), ": ZeroMQ error: ", error.what());
    }
    setConnected(false);
    if (stop.stop_requested()) break;
    backoff = healthy ? settings_.backoffMin : std::min(backoff * 2, settings_.backoffMax);
    sleepFor(stop, backoff);
  }
}

}  // namespace fovea::gaze
