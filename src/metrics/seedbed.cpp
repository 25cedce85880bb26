// SPEC M2's seedbed metrics (seedbed.h).
#include "metrics/seedbed.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_set>

#include "metrics/surface_layer.h"

namespace tilth::metrics {

double straw_on_surface(const Particles& p, std::span<const std::int64_t> piece,
                        std::span<const std::uint8_t> is_straw, const Rect& s, double pixel) {
  const std::vector<long> owner = top_view_owners(s.x0, s.x1, s.y0, s.y1, pixel, p.x, p.y, p.z,
                                                  p.radius, [](std::size_t) { return true; });
  std::unordered_set<std::int64_t> seen;
  for (long o : owner)
    if (o >= 0 && is_straw[static_cast<std::size_t>(o)])
      seen.insert(piece[static_cast<std::size_t>(o)]);
  // The pieces are cut at the sample's edges: their spheres inside it count.
  double mass = 0.0;
  for (std::size_t i = 0; i < p.x.size(); ++i)
    if (is_straw[i] && s.contains(p.x[i], p.y[i]) && seen.count(piece[i])) mass += p.mass[i];
  return mass;
}

double burying_rate(double before, double after) {
  return before > 0.0 ? (before - after) / before : std::numeric_limits<double>::quiet_NaN();
}

double surface_flatness(const std::vector<std::vector<double>>& lines) {
  if (lines.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (const auto& h : lines) {
    if (h.size() < 2) return std::numeric_limits<double>::quiet_NaN();
    const double mean = std::accumulate(h.begin(), h.end(), 0.0) / static_cast<double>(h.size());
    double ss = 0.0;
    for (double v : h) ss += (v - mean) * (v - mean);
    sum += std::sqrt(ss / static_cast<double>(h.size() - 1));
  }
  return sum / static_cast<double>(lines.size());
}

double surface_height_at(const Particles& p, double x, double y, double foot) {
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    const double dx = x - p.x[i], dy = y - p.y[i], r = p.radius[i];
    // The foot's rim touches a sphere whose centre is off the foot by e at sqrt(r^2 - e^2)
    // above the centre; a centre under the foot is touched at its top.
    const double e = std::max(0.0, std::sqrt(dx * dx + dy * dy) - foot);
    const double d2 = r * r - e * e;
    if (d2 >= 0.0) top = std::max(top, p.z[i] + std::sqrt(d2));
  }
  return std::isfinite(top) ? top : std::numeric_limits<double>::quiet_NaN();
}

StrawLayers straw_by_layer(const Particles& p, std::span<const std::uint8_t> is_straw,
                           const Rect& block, double top, const std::vector<double>& bottoms) {
  StrawLayers out;
  out.mass.assign(bottoms.size(), 0.0);
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    if (!is_straw[i] || !block.contains(p.x[i], p.y[i])) continue;
    const double depth = top - p.z[i];
    const auto layer = static_cast<std::size_t>(
        std::upper_bound(bottoms.begin(), bottoms.end(), depth) - bottoms.begin());
    if (layer < bottoms.size())
      out.mass[layer] += p.mass[i];
    else
      out.below += p.mass[i];
  }
  return out;
}

FertiliserDepth fertiliser_depth(const Particles& p, const Particles& f, double row_y,
                                 const std::vector<double>& points_x, double half_window,
                                 double half_band, double foot) {
  std::vector<double> depth;
  for (double x : points_x) {
    const double surface = surface_height_at(p, x, row_y, foot);
    double d = 0.0;
    int k = 0;
    for (std::size_t i = 0; i < f.x.size(); ++i)
      if (std::abs(f.x[i] - x) <= half_window && std::abs(f.y[i] - row_y) <= half_band)
        d += surface - f.z[i], ++k;
    depth.push_back(k > 0 ? d / k : std::numeric_limits<double>::quiet_NaN());
  }
  return fertiliser_depth_of(std::move(depth));
}

FertiliserDepth fertiliser_depth_of(std::vector<double> depth) {
  FertiliserDepth out;
  double sum = 0.0;
  int n = 0;
  out.shallowest = std::numeric_limits<double>::infinity();
  out.deepest = -std::numeric_limits<double>::infinity();
  for (double d : depth) {
    if (!std::isfinite(d)) continue;
    sum += d, ++n;
    out.shallowest = std::min(out.shallowest, d);
    out.deepest = std::max(out.deepest, d);
  }
  if (n == 0) out.shallowest = out.deepest = std::numeric_limits<double>::quiet_NaN();
  out.mean = n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
  out.depth = std::move(depth);
  return out;
}

TillageDepth tillage_depth(const Particles& start, const Particles& now,
                           const std::vector<std::pair<double, double>>& points, double half_width,
                           double moved, double foot) {
  std::vector<double> depth;
  for (const auto& [px, py] : points) {
    const double surface = surface_height_at(start, px, py, foot);
    double lowest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < start.x.size(); ++i) {
      if (std::abs(start.x[i] - px) > half_width || std::abs(start.y[i] - py) > half_width)
        continue;
      const double dx = now.x[i] - start.x[i], dy = now.y[i] - start.y[i],
                   dz = now.z[i] - start.z[i];
      if (dx * dx + dy * dy + dz * dz > moved * moved) lowest = std::min(lowest, start.z[i]);
    }
    depth.push_back(std::isfinite(lowest) ? std::max(0.0, surface - lowest) : 0.0);
  }
  return tillage_depth_of(std::move(depth));
}

TillageDepth tillage_depth_of(std::vector<double> depth) {
  TillageDepth out;
  out.depth = std::move(depth);
  const double n = static_cast<double>(out.depth.size());
  double sum = 0.0;
  for (double d : out.depth) sum += d;
  out.mean = n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
  double ss = 0.0;
  for (double d : out.depth) ss += (d - out.mean) * (d - out.mean);
  const double s = n > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
  out.stability =
      out.mean > 0.0 ? (1.0 - s / out.mean) * 100.0 : std::numeric_limits<double>::quiet_NaN();
  return out;
}

ClodSizes clods(const Particles& p, std::span<const std::uint32_t> in_sample,
                std::span<const std::pair<std::uint32_t, std::uint32_t>> bonds, double sieve,
                double period_y) {
  // Sample-local numbering; bonds with an end outside the sample are cut.
  constexpr std::uint32_t kOut = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> local(p.x.size(), kOut);
  for (std::uint32_t k = 0; k < in_sample.size(); ++k) local[in_sample[k]] = k;
  const std::size_t n = in_sample.size();
  std::vector<std::vector<std::uint32_t>> adj(n);
  for (const auto& [a, b] : bonds) {
    if (local[a] == kOut || local[b] == kOut) continue;
    adj[local[a]].push_back(local[b]);
    adj[local[b]].push_back(local[a]);
  }
  auto dy_image = [period_y](double d) {
    return period_y > 0.0 ? d - period_y * std::nearbyint(d / period_y) : d;
  };
  ClodSizes out;
  std::vector<std::uint8_t> done(n, 0);
  std::vector<double> uy(n);  // y unwrapped along the clod's bonds (periodic beds)
  std::vector<std::uint32_t> queue;
  double fine = 0.0;
  for (std::uint32_t root = 0; root < n; ++root) {
    if (done[root]) continue;
    // Breadth-first over the clod: its box and mass, y carried across the seam bond by bond.
    queue.assign(1, root);
    done[root] = 1;
    uy[root] = p.y[in_sample[root]];
    double lo[3] = {std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
    double hi[3] = {-lo[0], -lo[1], -lo[2]};
    double m = 0.0;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const std::uint32_t k = queue[q], i = in_sample[k];
      const double r = p.radius[i], c[3] = {p.x[i], uy[k], p.z[i]};
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], c[a] - r);
        hi[a] = std::max(hi[a], c[a] + r);
      }
      m += p.mass[i];
      for (std::uint32_t j : adj[k]) {
        if (done[j]) continue;
        done[j] = 1;
        uy[j] = uy[k] + dy_image(p.y[in_sample[j]] - p.y[i]);
        queue.push_back(j);
      }
    }
    const double size = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    out.size.push_back(size);
    out.clod_mass.push_back(m);
    out.mass += m;
    if (size < sieve) fine += m;
  }
  out.fine_share = out.mass > 0.0 ? fine / out.mass : std::numeric_limits<double>::quiet_NaN();
  return out;
}

}  // namespace tilth::metrics
