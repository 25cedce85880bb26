// Random strewing of clumps on a bed (strew.h).
#include "dem/bed/strew.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"
#include "dem/clumps/clump_motion.h"
#include "dem/random.h"

namespace tilth::dem {

namespace {

// Spheres already in place, hashed by cell of edge `cell` (>= the largest diameter).
class SphereGrid {
 public:
  explicit SphereGrid(double cell) : cell_(cell) {}
  void add(const Vec3& c, double r) {
    cells_[key(c)].push_back(spheres_.size());
    spheres_.push_back({c, r});
  }
  bool overlaps(const Vec3& c, double r) const {
    const auto ix = cell_index(c.x()), iy = cell_index(c.y()), iz = cell_index(c.z());
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(pack(ix + dx, iy + dy, iz + dz));
          if (it == cells_.end()) continue;
          for (std::size_t k : it->second) {
            const Sphere& s = spheres_[k];
            if ((s.c - c).squaredNorm() < (s.r + r) * (s.r + r)) return true;
          }
        }
    return false;
  }

 private:
  struct Sphere {
    Vec3 c;
    double r;
  };
  long cell_index(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  static long long pack(long x, long y, long z) {
    // 21 bits per axis: cells of >= 2 mm reach +/- 2 km.
    return ((static_cast<long long>(x) & 0x1FFFFF) << 42) |
           ((static_cast<long long>(y) & 0x1FFFFF) << 21) | (static_cast<long long>(z) & 0x1FFFFF);
  }
  long long key(const Vec3& c) const {
    return pack(cell_index(c.x()), cell_index(c.y()), cell_index(c.z()));
  }
  double cell_;
  std::vector<Sphere> spheres_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

}  // namespace

StrewResult strew_clumps(const Model& model, State& s, const StrewFill& fill, double surface) {
  const ClumpTemplate& t = model.templates().at(static_cast<std::size_t>(fill.templ));
  StrewResult res;
  const Vec3 lo = fill.region.lo, hi = fill.region.hi;
  res.area = (hi.x() - lo.x()) * (hi.y() - lo.y());
  const auto count = static_cast<std::size_t>(std::llround(fill.mass_per_area * res.area / t.mass));
  // Every centre keeps the whole clump (its bounding sphere) inside the region; across a
  // periodic bed whose period the region spans, clumps may lie over the seam instead, and
  // overlaps are checked with the images (periodic.h).
  const double e = t.extent;
  const Periodic& per = model.periodic();
  const bool wrap_y =
      per.on && std::abs(lo.y() - per.lo) < 1e-9 && std::abs(hi.y() - (per.lo + per.len)) < 1e-9;
  const double ey = wrap_y ? 0.0 : e;
  if (hi.x() - lo.x() <= 2.0 * e || (!wrap_y && hi.y() - lo.y() <= 2.0 * e))
    throw InputError({}, fmt::format("strew: the region ({:.4g} x {:.4g} m) is narrower than "
                                     "one '{}' clump ({:.4g} m)",
                                     hi.x() - lo.x(), hi.y() - lo.y(), t.name, 2.0 * e));
  double r_max = 0.0, r_min = 1e300;
  for (std::size_t i = 0; i < s.n; ++i) r_max = std::max(r_max, s.radius[i]);
  for (double r : t.radius) {
    r_max = std::max(r_max, r);
    r_min = std::min(r_min, r);
  }
  SphereGrid grid(2.0 * r_max);
  for (std::size_t i = 0; i < s.n; ++i)
    if (s.z[i] + s.radius[i] > surface - 2.0 * r_max)
      grid.add(Vec3(s.x[i], s.y[i], s.z[i]), s.radius[i]);
  SplitMix rng{fill.seed};
  const double step = 0.25 * r_min;
  // Not beyond 20 clump sizes, nor out of the domain (a clump there would be removed).
  const double ceiling = std::min(surface + 40.0 * e, model.domain().hi.z() - e);
  std::vector<Vec3> at(t.offset.size());
  for (std::size_t k = 0; k < count; ++k) {
    const double x = lo.x() + e + rng.unit() * (hi.x() - lo.x() - 2.0 * e);
    const double y = lo.y() + ey + rng.unit() * (hi.y() - lo.y() - 2.0 * ey);
    // Lying: body x (the long axis of a line template) horizontal at a random heading,
    // with a random roll about it. Upright: body x turned onto world z (-90 deg about y),
    // at a random heading. (Draws in sequence: the same stream on every compiler.)
    Quat q;
    if (fill.orientation == StrewFill::Orientation::kRandom) {
      q = uniform_rotation(rng);
    } else {
      const double heading = 2.0 * std::numbers::pi * rng.unit();
      const double roll = 2.0 * std::numbers::pi * rng.unit();
      q = fill.orientation == StrewFill::Orientation::kLying
              ? Quat(Eigen::AngleAxisd(heading, Vec3::UnitZ()) *
                     Eigen::AngleAxisd(roll, Vec3::UnitX()))
              : Quat(Eigen::AngleAxisd(heading, Vec3::UnitZ()) *
                     Eigen::AngleAxisd(-0.5 * std::numbers::pi, Vec3::UnitY()));
    }
    // Lowest centre height that puts the lowest member's bottom on the surface; stubble
    // starts a sphere radius lower, so it ends up in a dip, touching the soil it is to be
    // bonded to (the surface is the 99th percentile of the tops: most lie below it).
    const double base =
        surface - (fill.orientation == StrewFill::Orientation::kUpright ? r_max : 0.0);
    double z = base;
    for (std::size_t m = 0; m < t.offset.size(); ++m)
      z = std::max(z, base - (q * t.offset[m]).z() + t.radius[m]);
    for (;; z += step) {
      if (z > ceiling)
        throw InputError({}, fmt::format("strew: no room for {} '{}' clumps on {:.4g} m^2 "
                                         "(placed {} within {:.3g} m above the surface)",
                                         count, t.name, res.area, k, ceiling - surface));
      bool free = true;
      for (std::size_t m = 0; m < t.offset.size() && free; ++m) {
        at[m] = Vec3(x, y, z) + q * t.offset[m];
        free = !grid.overlaps(at[m], t.radius[m]);
        // Stored spheres lie within a clump's extent of the period: two periods either way
        // reach every image that can touch.
        for (int w = -2; w <= 2 && free && wrap_y; ++w)
          if (w != 0) free = !grid.overlaps(at[m] + Vec3(0.0, w * per.len, 0.0), t.radius[m]);
      }
      if (free) break;
    }
    add_clump(model, s, fill.templ, Vec3(x, y, z), q);
    for (std::size_t m = 0; m < t.offset.size(); ++m) grid.add(at[m], t.radius[m]);
    res.mass += t.mass;
  }
  res.clumps = count;
  return res;
}

}  // namespace tilth::dem
