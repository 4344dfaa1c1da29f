#pragma once
// A one-line progress bar with the time left, on stderr, for long runs
// (aoref, bench), and Ctrl-C as a request to stop: the first SIGINT sets a
// flag the loops check, so they finish the row at hand, write what is done
// and exit; a second SIGINT kills as usual.
#include <chrono>
#include <cstddef>
#include <string>

namespace fovea::tools {

class ProgressBar {
 public:
  ProgressBar(std::string label, double total);
  // Redraws at most 5 times a second (and always at the end).
  void update(double done);
  void finish();  // ends the line

 private:
  std::string label_;
  double total_;
  std::chrono::steady_clock::time_point start_, lastDraw_;
  bool drawn_ = false;
};

// "1:05" or "12 s".
std::string formatDuration(double seconds);

void installInterruptHandler();
bool interrupted();

}  // namespace fovea::tools
