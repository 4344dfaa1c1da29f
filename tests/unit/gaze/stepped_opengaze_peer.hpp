#pragma once
// A fake Gazepoint Open Gaze server on loopback that the test drives frame
// by frame (step) on its injected clock, with the faults of issue 18 built
// in: killed mid-record, stalled with its connections open, a garbage flood
// at full socket speed, its clock jumping backwards, and a port that refuses
// until the server listens (again). Records are written by hand here, as
// Gazepoint sends them, at 250 Hz of tracker time.
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "tests/unit/gaze/loopback.hpp"

namespace fovea::gaze::testing {

class SteppedOpenGazePeer {
 public:
  // Listening at once (refusing = false) or only after listen() is called.
  explicit SteppedOpenGazePeer(bool refusing = false) {
    port_ = listener_.port();
    if (refusing) listener_.close();
    listening_ = !refusing;
  }
  ~SteppedOpenGazePeer() {
    stopFlood();
    for (Client& c : clients_) ::close(c.fd);
  }
  int port() const { return port_; }
  // Where the gaze is, as screen fractions (FPOGX, FPOGY).
  void lookAt(double x, double y) {
    x_ = x;
    y_ = y;
  }

  // The tracker's turn at time `now`: take new connections, read their SET
  // commands and send every record due since the last step to those that
  // enabled data. Returns the records sent so far to live clients.
  std::uint64_t step(double now) {
    if (!listening_ || stalled_) {
      nextRecordSec_ = now;  // a stalled or dead tracker sends no backlog later
      return sent_;
    }
    for (int fd; (fd = listener_.accept(0)) >= 0;) clients_.push_back({fd, {}, false});
    std::string batch;
    for (; nextRecordSec_ <= now; nextRecordSec_ += 0.004)
      batch += record(trackerTime(nextRecordSec_));
    const std::uint64_t records = std::uint64_t(std::count(batch.begin(), batch.end(), '\n'));
    for (size_t i = 0; i < clients_.size();) {
      Client& c = clients_[i];
      if (!readCommands(c)) {
        ::close(c.fd);
        clients_.erase(clients_.begin() + std::ptrdiff_t(i));
        continue;
      }
      if (c.sending && !flooding_ && !batch.empty()) {
        writeAll(c.fd, batch);
        sent_ += records;
      }
      ++i;
    }
    return sent_;
  }

  // Half a record, then the process is gone: connections and listener closed.
  void killMidRecord() {
    for (Client& c : clients_) {
      const std::string half = record(trackerTime(nextRecordSec_));
      writeAll(c.fd, half.substr(0, half.size() / 2));
      ::close(c.fd);
    }
    clients_.clear();
    listener_.close();
    listening_ = false;
  }
  // Listens (again) on the same port; a restarted tracker's clock starts over.
  void listen(double now, bool clockRestarts) {
    listener_.listen(port_);
    listening_ = true;
    nextRecordSec_ = now;
    if (clockRestarts) trackerEpochSec_ = now;
  }
  // Hung: accepts, reads and sends nothing; the connections stay open.
  void stall(bool stalled) { stalled_ = stalled; }
  // The tracker's clock jumps back by `seconds` (the records keep coming).
  void jumpClockBack(double seconds) { trackerEpochSec_ += seconds; }

  // A thread writes garbage to every data client as fast as the socket takes
  // it, until stopFlood(): random bytes, broken records, lines far over the
  // client's limit, and runs without a newline. Each chunk ends in a newline
  // so the records after the flood start on a line of their own.
  void startFlood() {
    flooding_ = true;
    std::vector<int> fds;
    for (const Client& c : clients_)
      if (c.sending) fds.push_back(c.fd);
    flood_ = std::jthread([this, fds](std::stop_token stop) {
      const std::string chunk = garbage();
      while (!stop.stop_requested())
        for (int fd : fds) {
          pollfd waiting{fd, POLLOUT, 0};
          if (::poll(&waiting, 1, 5) <= 0) continue;
          writeAll(fd, chunk);
          floodBytes_ += chunk.size();
        }
    });
  }
  void stopFlood() {
    if (!flood_.joinable()) return;
    flood_.request_stop();
    flood_.join();
    flooding_ = false;
  }
  std::uint64_t floodBytes() const { return floodBytes_.load(); }

 private:
  struct Client {
    int fd;
    std::string commands;
    bool sending;
  };

  double trackerTime(double now) const { return 1000.0 + now - trackerEpochSec_; }

  std::string record(double trackerSec) const {
    char line[200];
    std::snprintf(line, sizeof line,
                  "<REC TIME=\"%.4f\" FPOGX=\"%.5f\" FPOGY=\"%.5f\" FPOGS=\"0\" FPOGD=\"0\" "
                  "FPOGID=\"1\" FPOGV=\"1\" />\r\n",
                  trackerSec, x_, y_);
    return line;
  }

  // Reads what the client sent (non-blocking); false once it has gone away.
  static bool readCommands(Client& c) {
    char buffer[1024];
    while (true) {
      const ssize_t n = ::recv(c.fd, buffer, sizeof buffer, MSG_DONTWAIT);
      if (n == 0) return false;
      if (n < 0) return errno == EAGAIN || errno == EWOULDBLOCK;
      c.commands.append(buffer, size_t(n));
      if (c.commands.find("ENABLE_SEND_DATA\" STATE=\"1\"") != std::string::npos) c.sending = true;
    }
  }

  static std::string garbage() {
    std::string chunk;
    std::uint64_t state = 0x9e3779b97f4a7c15ull;
    for (int i = 0; i < 16384; ++i) {  // random bytes, a newline now and then
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      chunk += char(state >> 56);
    }
    chunk += "\n<REC FPOGX=\"nan\" FPOGY=\"1e999\" FPOGV=\"1\" />\r\n";
    chunk += "<REC TIME=\"-\" FPOGX=\"0.5\" FPOGY=\"0.5\" FPOGV=\"2\" />\r\n";
    chunk += "<REC FPOGX=\"0.5\" FPOGY=\"0.5\"";  // no end, and then a line too long
    chunk += std::string(100000, 'A');
    chunk += "\r\n";
    return chunk;
  }

  LoopbackListener listener_;
  int port_ = 0;
  bool listening_ = false;
  bool stalled_ = false;
  std::atomic<bool> flooding_{false};
  std::vector<Client> clients_;
  double nextRecordSec_ = 0.0;
  double trackerEpochSec_ = 0.0;
  double x_ = 0.25, y_ = 0.25;
  std::uint64_t sent_ = 0;
  std::atomic<std::uint64_t> floodBytes_{0};
  std::jthread flood_;
};

}  // namespace fovea::gaze::testing
