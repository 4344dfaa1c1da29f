#include "engine/gaze/tcp_socket.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "engine/core/clock.hpp"

namespace fovea::gaze {
namespace {

int remainingMs(double deadline) {
  const double left = deadline - core::steadySeconds();
  return left <= 0 ? 0 : int(left * 1000.0) + 1;
}

}  // namespace

TcpSocket::TcpSocket(TcpSocket&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

TcpSocket& TcpSocket::operator=(TcpSocket&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

TcpSocket::~TcpSocket() { close(); }

void TcpSocket::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

core::Result<TcpSocket> TcpSocket::connect(const std::string& host, int port,
                                           std::chrono::milliseconds timeout) {
  const double deadline = core::steadySeconds() + std::chrono::duration<double>(timeout).count();
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  if (const int rc = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &found); rc != 0)
    return core::fail(host, ":", port, ": cannot resolve the host: ", ::gai_strerror(rc));
  std::string lastError = "no address";
  for (addrinfo* address = found; address; address = address->ai_next) {
    const int fd =
        ::socket(address->ai_family, address->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd < 0) {
      lastError = std::strerror(errno);
      continue;
    }
    TcpSocket socket(fd);
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);  // small records, low latency
    if (::connect(fd, address->ai_addr, address->ai_addrlen) != 0 && errno != EINPROGRESS) {
      lastError = std::strerror(errno);
      continue;
    }
    pollfd waiting{fd, POLLOUT, 0};
    const int ready = ::poll(&waiting, 1, remainingMs(deadline));
    if (ready <= 0) {
      lastError = ready == 0 ? "timed out" : std::strerror(errno);
      continue;
    }
    int error = 0;
    socklen_t length = sizeof error;
    ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &length);
    if (error != 0) {
      lastError = std::strerror(error);
      continue;
    }
    ::freeaddrinfo(found);
    return socket;
  }
  ::freeaddrinfo(found);
  return core::fail(host, ":", port, ": cannot connect: ", lastError);
}

core::Result<void> TcpSocket::sendAll(std::string_view bytes, std::chrono::milliseconds timeout) {
  const double deadline = core::steadySeconds() + std::chrono::duration<double>(timeout).count();
  while (!bytes.empty()) {
    const ssize_t sent = ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (sent > 0) {
      bytes.remove_prefix(std::size_t(sent));
      continue;
    }
    if (sent < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)
      return core::fail("send failed: ", std::strerror(errno));
    pollfd waiting{fd_, POLLOUT, 0};
    if (::poll(&waiting, 1, remainingMs(deadline)) <= 0) return core::fail("send timed out");
  }
  return {};
}

core::Result<TcpSocket::ReadResult> TcpSocket::readSome(std::span<char> buffer,
                                                        std::chrono::milliseconds timeout) {
  pollfd waiting{fd_, POLLIN, 0};
  const int ready = ::poll(&waiting, 1, int(timeout.count()));
  if (ready < 0) {
    if (errno == EINTR) return ReadResult{ReadStatus::timeout};
    return core::fail("poll failed: ", std::strerror(errno));
  }
  if (ready == 0) return ReadResult{ReadStatus::timeout};
  const ssize_t got = ::recv(fd_, buffer.data(), buffer.size(), 0);
  if (got > 0) return ReadResult{ReadStatus::data, std::size_t(got)};
  if (got == 0) return ReadResult{ReadStatus::closed};
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)
    return ReadResult{ReadStatus::timeout};
  return core::fail("receive failed: ", std::strerror(errno));
}

}  // namespace fovea::gaze
