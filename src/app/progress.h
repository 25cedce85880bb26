// The progress line (elapsed, simulated time, ETA) shown only when stderr is a terminal.
#pragma once

#include <chrono>

namespace tilth::app {

class Progress {
 public:
  Progress(double end, bool enabled)
      : end_(end), enabled_(enabled), start_(std::chrono::steady_clock::now()) {}
  void update(double t);
  void finish();

 private:
  double end_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_{};
  bool shown_ = false;
};

}  // namespace tilth::app
