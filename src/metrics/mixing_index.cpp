#include "metrics/mixing_index.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tilth::metrics {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

MixingIndex mixing_index(const std::vector<CellCount>& cells) {
  MixingIndex out;
  out.cells.assign(cells.size(), kNaN);
  for (const CellCount& c : cells) out.dry += c.dry, out.wet += c.wet;
  const double total = out.dry + out.wet;
  if (total <= 0.0) {
    out.index = kNaN;
    return out;
  }
  const double major = std::max(out.dry, out.wet);
  // f_k; an absent type's f is never used: its n_ki f_k is 0 in every cell.
  const double f_dry = out.dry > 0.0 ? major / out.dry : 0.0;
  const double f_wet = out.wet > 0.0 ? major / out.wet : 0.0;
  double weighted = 0.0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const double n = cells[i].dry + cells[i].wet;
    if (n <= 0.0) continue;
    const double a_dry = cells[i].dry * f_dry;
    const double a_wet = cells[i].wet * f_wet;
    const double m = std::max(a_dry, a_wet);
    const double p_dry = a_dry / m;
    const double p_wet = a_wet / m;
    // E - 1 = 1. P_wet = 1 exactly when the wet scaled count is the larger (or equal) one.
    const double i_prime = p_wet == 1.0 ? 2.0 - (p_dry + p_wet) : (p_dry + p_wet) - 2.0;
    out.cells[i] = 0.5 * (i_prime + 1.0);
    weighted += out.cells[i] * n;
  }
  out.index = weighted / total;
  return out;
}

IndexSpread index_spread(const std::vector<double>& indices) {
  IndexSpread s;
  double sum = 0.0;
  for (double v : indices)
    if (!std::isnan(v)) sum += v, ++s.spaces;
  if (s.spaces == 0) return {kNaN, kNaN, 0};
  s.mean = sum / static_cast<double>(s.spaces);
  if (s.spaces < 2) {
    s.cv = kNaN;
    return s;
  }
  double ss = 0.0;
  for (double v : indices)
    if (!std::isnan(v)) ss += (v - s.mean) * (v - s.mean);
  s.cv = std::sqrt(ss / static_cast<double>(s.spaces - 1)) / s.mean;
  return s;
}

}  // namespace tilth::metrics
