#pragma once
// The one clock of the engine: a steady clock in seconds. Gaze samples, frame
// times and fenced GPU timings all use it, so they can be compared.
#include <chrono>

namespace fovea::core {

inline double steadySeconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

class Stopwatch {
 public:
  Stopwatch() : start_(steadySeconds()) {}
  double elapsedSec() const { return steadySeconds() - start_; }
  double elapsedMs() const { return elapsedSec() * 1000.0; }
  void restart() { start_ = steadySeconds(); }

 private:
  double start_;
};

}  // namespace fovea::core
