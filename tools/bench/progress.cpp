#include "tools/bench/progress.hpp"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>

namespace fovea::tools {
namespace {

std::atomic<bool> stopRequested{false};

void onInterrupt(int) {
  stopRequested.store(true);
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C (or SIGTERM) ends the process at once
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace

ProgressBar::ProgressBar(std::string label, double total)
    : label_(std::move(label)),
      total_(total > 0.0 ? total : 1.0),
      start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(double done) {
  const auto now = std::chrono::steady_clock::now();
  const bool last = done >= total_;
  if (drawn_ && !last && now - lastDraw_ < std::chrono::milliseconds(200)) return;
  lastDraw_ = now;
  drawn_ = true;
  const double fraction = std::min(1.0, std::max(0.0, done / total_));
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  constexpr int width = 30;
  const int filled = static_cast<int>(fraction * width);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(width, '.');
  const std::string left =
      fraction > 0.0 ? formatDuration(elapsed * (1.0 - fraction) / fraction) : "?";
  std::fprintf(stderr, "\r%s [%s] %3.0f%%  %s elapsed, %s left   ", label_.c_str(), bar.c_str(),
               100.0 * fraction, formatDuration(elapsed).c_str(), left.c_str());
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds)) return "?";
  const long s = std::lround(seconds);
  char text[32];
  if (s < 60)
    std::snprintf(text, sizeof text, "%ld s", s);
  else
    std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

// SIGTERM (what `kill` and service managers send) is a request to stop too,
// so a stopped run still writes what it finished (`fovea gaze --record`
// saves its recording the same way).
void installInterruptHandler() {
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
}
bool interrupted() { return stopRequested.load(); }

}  // namespace fovea::tools
