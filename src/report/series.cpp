#include "report/series.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace tilth::report {

XY min_max_thin(const std::vector<double>& x, const std::vector<double>& y, std::size_t buckets) {
  const std::size_t n = std::min(x.size(), y.size());
  if (buckets == 0 || n <= 2 * buckets)
    return {{x.begin(), x.begin() + static_cast<long>(n)},
            {y.begin(), y.begin() + static_cast<long>(n)}};
  XY out;
  auto keep = [&](std::size_t i) {
    if (!out.x.empty() && out.x.back() == x[i] && out.y.back() == y[i]) return;
    out.x.push_back(x[i]);
    out.y.push_back(y[i]);
  };
  keep(0);
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t lo = 1 + (n - 2) * b / buckets, hi = 1 + (n - 2) * (b + 1) / buckets;
    if (lo >= hi) continue;
    std::size_t imin = lo, imax = lo;
    for (std::size_t i = lo; i < hi; ++i) {
      if (y[i] < y[imin]) imin = i;
      if (y[i] > y[imax]) imax = i;
    }
    keep(std::min(imin, imax));
    keep(std::max(imin, imax));
  }
  keep(n - 1);
  return out;
}

CrankCycle fold_by_angle(const std::vector<double>& t, const std::vector<double>& angle_rad,
                         const std::vector<double>& value, double from, std::size_t bins) {
  constexpr double kTurn = 2.0 * std::numbers::pi;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CrankCycle c;
  const double width = 360.0 / static_cast<double>(bins);
  std::vector<double> sum(bins, 0.0);
  std::vector<long> count(bins, 0);
  c.min.assign(bins, nan);
  c.max.assign(bins, nan);
  double first = nan, last = nan;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from - 1e-12) continue;
    if (std::isnan(first)) first = angle_rad[i];
    last = angle_rad[i];
    double turn = std::fmod(angle_rad[i], kTurn);
    if (turn < 0.0) turn += kTurn;
    const auto b =
        std::min(bins - 1, static_cast<std::size_t>(turn / kTurn * static_cast<double>(bins)));
    sum[b] += value[i];
    ++count[b];
    c.min[b] = std::isnan(c.min[b]) ? value[i] : std::min(c.min[b], value[i]);
    c.max[b] = std::isnan(c.max[b]) ? value[i] : std::max(c.max[b], value[i]);
  }
  for (std::size_t b = 0; b < bins; ++b) {
    c.angle_deg.push_back((static_cast<double>(b) + 0.5) * width);
    c.mean.push_back(count[b] ? sum[b] / static_cast<double>(count[b]) : nan);
  }
  c.turns = std::isnan(first) ? 0.0 : std::abs(last - first) / kTurn;
  return c;
}

}  // namespace tilth::report
