#include "app/progress.h"

#include <cstdio>

#include <fmt/format.h>

namespace tilth::app {

void Progress::update(double t) {
  if (!enabled_) return;
  auto now = std::chrono::steady_clock::now();
  // Why 0.2 s: often enough to feel live, rare enough to cost nothing.
  if (shown_ && now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  shown_ = true;
  double elapsed = std::chrono::duration<double>(now - start_).count();
  double eta = t > 0 ? elapsed * (end_ - t) / t : 0.0;
  fmt::print(stderr, "\r  {:7.1f} s elapsed   t = {:8.4f} / {:g} s   ETA {:7.1f} s ", elapsed, t,
             end_, eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (enabled_ && shown_) fmt::print(stderr, "\n");
}

}  // namespace tilth::app
