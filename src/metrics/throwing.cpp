#include "metrics/throwing.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace tilth::metrics {

ThrowingWidth throwing_width(const std::vector<double>& distance, const std::vector<double>& mass,
                             double bin_width, int bins, double share) {
  if (distance.size() != mass.size()) throw std::invalid_argument("throwing_width: sizes differ");
  if (!(bin_width > 0.0) || bins < 1 || !(share > 0.0 && share <= 1.0))
    throw std::invalid_argument("throwing_width: bad bins");
  ThrowingWidth w;
  w.bin_mass.assign(static_cast<std::size_t>(bins), 0.0);
  for (std::size_t p = 0; p < distance.size(); ++p) {
    const double d = distance[p];
    if (d < 0.0) {
      w.short_of_origin += mass[p];
      continue;
    }
    const double k = std::floor(d / bin_width);
    if (k >= bins) {
      w.beyond += mass[p];
      continue;
    }
    w.bin_mass[static_cast<std::size_t>(k)] += mass[p];
  }
  for (double m : w.bin_mass) w.thrown += m;
  w.width = std::numeric_limits<double>::quiet_NaN();
  if (!(w.thrown > 0.0)) return w;
  double sum = 0.0;
  for (std::size_t k = 0; k < w.bin_mass.size(); ++k) {
    sum += w.bin_mass[k];
    // Relative tolerance: a share reached exactly (95 of 100 equal pieces) is reached.
    if (sum >= share * w.thrown * (1.0 - 1e-12)) {
      w.width = static_cast<double>(k + 1) * bin_width;
      break;
    }
  }
  return w;
}

ThrowingUniformity throwing_uniformity(const std::vector<double>& bin_mass) {
  ThrowingUniformity u;
  u.bin_mass = bin_mass;
  const auto n = static_cast<double>(bin_mass.size());
  if (bin_mass.size() < 2) throw std::invalid_argument("throwing_uniformity: needs two bins");
  double mean = 0.0;
  for (double m : bin_mass) mean += m / n;
  if (!(mean > 0.0)) {
    u.percent = std::numeric_limits<double>::quiet_NaN();
    return u;
  }
  double ss = 0.0;
  for (double m : bin_mass) ss += (m - mean) * (m - mean);
  u.percent = (1.0 - std::sqrt(ss / (n - 1.0)) / mean) * 100.0;
  return u;
}

std::vector<double> bins_along(const std::vector<double>& position, const std::vector<double>& mass,
                               double start, double length, int bins) {
  if (position.size() != mass.size()) throw std::invalid_argument("bins_along: sizes differ");
  std::vector<double> out(static_cast<std::size_t>(bins), 0.0);
  for (std::size_t p = 0; p < position.size(); ++p) {
    const double k = std::floor((position[p] - start) / length);
    if (k >= 0.0 && k < bins) out[static_cast<std::size_t>(k)] += mass[p];
  }
  return out;
}

}  // namespace tilth::metrics
