#include "metrics/surface_layer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tilth::metrics {

std::vector<long> top_view_owners(double x0, double x1, double y0, double y1, double pixel,
                                  std::span<const double> x, std::span<const double> y,
                                  std::span<const double> z, std::span<const double> radius,
                                  const std::function<bool(std::size_t)>& counted) {
  const int nx = std::max(1, static_cast<int>(std::lround((x1 - x0) / pixel)));
  const int ny = std::max(1, static_cast<int>(std::lround((y1 - y0) / pixel)));
  const double px = (x1 - x0) / nx, py = (y1 - y0) / ny;
  std::vector<double> top(static_cast<std::size_t>(nx) * ny,
                          -std::numeric_limits<double>::infinity());
  std::vector<long> owner(top.size(), -1);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!counted(i)) continue;
    const double r = radius[i];
    // Pixels whose centres the sphere's disc covers.
    const int ix0 = std::max(0, static_cast<int>(std::floor((x[i] - r - x0) / px - 0.5)));
    const int ix1 = std::min(nx - 1, static_cast<int>(std::ceil((x[i] + r - x0) / px - 0.5)));
    const int iy0 = std::max(0, static_cast<int>(std::floor((y[i] - r - y0) / py - 0.5)));
    const int iy1 = std::min(ny - 1, static_cast<int>(std::ceil((y[i] + r - y0) / py - 0.5)));
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix) {
        const double dx = x0 + (ix + 0.5) * px - x[i];
        const double dy = y0 + (iy + 0.5) * py - y[i];
        const double d2 = r * r - dx * dx - dy * dy;
        if (d2 < 0.0) continue;
        const double h = z[i] + std::sqrt(d2);
        const auto k = static_cast<std::size_t>(iy) * nx + ix;
        if (h > top[k]) top[k] = h, owner[k] = static_cast<long>(i);
      }
  }
  return owner;
}

std::vector<bool> visible_from_above(const SamplingSpace& s, double pixel,
                                     std::span<const double> x, std::span<const double> y,
                                     std::span<const double> z, std::span<const double> radius,
                                     std::span<const ParticleType> type) {
  const std::vector<long> owner =
      top_view_owners(s.lo.x(), s.hi.x(), s.lo.y(), s.hi.y(), pixel, x, y, z, radius,
                      [&](std::size_t i) { return type[i] != ParticleType::kIgnored; });
  std::vector<bool> seen(type.size(), false);
  for (long o : owner)
    if (o >= 0) seen[static_cast<std::size_t>(o)] = true;
  return seen;
}

}  // namespace tilth::metrics
