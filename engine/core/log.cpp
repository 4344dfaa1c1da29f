#include "engine/core/log.hpp"

#include <atomic>
#include <cstdio>
#include <mutex>

namespace fovea::core {
namespace {

std::atomic<LogLevel> minimumLevel{LogLevel::info};
std::mutex sinkMutex;

void writeToStderr(LogLevel level, std::string_view message) {
  std::fprintf(stderr, "[%s] %.*s\n", logLevelName(level), static_cast<int>(message.size()),
               message.data());
}

LogSink& currentSink() {
  static LogSink sink = writeToStderr;
  return sink;
}

}  // namespace

void setLogLevel(LogLevel minimum) { minimumLevel = minimum; }
LogLevel logLevel() { return minimumLevel; }

LogSink setLogSink(LogSink sink) {
  std::lock_guard lock(sinkMutex);
  LogSink previous = std::move(currentSink());
  currentSink() = sink ? std::move(sink) : LogSink(writeToStderr);
  return previous;
}

void logMessage(LogLevel level, std::string_view message) {
  if (level < minimumLevel) return;
  std::lock_guard lock(sinkMutex);
  currentSink()(level, message);
}

const char* logLevelName(LogLevel level) {
  switch (level) {
    case LogLevel::debug: return "debug";
    case LogLevel::info: return "info";
    case LogLevel::warning: return "warning";
    case LogLevel::error: return "error";
  }
  return "?";
}

}  // namespace fovea::core
