#pragma once
// Progress of long runs (aoref, bench) on stderr, and Ctrl-C as a request to
// stop: the first SIGINT sets a flag the loops check, so they finish the row
// at hand, write what is done and exit; a second SIGINT kills as usual.
//
// What is printed fits where it goes (the tqdm / indicatif convention): on a
// terminal a one-line bar with the time left, redrawn in place with '\r'; in
// a file or a pipe nothing per step and one line when the phase ends, with
// its time ("  frames: done in 1:05"), so a redirected log holds no redraws.
#include <chrono>
#include <cstdio>
#include <string>

namespace fovea::tools {

class ProgressBar {
 public:
  // `out` must stay open while the bar lives; whether it is a terminal
  // (isatty) is asked once, here.
  ProgressBar(std::string label, double total, std::FILE* out = stderr);
  // On a terminal: redraws at most 5 times a second (and always at the end).
  void update(double done);
  // Ends the phase: on a terminal the bar's line (drawn where the phase
  // ended), elsewhere the one line
  // with its time ("done in", or "stopped at N %" when it ended early).
  // Only the first call prints.
  void finish();

 private:
  void redraw();
  double elapsedSec() const;

  std::string label_;
  double total_;
  std::FILE* out_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, lastDraw_;
  double done_ = 0.0, drawnDone_ = 0.0;
  bool drawn_ = false, finished_ = false;
};

// "1:05", "12 s" or, under 10 s, "3.4 s".
std::string formatDuration(double seconds);

void installInterruptHandler();
bool interrupted();

}  // namespace fovea::tools
