#pragma once
// A non-blocking TCP client socket (POSIX). Every call returns within the
// timeout it is given, so a device thread can check for stop requests.
#include <chrono>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "engine/core/result.hpp"

namespace fovea::gaze {

class TcpSocket {
 public:
  TcpSocket() = default;
  TcpSocket(TcpSocket&& other) noexcept;
  TcpSocket& operator=(TcpSocket&& other) noexcept;
  TcpSocket(const TcpSocket&) = delete;
  TcpSocket& operator=(const TcpSocket&) = delete;
  ~TcpSocket();

  // Resolves host (numeric or a name) and connects, waiting at most `timeout`.
  static core::Result<TcpSocket> connect(const std::string& host, int port,
                                         std::chrono::milliseconds timeout);
  // Sends all of `bytes`, waiting at most `timeout` in total.
  core::Result<void> sendAll(std::string_view bytes, std::chrono::milliseconds timeout);

  enum class ReadStatus { data, timeout, closed };
  struct ReadResult {
    ReadStatus status;
    std::size_t bytes = 0;
  };
  // Waits up to `timeout` for data and reads what is there (at most buffer.size()).
  core::Result<ReadResult> readSome(std::span<char> buffer, std::chrono::milliseconds timeout);
  bool isOpen() const { return fd_ >= 0; }
  void close();

 private:
  explicit TcpSocket(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace fovea::gaze
