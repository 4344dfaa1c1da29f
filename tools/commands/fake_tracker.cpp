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
#include <memory>
#include <string>

#include "engine/core/clock.hpp"
#include "engine/gaze/synthetic_observer.hpp"
#include "tools/cli.hpp"
#include "tools/cli_options.hpp"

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

struct Options {
  std::string protocol = "opengaze";
  int port = 4242;
  double seconds = 10.0;
  double rate = 250.0;
  std::uint64_t seed = 1;
};

int runFakeTracker(const Options& o) {
  Fd listener, client;
  auto bound = listenLoopback(o.port, listener);
  if (!bound) return cli::reportError("fake-tracker", bound.error());
  std::printf("fake-tracker: Open Gaze API on 127.0.0.1:%d for %g s at %g Hz\n", *bound, o.seconds,
              o.rate);
  std::fflush(stdout);

  // Screen fractions: the observer looks at a 1280 x 720 picture of the paper's display.
  const auto display = foveation::DisplayGeometry::paper();
  gaze::SyntheticObserverSettings settings;
  settings.seed = o.seed;
  settings.rateHz = o.rate;
  const double startSec = core::steadySeconds();
  gaze::SyntheticObserver observer(display, settings, startSec);
  bool sending = false;
  std::string commands;
  int clients = 0;
  unsigned long long records = 0;
  while (core::steadySeconds() - startSec < o.seconds) {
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

cli::Run declareFakeTracker(CLI::App& app) {
  auto o = std::make_shared<Options>();
  cli::addChoice(app, "--protocol", o->protocol, {"opengaze"},
                 "the tracker protocol served (Gazepoint's Open Gaze API)");
  cli::addWholeNumber(app, "--port", o->port, 0, 65535, "the TCP port; 0 picks a free one", "P");
  cli::addPositiveNumber(app, "--seconds", o->seconds, std::numeric_limits<double>::infinity(),
                         "how long to serve", "T");
  cli::addNumber(app, "--rate", o->rate, 1.0, 2000.0, "samples per second", "HZ");
  cli::addWholeNumber(app, "--seed", o->seed, 0, std::numeric_limits<long long>::max(),
                      "the synthetic observer's seed", "S");
  return [o](const std::string&) { return runFakeTracker(*o); };
}

const cli::Registration registration{
    "fake-tracker", "serve a synthetic observer over the Gazepoint Open Gaze API on 127.0.0.1",
    declareFakeTracker};

}  // namespace
