#pragma once
// Logging to stderr with a level filter; the sink can be replaced (tests
// capture messages, the game shows them in the HUD).
#include <functional>
#include <string>
#include <string_view>

#include "engine/core/result.hpp"

namespace fovea::core {

enum class LogLevel { debug, info, warning, error };

using LogSink = std::function<void(LogLevel, std::string_view)>;

void setLogLevel(LogLevel minimum);
LogLevel logLevel();
// Replaces the sink; returns the previous one so a scope can restore it.
LogSink setLogSink(LogSink sink);
void logMessage(LogLevel level, std::string_view message);
const char* logLevelName(LogLevel level);

template <class... Parts>
void logDebug(const Parts&... parts) {
  if (logLevel() <= LogLevel::debug) logMessage(LogLevel::debug, concat(parts...));
}
template <class... Parts>
void logInfo(const Parts&... parts) {
  if (logLevel() <= LogLevel::info) logMessage(LogLevel::info, concat(parts...));
}
template <class... Parts>
void logWarning(const Parts&... parts) {
  logMessage(LogLevel::warning, concat(parts...));
}
template <class... Parts>
void logError(const Parts&... parts) {
  logMessage(LogLevel::error, concat(parts...));
}

}  // namespace fovea::core
