// Forming bonds: every close pair of selected particles, found with a sorted cell grid
// (O(n log n), no n^2 loop), in a deterministic order (by particle ids).
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "dem/bonds/bonds.h"

namespace tilth::dem {

namespace {

bool same(const BondParams& a, const BondParams& b) {
  return a.normal_stiffness == b.normal_stiffness && a.shear_stiffness == b.shear_stiffness &&
         a.normal_strength == b.normal_strength && a.shear_strength == b.shear_strength &&
         a.radius == b.radius && a.damping == b.damping && a.torsion_factor == b.torsion_factor;
}

std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) {
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

}  // namespace

std::size_t form_bonds(const State& s, Bonds& bonds, const BondParams& p,
                       const std::function<bool(std::size_t)>& select, double max_gap,
                       const std::function<bool(std::size_t, std::size_t)>& accept) {
  return form_bonds(s, bonds, p, select, BondReach::gap(max_gap), accept);
}

std::size_t form_bonds(const State& s, Bonds& bonds, const BondParams& p,
                       const std::function<bool(std::size_t)>& select, const BondReach& reach,
                       const std::function<bool(std::size_t, std::size_t)>& accept) {
  // Programming error rather than bad input: scenes validate these with line:column.
  if (!(p.normal_stiffness > 0 && p.shear_stiffness > 0 && p.radius > 0 && p.normal_strength > 0 &&
        p.shear_strength > 0 && p.damping >= 0))
    throw std::invalid_argument("dem: bond stiffnesses, radius and strengths must be > 0");
  if (!(reach.max_gap >= 0 && reach.max_distance > 0) ||
      (std::isinf(reach.max_gap) && std::isinf(reach.max_distance)))
    throw std::invalid_argument("dem: a bond reach needs a finite max_gap or max_distance");
  std::vector<std::uint32_t> sel;
  double r_max = 0.0;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = -lo;
  for (std::size_t i = 0; i < s.n; ++i) {
    if (!select(i)) continue;
    sel.push_back(static_cast<std::uint32_t>(i));
    r_max = std::max(r_max, s.radius[i]);
    lo = lo.cwiseMin(Vec3(s.x[i], s.y[i], s.z[i]));
    hi = hi.cwiseMax(Vec3(s.x[i], s.y[i], s.z[i]));
  }
  if (sel.size() < 2) return 0;
  // Any pair closer than the cut-off lies in the same or an adjacent cell.
  const double cell =
      std::max(std::min(2.0 * r_max + reach.max_gap, reach.max_distance), 1e-3 * r_max);
  // A periodic bed (periodic.h): the y cells span the period in whole cells of at least
  // `cell`, and the search wraps round it.
  const Periodic& per = s.nl.periodic;
  const double cell_y = per.on ? per.len / std::max(1.0, std::floor(per.len / cell)) : cell;
  if (per.on) lo.y() = per.lo;
  const Vec3 span = (hi - lo) / cell;
  const std::uint64_t gy = per.on ? static_cast<std::uint64_t>(std::llround(per.len / cell_y))
                                  : static_cast<std::uint64_t>(span.y()) + 1;
  const std::uint64_t gz = static_cast<std::uint64_t>(span.z()) + 1;
  auto coord = [&](std::uint32_t i, int axis) {
    if (axis == 1 && per.on)
      return std::min(static_cast<std::int64_t>((per.wrap(s.y[i]) - lo.y()) / cell_y),
                      static_cast<std::int64_t>(gy) - 1);
    const double c[3] = {s.x[i], s.y[i], s.z[i]};
    return static_cast<std::int64_t>((c[axis] - lo[axis]) / cell);
  };
  auto key = [&](std::int64_t ix, std::int64_t iy, std::int64_t iz) {
    return (static_cast<std::uint64_t>(ix) * gy + static_cast<std::uint64_t>(iy)) * gz +
           static_cast<std::uint64_t>(iz);
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> cells;
  cells.reserve(sel.size());
  for (std::uint32_t i : sel) cells.emplace_back(key(coord(i, 0), coord(i, 1), coord(i, 2)), i);
  std::sort(cells.begin(), cells.end());

  std::vector<std::uint64_t> existing;
  existing.reserve(bonds.size());
  for (std::size_t b = 0; b < bonds.size(); ++b)
    existing.push_back(pair_key(bonds.id_a[b], bonds.id_b[b]));
  std::sort(existing.begin(), existing.end());

  const auto gx = static_cast<std::int64_t>(span.x()) + 1;
  std::vector<std::pair<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>>> found;
  for (std::uint32_t i : sel) {
    const std::int64_t cx = coord(i, 0), cy = coord(i, 1), cz = coord(i, 2);
    for (std::int64_t ax = cx - 1; ax <= cx + 1; ++ax)
      for (std::int64_t ay = cy - 1; ay <= cy + 1; ++ay)
        for (std::int64_t az = cz - 1; az <= cz + 1; ++az) {
          const auto ny = static_cast<std::int64_t>(gy);
          const std::int64_t wy = per.on ? (ay + ny) % ny : ay;
          if (ax < 0 || wy < 0 || az < 0 || ax >= gx || wy >= ny ||
              az >= static_cast<std::int64_t>(gz))
            continue;
          const std::uint64_t k = key(ax, wy, az);
          auto it = std::lower_bound(cells.begin(), cells.end(), std::make_pair(k, 0u));
          for (; it != cells.end() && it->first == k; ++it) {
            const std::uint32_t j = it->second;
            // Each unordered pair once: from the particle with the smaller id.
            if (s.id[j] <= s.id[i]) continue;
            const double dx = s.x[j] - s.x[i], dy = per.dy(s.y[j] - s.y[i]);
            const double dz = s.z[j] - s.z[i];
            const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
            if (!(dist - s.radius[i] - s.radius[j] < reach.max_gap && dist < reach.max_distance))
              continue;
            if (s.is_member(i) && s.is_member(j) && s.body[i] == s.body[j]) continue;
            if (accept && !accept(i, j)) continue;
            const std::uint64_t pk = pair_key(s.id[i], s.id[j]);
            if (std::binary_search(existing.begin(), existing.end(), pk)) continue;
            found.push_back({pk, {i, j}});
          }
        }
  }
  if (found.empty()) return 0;
  std::sort(found.begin(), found.end());
  // Under three y cells a wrapped column is met twice: each pair once.
  found.erase(std::unique(found.begin(), found.end()), found.end());

  std::size_t kind = 0;
  while (kind < bonds.params.size() && !same(bonds.params[kind], p)) ++kind;
  if (kind == bonds.params.size()) {
    if (kind > std::numeric_limits<std::uint16_t>::max())
      throw std::length_error("dem: more than 65536 kinds of bond");
    bonds.params.push_back(p);
    bonds.constants.emplace_back(p);
  }
  for (const auto& [pk, ij] : found) {
    const auto [i, j] = ij;
    bonds.id_a.push_back(s.id[i]);
    bonds.id_b.push_back(s.id[j]);
    bonds.kind.push_back(static_cast<std::uint16_t>(kind));
    BondHistory h;
    const double d[3] = {s.x[j] - s.x[i], per.dy(s.y[j] - s.y[i]), s.z[j] - s.z[i]};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int c = 0; c < 3; ++c) h.n[c] = d[c] / len;
    bonds.history.push_back(h);
  }
  const std::size_t nb = bonds.size();
  bonds.ia.resize(nb);
  bonds.ib.resize(nb);
  bonds.load.resize(nb);
  bonds.intact.resize(nb, 1);
  // The indices of the new bonds are not known yet: map again at the next pass.
  bonds.indices_valid = false;
  return found.size();
}

}  // namespace tilth::dem
