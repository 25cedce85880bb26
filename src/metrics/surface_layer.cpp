#include "metrics/surface_layer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tilth::metrics {

std::vector<bool> visible_from_above(const SamplingSpace& s, double pixel,
                                     std::span<const double> x, std::span<const double> y,
                                     std::span<const double> z, std::span<const double> radius,
                                     std::span<const ParticleType> type) {
  const int nx = std::max(1, static_cast<int>(std::lround((s.hi.x() - s.lo.x()) / pixel)));
  const int ny = std::max(1, static_cast<int>(std::lround((s.hi.y() - s.lo.y()) / pixel)));
  const double px = (s.hi.x() - s.lo.x()) / nx, py = (s.hi.y() - s.lo.y()) / ny;
  std::vector<double> top(static_cast<std::size_t>(nx) * ny,
                          -std::numeric_limits<double>::infinity());
  std::vector<long> owner(top.size(), -1);
  for (std::size_t i = 0; i < type.size(); ++i) {
    if (type[i] == ParticleType::kIgnored) continue;
    const double r = radius[i];
    // Pixels whose centres the sphere's disc covers.
    const int x0 = std::max(0, static_cast<int>(std::floor((x[i] - r - s.lo.x()) / px - 0.5)));
    const int x1 = std::min(nx - 1, static_cast<int>(std::ceil((x[i] + r - s.lo.x()) / px - 0.5)));
    const int y0 = std::max(0, static_cast<int>(std::floor((y[i] - r - s.lo.y()) / py - 0.5)));
    const int y1 = std::min(ny - 1, static_cast<int>(std::ceil((y[i] + r - s.lo.y()) / py - 0.5)));
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix) {
        const double dx = s.lo.x() + (ix + 0.5) * px - x[i];
        const double dy = s.lo.y() + (iy + 0.5) * py - y[i];
        const double d2 = r * r - dx * dx - dy * dy;
        if (d2 < 0.0) continue;
        const double h = z[i] + std::sqrt(d2);
        const auto k = static_cast<std::size_t>(iy) * nx + ix;
        if (h > top[k]) top[k] = h, owner[k] = static_cast<long>(i);
      }
  }
  std::vector<bool> seen(type.size(), false);
  for (long o : owner)
    if (o >= 0) seen[static_cast<std::size_t>(o)] = true;
  return seen;
}

}  // namespace tilth::metrics
