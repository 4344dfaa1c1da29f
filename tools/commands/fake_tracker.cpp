// `fovea fake-tracker --protocol opengaze --port P --seconds T`: a small
// Gazepoint Open Gaze API server on 127.0.0.1 that streams a synthetic
// observer, so `fovea gaze --device opengaze:127.0.0.1:P` can be shown
// without a tracker. Port 0 picks a free port (printed).
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "engine/core/clock.hpp"
#include "engine/gaze/synthetic_observer.hpp"
#include "tools/cli.hpp"

namespace {

using namespace fovea;

struct Fd {
  int fd = -1;
  ~Fd() { reset(); }
  void reset(int next = -1) {
    if (fd >= 0) ::close(fd);
    fd = next;
  }
};

core::Result<int> listenLoopback(int port, Fd& listener) {
  listener.reset(::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0));
  const int one = 1;
  ::setsockopt(listener.fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(static_cast<uint16_t>(port));
  if (::bind(listener.fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      ::listen(listener.fd, 4) != 0)
    return core::fail("cannot listen on 127.0.0.1:", port, ": ", std::strerror(errno));
  socklen_t length = sizeof address;
  ::getsockname(listener.fd, reinterpret_cast<sockaddr*>(&address), &length);
  return int(ntohs(address.sin_port));
}

bool sendAll(int fd, const std::string& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (n <= 0) return false;
    done += size_t(n);
  }
  return true;
}

int runFakeTracker(const cli::Args& args) {
  const auto protocol = args.valueOr("protocol", "opengaze");
  const auto portText = args.valueOr("port", "4242");
  const auto secondsText = args.valueOr("seconds", "10");
  const auto rateText = args.valueOr("rate", "250");
  const auto seedText = args.valueOr("seed", "1");
  if (auto used = args.checkAllUsed(); !used) return cli::reportError("fake-tracker", used.error());
  if (protocol != "opengaze")
    return cli::reportError(
        "fake-tracker", {"--protocol: only \"opengaze\" is served, found \"" + protocol + "\""});
  int port = 0;
  double seconds = 0, rate = 0;
  unsigned long long seed = 0;
  char extra = 0;
  if (std::sscanf(portText.c_str(), "%d%c", &port, &extra) != 1 || port < 0 || port > 65535)
    return cli::reportError("fake-tracker",
                            {"--port: expected 0..65535, found \"" + portText + "\""});
  if (std::sscanf(secondsText.c_str(), "%lf%c", &seconds, &extra) != 1 || !(seconds > 0))
    return cli::reportError(
        "fake-tracker", {"--seconds: expected a positive number, found \"" + secondsText + "\""});
  if (std::sscanf(rateText.c_str(), "%lf%c", &rate, &extra) != 1 || !(rate >= 1 && rate <= 2000))
    return cli::reportError("fake-tracker",
                            {"--rate: expected 1..2000 Hz, found \"" + rateText + "\""});
  if (std::sscanf(seedText.c_str(), "%llu%c", &seed, &extra) != 1)
    return cli::reportError("fake-tracker",
                            {"--seed: expected a whole number, found \"" + seedText + "\""});

  Fd listener, client;
  auto bound = listenLoopback(port, listener);
  if (!bound) return cli::reportError("fake-tracker", bound.error());
  std::printf("fake-tracker: Open Gaze API on 127.0.0.1:%d for %g s at %g Hz\n", *bound, seconds,
              rate);
  std::fflush(stdout);

  // Screen fractions: the observer looks at a 1280 x 720 picture of the paper's display.
  const auto display = foveation::DisplayGeometry::paper();
  gaze::SyntheticObserverSettings settings;
  settings.seed = seed;
  settings.rateHz = rate;
  const double startSec = core::steadySeconds();
  gaze::SyntheticObserver observer(display, settings, startSec);
  bool sending = false;
  std::string commands;
  int clients = 0;
  unsigned long long records = 0;
  while (core::steadySeconds() - startSec < seconds) {
    if (client.fd < 0) {
      pollfd waiting{listener.fd, POLLIN, 0};
      if (::poll(&waiting, 1, 5) > 0) {
        client.reset(::accept(listener.fd, nullptr, nullptr));
        sending = false;
        commands.clear();
        ++clients;
      }
      while (observer.nextTimeSec() <= core::steadySeconds()) observer.next();  // time runs on
      continue;
    }
    pollfd waiting{client.fd, POLLIN, 0};
    if (::poll(&waiting, 1, 1) > 0) {
      char buffer[1024];
      const ssize_t n = ::recv(client.fd, buffer, sizeof buffer, 0);
      if (n <= 0) {
        client.reset();
        continue;
      }
      commands.append(buffer, size_t(n));
      for (size_t end; (end = commands.find('\n')) != std::string::npos;
           commands.erase(0, end + 1)) {
        const std::string line = commands.substr(0, end);
        const auto idStart = line.find("ID=\"");
        const std::string id =
            idStart == std::string::npos
                ? ""
                : line.substr(idStart + 4, line.find('"', idStart + 4) - idStart - 4);
        const bool on = line.find("STATE=\"1\"") != std::string::npos;
        if (id == "ENABLE_SEND_DATA") sending = on;
        if (!sendAll(client.fd, "<ACK ID=\"" + id + "\" STATE=\"" + (on ? "1" : "0") + "\" />\r\n"))
          client.reset();
      }
    }
    std::string batch;
    while (observer.nextTimeSec() <= core::steadySeconds()) {
      const auto observed = observer.next();
      if (!sending) continue;
      char line[200];
      std::snprintf(line, sizeof line,
                    "<REC TIME=\"%.4f\" FPOGX=\"%.5f\" FPOGY=\"%.5f\" FPOGS=\"0\" FPOGD=\"0\" "
                    "FPOGID=\"0\" FPOGV=\"%d\" />\r\n",
                    observed.sample.timeSec - startSec, observed.sample.positionPx.x / 1280.0,
                    observed.sample.positionPx.y / 720.0, observed.sample.valid ? 1 : 0);
      batch += line;
      ++records;
    }
    if (!batch.empty() && client.fd >= 0 && !sendAll(client.fd, batch)) client.reset();
  }
  std::printf("fake-tracker: served %d client(s), %llu records\n", clients, records);
  return 0;
}

const cli::Registration registration{
    "fake-tracker",
    "serve a synthetic observer over the Gazepoint Open Gaze API on 127.0.0.1: --protocol "
    "opengaze --port P --seconds T [--rate HZ --seed S]",
    runFakeTracker};

}  // namespace
