// Cell-grid neighbour lists with spatial sorting (see neighbour.h).
#include "dem/neighbour.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <omp.h>

namespace tilth::dem {

namespace {

template <class T>
void permute(std::vector<T>& a, const std::vector<std::uint32_t>& order, std::vector<T>& tmp,
             std::size_t n) {
  tmp.resize(n);
  for (std::size_t k = 0; k < n; ++k) tmp[k] = a[order[k]];
  std::copy(tmp.begin(), tmp.begin() + static_cast<std::ptrdiff_t>(n), a.begin());
}

// Saves open contacts (non-zero history) as (id_a, id_b, s); wall contacts get
// b = kWallBit | plane.
constexpr std::uint32_t kWallBit = 0x80000000u;

void save_history(State& s) {
  NeighbourList& nl = s.nl;
  nl.saved_a.clear();
  nl.saved_b.clear();
  nl.saved_s.clear();
  if (!nl.valid) return;
  auto open = [](double a, double b, double c) { return a != 0.0 || b != 0.0 || c != 0.0; };
  // Count first so the buffers are sized exactly (they are a large part of the memory).
  std::size_t count = 0;
  for (std::size_t k = 0; k < nl.pairs; ++k) count += open(nl.sx[k], nl.sy[k], nl.sz[k]);
  for (std::size_t k = 0; k < nl.wall_p.size(); ++k) count += open(nl.wsx[k], nl.wsy[k], nl.wsz[k]);
  if (nl.saved_a.capacity() < count) {
    const std::size_t c = count + count / 8;
    nl.saved_a.reserve(c);
    nl.saved_b.reserve(c);
    nl.saved_s.reserve(3 * c);
  }
  for (std::size_t i = 0; i < s.n; ++i) {
    for (std::uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) {
      if (open(nl.sx[k], nl.sy[k], nl.sz[k])) {
        nl.saved_a.push_back(s.id[i]);
        nl.saved_b.push_back(s.id[nl.nbr[k]]);
        nl.saved_s.insert(nl.saved_s.end(),
                          {static_cast<float>(nl.sx[k]), static_cast<float>(nl.sy[k]),
                           static_cast<float>(nl.sz[k])});
      }
    }
  }
  for (std::size_t k = 0; k < nl.wall_p.size(); ++k) {
    if (open(nl.wsx[k], nl.wsy[k], nl.wsz[k])) {
      nl.saved_a.push_back(s.id[nl.wall_p[k]]);
      nl.saved_b.push_back(kWallBit | nl.wall_w[k]);
      nl.saved_s.insert(nl.saved_s.end(),
                        {static_cast<float>(nl.wsx[k]), static_cast<float>(nl.wsy[k]),
                         static_cast<float>(nl.wsz[k])});
    }
  }
}

void restore_history(State& s) {
  NeighbourList& nl = s.nl;
  for (std::size_t c = 0; c < nl.saved_a.size(); ++c) {
    const std::uint32_t ia = nl.index_of_id[nl.saved_a[c]];
    if (ia == kNone) continue;
    const double h[3] = {nl.saved_s[3 * c], nl.saved_s[3 * c + 1], nl.saved_s[3 * c + 2]};
    if (nl.saved_b[c] & kWallBit) {
      const auto w = static_cast<std::uint16_t>(nl.saved_b[c] & ~kWallBit);
      auto it = std::lower_bound(nl.wall_p.begin(), nl.wall_p.end(), ia);
      for (; it != nl.wall_p.end() && *it == ia; ++it) {
        const auto k = static_cast<std::size_t>(it - nl.wall_p.begin());
        if (nl.wall_w[k] == w) {
          nl.wsx[k] = h[0];
          nl.wsy[k] = h[1];
          nl.wsz[k] = h[2];
          break;
        }
      }
      continue;
    }
    std::uint32_t i = ia;
    std::uint32_t j = nl.index_of_id[nl.saved_b[c]];
    if (j == kNone) continue;
    // The history is defined for the pair (first, second); swapping flips its sign.
    double sign = 1.0;
    if (j < i) {
      std::swap(i, j);
      sign = -1.0;
    }
    for (std::uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) {
      if (nl.nbr[k] == j) {
        nl.sx[k] = sign * h[0];
        nl.sy[k] = sign * h[1];
        nl.sz[k] = sign * h[2];
        break;
      }
    }
  }
}

// Drops particles outside the domain (counted as removed), keeping the order of the rest.
void remove_outside(const Model& model, State& s) {
  const Box& d = model.domain();
  const std::size_t before = s.n;
  s.removed_mass +=
      s.remove_where([&](std::size_t i) { return !d.contains(s.x[i], s.y[i], s.z[i]); });
  s.removed += before - s.n;
}

}  // namespace

bool neighbours_stale(const State& s) {
  const NeighbourList& nl = s.nl;
  if (!nl.valid) return true;
  double max2 = 0.0;
#pragma omp parallel for reduction(max : max2) schedule(static) if (s.n >= 4096)
  for (std::size_t i = 0; i < s.n; ++i) {
    const double dx = s.x[i] - static_cast<double>(nl.x0[i]);
    const double dy = s.y[i] - static_cast<double>(nl.y0[i]);
    const double dz = s.z[i] - static_cast<double>(nl.z0[i]);
    max2 = std::max(max2, dx * dx + dy * dy + dz * dz);
  }
  return displacement_exceeds_skin(nl, max2);
}

bool displacement_exceeds_skin(const NeighbourList& nl, double max_disp2) {
  if (!nl.valid) return true;
  // float reference positions: allow for their rounding (relative 6e-8 of ~10 m).
  const double half = 0.5 * nl.skin;
  return std::sqrt(max_disp2) + 1e-6 > half;
}

void rebuild_neighbours(const Model& model, State& s) {
  NeighbourList& nl = s.nl;
  save_history(s);
  remove_outside(model, s);
  const std::size_t n = s.n;

  double rmin = std::numeric_limits<double>::max();
  double rmax = 0.0;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = -lo;
  for (std::size_t i = 0; i < n; ++i) {
    rmin = std::min(rmin, s.radius[i]);
    rmax = std::max(rmax, s.radius[i]);
    lo = lo.cwiseMin(Vec3(s.x[i], s.y[i], s.z[i]));
    hi = hi.cwiseMax(Vec3(s.x[i], s.y[i], s.z[i]));
  }
  if (n == 0) {
    lo = hi = Vec3::Zero();
    rmin = rmax = 1.0;
  }
  if (!(nl.skin > 0.0)) nl.skin = model.spec().skin > 0.0 ? model.spec().skin : 0.25 * rmin;
  const double skin = nl.skin;
  double cell = 2.0 * rmax + skin;
  // Keep the grid at most a few cells per particle (a stray particle far away would
  // otherwise make a huge, empty grid).
  std::size_t gx = 0, gy = 0, gz = 0;
  const std::size_t cell_limit = std::max<std::size_t>(8 * n, 1u << 16);
  for (;;) {
    gx = static_cast<std::size_t>((hi.x() - lo.x()) / cell) + 1;
    gy = static_cast<std::size_t>((hi.y() - lo.y()) / cell) + 1;
    gz = static_cast<std::size_t>((hi.z() - lo.z()) / cell) + 1;
    if (gx * gy * gz <= cell_limit) break;
    cell *= 1.25;
  }
  nl.cell = cell;
  nl.grid_lo = lo;
  nl.gx = gx;
  nl.gy = gy;
  nl.gz = gz;
  nl.r_max = rmax;
  const std::size_t ncell = gx * gy * gz;
  const double inv = 1.0 / cell;

  // Counting sort by cell (stable), cell id = (ix * gy + iy) * gz + iz.
  nl.cell_of.resize(n);
  nl.cell_start.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    auto ix = std::min(static_cast<std::size_t>((s.x[i] - lo.x()) * inv), gx - 1);
    auto iy = std::min(static_cast<std::size_t>((s.y[i] - lo.y()) * inv), gy - 1);
    auto iz = std::min(static_cast<std::size_t>((s.z[i] - lo.z()) * inv), gz - 1);
    const auto c = static_cast<std::uint32_t>((ix * gy + iy) * gz + iz);
    nl.cell_of[i] = c;
    ++nl.cell_start[c + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) nl.cell_start[c + 1] += nl.cell_start[c];
  nl.order.resize(n);
  {
    // cursor per cell: reuse row_start as scratch.
    nl.row_start.assign(nl.cell_start.begin(), nl.cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      nl.order[nl.row_start[nl.cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }
  for (auto* v :
       {&s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz, &s.wx, &s.wy, &s.wz, &s.radius, &s.mass, &s.inertia})
    permute(*v, nl.order, nl.scratch, n);
  permute(s.id, nl.order, nl.cell_of, n);
  {
    for (std::size_t k = 0; k < n; ++k) nl.cell_of[k] = s.material[nl.order[k]];
    for (std::size_t k = 0; k < n; ++k) s.material[k] = static_cast<std::uint16_t>(nl.cell_of[k]);
  }
  nl.index_of_id.assign(s.next_id, kNone);
  for (std::size_t i = 0; i < n; ++i) nl.index_of_id[s.id[i]] = static_cast<std::uint32_t>(i);

  // Forward cell offsets: the 13 of the 26 neighbours with a larger linear index.
  int fwd[13][3];
  int nf = 0;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz)
        if ((dx * 3 + dy) * 3 + dz > 0) {
          fwd[nf][0] = dx;
          fwd[nf][1] = dy;
          fwd[nf][2] = dz;
          ++nf;
        }

  nl.row_start.resize(n + 1);
  {
    // Why per-thread buffers: threads take contiguous ranges of x-slabs, each writes its
    // rows into its own buffer, and the buffers are then concatenated in slab order, so the
    // list is the same whatever the thread count.
    // Raw pointers and a hand-grown output: through State& and push_back the compiler
    // reloads every array address after each store.
    const double* __restrict px = s.x.data();
    const double* __restrict py = s.y.data();
    const double* __restrict pz = s.z.data();
    const double* __restrict pr = s.radius.data();
    const std::uint32_t* __restrict cs = nl.cell_start.data();
    std::uint32_t* __restrict rs = nl.row_start.data();
    const int nt =
        n >= 4096 ? std::max(1, std::min(omp_get_max_threads(), static_cast<int>(gx))) : 1;
    std::vector<std::vector<std::uint32_t>> part(static_cast<std::size_t>(nt));
#pragma omp parallel num_threads(nt) if (nt > 1)
    {
      const auto t = static_cast<std::size_t>(omp_get_thread_num());
      const std::size_t ix0 = gx * t / static_cast<std::size_t>(nt);
      const std::size_t ix1 = gx * (t + 1) / static_cast<std::size_t>(nt);
      std::vector<std::uint32_t>& buf = part[t];
      // Expected size: the previous list's share of this range, plus a margin.
      const std::size_t guess =
          nl.pairs * (cs[ix1 * gy * gz] - cs[ix0 * gy * gz]) / std::max<std::size_t>(n, 1);
      buf.resize(guess + guess / 8 + 64);
      std::uint32_t* out = buf.data();
      std::size_t cap = buf.size();
      std::size_t cnt = 0;
      std::size_t cj[13];
      for (std::size_t ix = ix0; ix < ix1; ++ix)
        for (std::size_t iy = 0; iy < gy; ++iy)
          for (std::size_t iz = 0; iz < gz; ++iz) {
            const std::size_t c = (ix * gy + iy) * gz + iz;
            if (cs[c] == cs[c + 1]) continue;
            // Forward neighbour cells inside the grid, and how many particles they hold.
            int nc = 0;
            std::size_t bound = cs[c + 1] - cs[c];
            for (int f = 0; f < nf; ++f) {
              const auto jx = static_cast<std::ptrdiff_t>(ix) + fwd[f][0];
              const auto jy = static_cast<std::ptrdiff_t>(iy) + fwd[f][1];
              const auto jz = static_cast<std::ptrdiff_t>(iz) + fwd[f][2];
              if (jx < 0 || jy < 0 || jz < 0 || jx >= static_cast<std::ptrdiff_t>(gx) ||
                  jy >= static_cast<std::ptrdiff_t>(gy) || jz >= static_cast<std::ptrdiff_t>(gz))
                continue;
              const auto k = static_cast<std::size_t>((jx * static_cast<std::ptrdiff_t>(gy) + jy) *
                                                          static_cast<std::ptrdiff_t>(gz) +
                                                      jz);
              if (cs[k] == cs[k + 1]) continue;
              cj[nc++] = k;
              bound += cs[k + 1] - cs[k];
            }
            for (std::uint32_t i = cs[c]; i < cs[c + 1]; ++i) {
              if (cnt + bound > cap) {
                buf.resize(std::max(cnt + bound, cap + cap / 4));
                out = buf.data();
                cap = buf.size();
              }
              rs[i] = static_cast<std::uint32_t>(cnt);
              const double xi = px[i], yi = py[i], zi = pz[i], ri = pr[i] + skin;
              for (std::uint32_t j = i + 1; j < cs[c + 1]; ++j) {
                const double dx = px[j] - xi, dy = py[j] - yi, dz = pz[j] - zi;
                const double cut = ri + pr[j];
                if (dx * dx + dy * dy + dz * dz < cut * cut) out[cnt++] = j;
              }
              for (int f = 0; f < nc; ++f)
                for (std::uint32_t j = cs[cj[f]]; j < cs[cj[f] + 1]; ++j) {
                  const double dx = px[j] - xi, dy = py[j] - yi, dz = pz[j] - zi;
                  const double cut = ri + pr[j];
                  if (dx * dx + dy * dy + dz * dz < cut * cut) out[cnt++] = j;
                }
            }
          }
      buf.resize(cnt);
    }
    std::size_t total = 0;
    for (const auto& buf : part) total += buf.size();
    // Grow by a quarter (not doubling): the list is most of the memory.
    if (nl.nbr.size() < total) nl.nbr.resize(std::max(total, nl.nbr.size() + nl.nbr.size() / 4));
    std::size_t off = 0;
    for (std::size_t t = 0; t < part.size(); ++t) {
      const std::size_t ix0 = gx * t / part.size(), ix1 = gx * (t + 1) / part.size();
      for (std::uint32_t i = cs[ix0 * gy * gz]; i < cs[ix1 * gy * gz]; ++i)
        rs[i] += static_cast<std::uint32_t>(off);
      std::copy(part[t].begin(), part[t].end(), nl.nbr.begin() + static_cast<std::ptrdiff_t>(off));
      off += part[t].size();
    }
    nl.pairs = total;
  }
  nl.row_start[n] = static_cast<std::uint32_t>(nl.pairs);
  const std::size_t m = nl.pairs;
  for (auto* v : {&nl.sx, &nl.sy, &nl.sz}) {
    if (v->capacity() < m) v->reserve(m + m / 8);  // grow by an eighth, not doubling
    v->assign(m, 0.0);
  }

  // Slabs: one x-layer of cells each; pairs of slab s reach only slabs s and s + 1.
  nl.slab_start.resize(gx + 1);
  for (std::size_t ix = 0; ix <= gx; ++ix) nl.slab_start[ix] = nl.cell_start[ix * gy * gz];

  // Plane-wall candidates.
  nl.wall_p.clear();
  nl.wall_w.clear();
  const auto& planes = model.planes();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t w = 0; w < planes.size(); ++w) {
      const PlaneWall& p = planes[w];
      const double dist = (s.x[i] - p.point.x()) * p.normal.x() +
                          (s.y[i] - p.point.y()) * p.normal.y() +
                          (s.z[i] - p.point.z()) * p.normal.z();
      if (dist < s.radius[i] + skin) {
        nl.wall_p.push_back(static_cast<std::uint32_t>(i));
        nl.wall_w.push_back(static_cast<std::uint16_t>(w));
      }
    }
  nl.wsx.assign(nl.wall_p.size(), 0.0);
  nl.wsy.assign(nl.wall_p.size(), 0.0);
  nl.wsz.assign(nl.wall_p.size(), 0.0);

  restore_history(s);

  nl.x0.resize(n);
  nl.y0.resize(n);
  nl.z0.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    nl.x0[i] = static_cast<float>(s.x[i]);
    nl.y0[i] = static_cast<float>(s.y[i]);
    nl.z0[i] = static_cast<float>(s.z[i]);
  }
  // Forces are per index: they no longer match the permuted particles.
  for (auto* v : {&s.fx, &s.fy, &s.fz, &s.tx, &s.ty, &s.tz}) v->assign(n, 0.0);
  s.forces_valid = false;
  nl.valid = true;
  ++nl.builds;
}

}  // namespace tilth::dem
