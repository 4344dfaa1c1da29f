#include "tools/bench/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>

namespace fovea::tools {
namespace {

std::atomic<bool> stopRequested{false};

void onInterrupt(int) {
  stopRequested.store(true);
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C (or SIGTERM) ends the process at once
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace

ProgressBar::ProgressBar(std::string label, double total, std::FILE* out)
    : label_(std::move(label)),
      total_(total > 0.0 ? total : 1.0),
      out_(out),
      terminal_(isatty(fileno(out)) == 1),
      start_(std::chrono::steady_clock::now()) {}

double ProgressBar::elapsedSec() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressBar::update(double done) {
  done_ = done;
  if (!terminal_ || finished_) return;  // a log gets the phase's one line from finish()
  const auto now = std::chrono::steady_clock::now();
  const bool last = done >= total_;
  if (drawn_ && !last && now - lastDraw_ < std::chrono::milliseconds(200)) return;
  redraw();
}

void ProgressBar::redraw() {
  lastDraw_ = std::chrono::steady_clock::now();
  drawn_ = true;
  drawnDone_ = done_;
  const double fraction = std::clamp(done_ / total_, 0.0, 1.0);
  const double elapsed = elapsedSec();
  constexpr int width = 30;
  const int filled = static_cast<int>(fraction * width);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(width, '.');
  const std::string left =
      fraction > 0.0 ? formatDuration(elapsed * (1.0 - fraction) / fraction) : "?";
  std::fprintf(out_, "\r%s [%s] %3.0f%%  %s elapsed, %s left   ", label_.c_str(), bar.c_str(),
               100.0 * fraction, formatDuration(elapsed).c_str(), left.c_str());
  std::fflush(out_);
}

void ProgressBar::finish() {
  if (finished_) return;
  finished_ = true;
  if (terminal_) {
    // The line left on screen says where the phase ended (a throttled
    // update may not have drawn it).
    if (!drawn_ || drawnDone_ != done_) redraw();
    std::fprintf(out_, "\n");
  } else if (done_ >= total_) {
    std::fprintf(out_, "%s: done in %s\n", label_.c_str(), formatDuration(elapsedSec()).c_str());
  } else {
    std::fprintf(out_, "%s: stopped at %.0f %% after %s\n", label_.c_str(),
                 100.0 * std::clamp(done_ / total_, 0.0, 1.0),
                 formatDuration(elapsedSec()).c_str());
  }
  std::fflush(out_);
}

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds)) return "?";
  char text[32];
  if (seconds < 9.95) {  // a short phase's time still says something
    std::snprintf(text, sizeof text, "%.1f s", std::max(0.0, seconds));
    return text;
  }
  const long s = std::lround(seconds);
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
