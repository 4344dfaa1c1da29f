#pragma once
// A fake Pupil Capture on loopback that the test drives frame by frame on its
// injected clock (all its ZeroMQ sockets on the test's thread): a ROUTER
// plays Pupil Remote, an XPUB streams msgpack gaze at 250 Hz of tracker time
// and shows when a subscriber has joined. Faults: killed (both sockets
// closed; it comes back on the same Remote port with a new publisher port)
// and stalled (hung: nothing answered or sent, the sockets stay open).
#define MSGPACK_NO_BOOST
#include <msgpack.hpp>
#include <zmq.hpp>

#include <cstdint>
#include <memory>
#include <string>

#include "engine/core/clock.hpp"

namespace fovea::gaze::testing {

class SteppedPupilPeer {
 public:
  SteppedPupilPeer() {
    open("tcp://127.0.0.1:*");
    const std::string endpoint = remote_->get(zmq::sockopt::last_endpoint);
    remotePort_ = std::stoi(endpoint.substr(endpoint.rfind(':') + 1));
  }
  int remotePort() const { return remotePort_; }
  void lookAt(double x, double y) {
    x_ = x;
    y_ = y;
  }

  // The tracker's turn: answer SUB_PORT requests, note subscribers, publish
  // the gaze due since the last step. ZeroMQ connects in the background in
  // real time, so while it has no subscriber the step waits up to 100 ms for
  // a request or a subscription to arrive (the device's sockets retry every
  // 10 ms). Returns the messages published so far after a subscriber joined.
  std::uint64_t step(double now) {
    if (!remote_ || stalled_) {
      nextRecordSec_ = now;
      return sent_;
    }
    const double waitUntil = core::steadySeconds() + (subscribed_ ? 0.0 : 0.1);
    do {
      zmq::pollitem_t items[] = {{remote_->handle(), 0, ZMQ_POLLIN, 0},
                                 {publisher_->handle(), 0, ZMQ_POLLIN, 0}};
      zmq::poll(items, 2, std::chrono::milliseconds(subscribed_ ? 0 : 1));
      answerRequests();
      readSubscriptions();
    } while (!subscribed_ && core::steadySeconds() < waitUntil);
    for (; nextRecordSec_ <= now; nextRecordSec_ += 0.004) {
      publisher_->send(zmq::str_buffer("gaze.3d.01."), zmq::send_flags::sndmore);
      publisher_->send(zmq::buffer(payload(1000.0 + nextRecordSec_ - epochSec_)));
      if (subscribed_) ++sent_;
    }
    return sent_;
  }

  void kill() {
    remote_.reset();
    publisher_.reset();
    subscribed_ = false;
  }
  // Pupil Capture restarted: Remote on the same port, a new publisher port,
  // its clock started over.
  void restart(double now) {
    open("tcp://127.0.0.1:" + std::to_string(remotePort_));
    nextRecordSec_ = now;
    epochSec_ = now;
  }
  void stall(bool stalled) {
    stalled_ = stalled;
    if (!stalled) subscribed_ = false;  // the device gave up on its old subscriber meanwhile
  }

 private:
  void open(const std::string& remoteEndpoint) {
    remote_ = std::make_unique<zmq::socket_t>(context_, zmq::socket_type::router);
    remote_->set(zmq::sockopt::linger, 0);
    remote_->bind(remoteEndpoint);
    publisher_ = std::make_unique<zmq::socket_t>(context_, zmq::socket_type::xpub);
    publisher_->set(zmq::sockopt::linger, 0);
    publisher_->set(zmq::sockopt::xpub_verbose, 1);  // every subscription, not just the first
    publisher_->bind("tcp://127.0.0.1:*");
    const std::string endpoint = publisher_->get(zmq::sockopt::last_endpoint);
    publisherPort_ = std::stoi(endpoint.substr(endpoint.rfind(':') + 1));
  }

  void answerRequests() {
    while (true) {
      zmq::message_t identity, empty, body;
      if (!remote_->recv(identity, zmq::recv_flags::dontwait)) return;
      if (!identity.more() || !remote_->recv(empty) || !empty.more() || !remote_->recv(body))
        continue;
      if (body.to_string() != "SUB_PORT") continue;
      remote_->send(identity, zmq::send_flags::sndmore);
      remote_->send(zmq::message_t(), zmq::send_flags::sndmore);
      remote_->send(zmq::buffer(std::to_string(publisherPort_)));
    }
  }

  void readSubscriptions() {
    zmq::message_t message;
    while (publisher_->recv(message, zmq::recv_flags::dontwait))
      if (message.size() > 0 && static_cast<const char*>(message.data())[0] == 1)
        subscribed_ = true;
  }

  std::string payload(double trackerSec) const {
    msgpack::sbuffer buffer;
    msgpack::packer<msgpack::sbuffer> pack(buffer);
    pack.pack_map(3);
    pack.pack(std::string("norm_pos"));
    pack.pack_array(2);
    pack.pack(x_);
    pack.pack(y_);
    pack.pack(std::string("confidence"));
    pack.pack(0.95);
    pack.pack(std::string("timestamp"));
    pack.pack(trackerSec);
    return {buffer.data(), buffer.size()};
  }

  zmq::context_t context_{1};
  std::unique_ptr<zmq::socket_t> remote_, publisher_;
  int remotePort_ = 0, publisherPort_ = 0;
  bool stalled_ = false;
  bool subscribed_ = false;
  double nextRecordSec_ = 0.0;
  double epochSec_ = 0.0;
  double x_ = 0.25, y_ = 0.25;
  std::uint64_t sent_ = 0;
};

}  // namespace fovea::gaze::testing
