// Cell-grid neighbour lists with spatial sorting (see neighbour.h).
#include "dem/neighbour/neighbour.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include <fmt/format.h>
#include <omp.h>

#include "core/error.h"
#include "dem/clumps/clump_motion.h"
#include "dem/liquid/liquid.h"

namespace tilth::dem {

namespace {

template <class T>
void permute(std::vector<T>& a, const std::vector<std::uint32_t>& order, std::vector<T>& tmp,
             std::size_t n) {
  tmp.resize(n);
  const T* __restrict src = a.data();
  T* __restrict dst = tmp.data();
  const std::uint32_t* __restrict ord = order.data();
  const auto m = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (m >= 4096)
  for (std::ptrdiff_t k = 0; k < m; ++k) dst[k] = src[ord[k]];
  // Copied back, not swapped: each array keeps its own memory across rebuilds, so that a
  // view of it (the public API's Bed spans, NumPy views in Python) stays that array.
  // Measured: +0.9 % wall time on scenes/tine_draft.yaml (docs/decisions.md).
  T* __restrict back = a.data();
#pragma omp parallel for schedule(static) if (m >= 4096)
  for (std::ptrdiff_t k = 0; k < m; ++k) back[k] = dst[k];
}

// Saves open contacts (non-zero history) as (index_a, index_b, s) by the particle indices
// before the rebuild; wall contacts get b = kWallBit | plane. Why indices, not ids: the
// old -> new index map of a rebuild is nearly monotonic (particles keep their cells), so
// restoring walks memory in order; an id lookup would jump at random.
constexpr std::uint32_t kWallBit = 0x80000000u;

void save_history(State& s) {
  NeighbourList& nl = s.nl;
  nl.saved_a.clear();
  nl.saved_b.clear();
  nl.saved_s.clear();
  if (!nl.valid) return;
  auto open = [](double a, double b, double c) { return a != 0.0 || b != 0.0 || c != 0.0; };
  const std::uint32_t* __restrict row = nl.row_start.data();
  const std::uint32_t* __restrict nbr = nl.nbr.data();
  const double* __restrict sp = nl.spring.data();
  // The particles the list was built for (later ones were appended after it).
  const std::size_t n_list = nl.row_start.size() - 1;
  std::size_t walls = 0;
  for (std::size_t k = 0; k < nl.wall_p.size(); ++k) walls += open(nl.wsx[k], nl.wsy[k], nl.wsz[k]);
  // Threads take contiguous row ranges: count, then write at the prefix offsets (same
  // buffer as a serial pass). Counting first sizes the buffers exactly (they are a large
  // part of the memory).
  const int nt = n_list >= 4096 ? std::max(1, omp_get_max_threads()) : 1;
  std::vector<std::size_t> off(static_cast<std::size_t>(nt) + 1, 0);
#pragma omp parallel num_threads(nt) if (nt > 1)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nth = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t i0 = n_list * t / nth, i1 = n_list * (t + 1) / nth;
    std::size_t c = 0;
    for (std::size_t k = row[i0]; k < row[i1]; ++k)
      c += open(sp[3 * k], sp[3 * k + 1], sp[3 * k + 2]);
    off[t + 1] = c;
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t k = 0; k < nth; ++k) off[k + 1] += off[k];
      const std::size_t count = off[nth] + walls;
      if (nl.saved_a.capacity() < count) {
        const std::size_t cap = count + count / 8;
        nl.saved_a.reserve(cap);
        nl.saved_b.reserve(cap);
        nl.saved_s.reserve(3 * cap);
      }
      nl.saved_a.resize(count);
      nl.saved_b.resize(count);
      nl.saved_s.resize(3 * count);
    }
    std::uint32_t* __restrict sa = nl.saved_a.data();
    std::uint32_t* __restrict sb = nl.saved_b.data();
    float* __restrict ss = nl.saved_s.data();
    std::size_t w = off[t];
    for (std::size_t i = i0; i < i1; ++i)
      for (std::uint32_t k = row[i]; k < row[i + 1]; ++k)
        if (open(sp[3 * k], sp[3 * k + 1], sp[3 * k + 2])) {
          sa[w] = static_cast<std::uint32_t>(i);
          sb[w] = nbr[k];
          ss[3 * w] = static_cast<float>(sp[3 * k]);
          ss[3 * w + 1] = static_cast<float>(sp[3 * k + 1]);
          ss[3 * w + 2] = static_cast<float>(sp[3 * k + 2]);
          ++w;
        }
  }
  std::size_t w = off.back();
  for (std::size_t k = 0; k < nl.wall_p.size(); ++k) {
    if (open(nl.wsx[k], nl.wsy[k], nl.wsz[k])) {
      nl.saved_a[w] = nl.wall_p[k];
      nl.saved_b[w] = kWallBit | nl.wall_w[k];
      nl.saved_s[3 * w] = static_cast<float>(nl.wsx[k]);
      nl.saved_s[3 * w + 1] = static_cast<float>(nl.wsy[k]);
      nl.saved_s[3 * w + 2] = static_cast<float>(nl.wsz[k]);
      ++w;
    }
  }
}

// new_of_old: index before the rebuild -> index after it, or kNone (removed).
void restore_history(State& s, const std::uint32_t* new_of_old, bool periodic) {
  NeighbourList& nl = s.nl;
  // Raw pointers: the stores into the history would otherwise make the compiler reload
  // every vector's data pointer in the loop.
  const std::uint32_t* __restrict a = nl.saved_a.data();
  const std::uint32_t* __restrict b = nl.saved_b.data();
  const float* __restrict hs = nl.saved_s.data();
  const std::uint32_t* __restrict row = nl.row_start.data();
  const std::uint32_t* __restrict nbr = nl.nbr.data();
  double* __restrict sp = nl.spring.data();
  const auto count = static_cast<std::ptrdiff_t>(nl.saved_a.size());
  // Each saved contact names a different list entry: the contacts restore in parallel.
#pragma omp parallel for schedule(static) if (count >= 4096)
  for (std::ptrdiff_t c = 0; c < count; ++c) {
    const std::uint32_t ia = new_of_old[a[c]];
    if (ia == kNone) continue;
    const double h[3] = {hs[3 * c], hs[3 * c + 1], hs[3 * c + 2]};
    if (b[c] & kWallBit) {
      const auto w = static_cast<std::uint16_t>(b[c] & ~kWallBit);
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
    std::uint32_t j = new_of_old[b[c]];
    if (j == kNone) continue;
    // The history is defined for the pair (first, second); swapping flips its sign.
    double sign = 1.0;
    if (j < i) {
      std::swap(i, j);
      sign = -1.0;
    }
    bool found = false;
    for (std::uint32_t k = row[i]; k < row[i + 1]; ++k) {
      if (nbr[k] == j) {
        sp[3 * k] = sign * h[0];
        sp[3 * k + 1] = sign * h[1];
        sp[3 * k + 2] = sign * h[2];
        found = true;
        break;
      }
    }
    // A pair across a periodic seam sits in the row of the particle whose cell scanned it,
    // which may be the larger index (its history then has the other sign).
    if (!found && periodic)
      for (std::uint32_t k = row[j]; k < row[j + 1]; ++k) {
        if (nbr[k] == i) {
          sp[3 * k] = -sign * h[0];
          sp[3 * k + 1] = -sign * h[1];
          sp[3 * k + 2] = -sign * h[2];
          break;
        }
      }
  }
}

// Drops particles outside the domain (counted as removed), spent liquid particles
// (dem/liquid/liquid.h: counted as spent) and the clumps of State::retire (counted by whoever
// retired them), keeping the order of the rest; kept[i] gets the new index of particle i, or
// kNone.
void remove_outside(const Model& model, State& s, std::vector<std::uint32_t>& kept) {
  const Box& d = model.keep_box();
  const std::size_t before = s.n;
  const bool wet = !s.liquid.empty();
  kept.resize(before);
  std::uint32_t next = 0;
  std::uint64_t spent = 0;
  double mass_out = 0.0;
  // A clump leaves whole when one of its members does.
  std::vector<std::uint8_t> clump_out = clumps_outside(d, s);
  std::vector<std::uint8_t> retired(s.retire.empty() ? 0 : s.clumps.next_id, 0);
  for (std::uint32_t c : s.retire) retired[c] = 1;
  // remove_where asks once per particle, in index order.
  s.remove_where([&](std::size_t i) {
    const bool is_retired = !retired.empty() && s.is_member(i) && retired[s.body[i]];
    if (is_retired) {
      kept[i] = kNone;
      return true;
    }
    const bool is_spent = wet && liquid_spent(model, s, i);
    const bool out = !is_spent && (!d.contains(s.x[i], s.y[i], s.z[i]) ||
                                   (s.is_member(i) && clump_out[s.body[i]]));
    if (out) {
      mass_out += s.mass[i];
      // A particle made since the last exchange has no content yet: it leaves with its
      // initial one.
      if (wet)
        s.removed_liquid += std::isnan(s.liquid[i]) ? initial_liquid(model, s, i) : s.liquid[i];
      ++s.removed;
    }
    spent += is_spent ? 1 : 0;
    kept[i] = out || is_spent ? kNone : next++;
    return out || is_spent;
  });
  s.removed_mass += mass_out;
  s.spent += spent;
  if (s.clumps.size() > 0) {
    for (std::uint32_t c : s.retire) clump_out[c] = 1;
    drop_clumps(s, clump_out);
  }
  s.retire.clear();
}

// Brings every particle back into the periodic y range: a free particle by itself, a clump
// as a whole (its centre into the range, its members moved with it, so members may lie
// past the seam: the grid and the pair kernels take y modulo the period).
void wrap_periodic(const Periodic& per, State& s) {
  std::vector<double> shift_of_body;
  if (!s.body.empty()) {
    Clumps& cl = s.clumps;
    shift_of_body.assign(cl.next_id, 0.0);
    for (std::size_t c = 0; c < cl.size(); ++c) {
      const double k = per.periods(cl.x[c].y());
      if (k == 0.0) continue;
      shift_of_body[cl.id[c]] = k * per.len;
      cl.x[c].y() -= k * per.len;
    }
  }
  for (std::size_t i = 0; i < s.n; ++i) {
    if (!s.body.empty() && s.body[i] != kNone)
      s.y[i] -= shift_of_body[s.body[i]];
    else
      s.y[i] -= per.len * per.periods(s.y[i]);
  }
}

// Drops the pairs of two members of one clump from the list (they are one rigid body).
void drop_clump_internal_pairs(State& s) {
  NeighbourList& nl = s.nl;
  const std::uint32_t* body = s.body.data();
  std::uint32_t* rs = nl.row_start.data();
  std::uint32_t* nbr = nl.nbr.data();
  std::uint32_t w = 0, p = 0;
  for (std::size_t i = 0; i < s.n; ++i) {
    const std::uint32_t end = rs[i + 1];
    rs[i] = w;
    for (; p < end; ++p)
      if (body[i] == kNone || body[nbr[p]] != body[i]) nbr[w++] = nbr[p];
  }
  rs[s.n] = w;
  nl.pairs = w;
  nl.nbr.resize(w);
}

}  // namespace

bool neighbours_stale(const State& s) {
  const NeighbourList& nl = s.nl;
  if (!nl.valid || nl.rebuild_requested) return true;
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
  const Periodic& per = model.periodic();
  nl.periodic = per;
  save_history(s);
  if (per.on) wrap_periodic(per, s);
  // index_of_id serves as scratch: index before the rebuild -> index after the removal.
  remove_outside(model, s, nl.index_of_id);
  const std::size_t n = s.n;

  double rmin = std::numeric_limits<double>::max();
  double rmax = 0.0;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = -lo;
  {
    // min/max are exact: the same result on any number of threads.
    const double* __restrict px = s.x.data();
    const double* __restrict py = s.y.data();
    const double* __restrict pz = s.z.data();
    const double* __restrict pr = s.radius.data();
    double lx = lo.x(), ly = lo.y(), lz = lo.z(), hx = hi.x(), hy = hi.y(), hz = hi.z();
    const auto m = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for simd schedule(static) reduction(min                 \
                                                         : rmin, lx, ly, lz) \
    reduction(max                                                            \
              : rmax, hx, hy, hz) if (m >= 4096)
    for (std::ptrdiff_t i = 0; i < m; ++i) {
      rmin = std::min(rmin, pr[i]);
      rmax = std::max(rmax, pr[i]);
      lx = std::min(lx, px[i]);
      ly = std::min(ly, py[i]);
      lz = std::min(lz, pz[i]);
      hx = std::max(hx, px[i]);
      hy = std::max(hy, py[i]);
      hz = std::max(hz, pz[i]);
    }
    lo = Vec3(lx, ly, lz);
    hi = Vec3(hx, hy, hz);
  }
  if (n == 0) {
    lo = hi = Vec3::Zero();
    rmin = rmax = 1.0;
  }
  // The automatic skin waits for the first particles: a bed that starts empty (made by its
  // sources, SPEC M4) once got 0.25 of the placeholder 1 m radius, a 250 mm skin, and
  // hundreds of pairs per sphere in the list (the M4 pair pass 80 % of the run).
  if (!(nl.skin > 0.0) && (model.spec().skin > 0.0 || n > 0))
    nl.skin = model.spec().skin > 0.0 ? model.spec().skin : 0.25 * rmin;
  const double skin = nl.skin;
  double cell = 2.0 * rmax + skin;
  // Keep the grid at most a few cells per particle (a stray particle far away would
  // otherwise make a huge, empty grid).
  std::size_t gx = 0, gy = 0, gz = 0;
  const std::size_t cell_limit = std::max<std::size_t>(8 * n, 1u << 16);
  if (per.on) {
    // The grid spans the period exactly in y, in whole cells; the stencil wraps, and finds
    // each pair once only with three cells or more across.
    if (per.len < 3.0 * cell)
      throw InputError({}, fmt::format("dem: the periodic width {:g} m is less than three "
                                       "neighbour cells (3 x {:g} m: the largest particle's "
                                       "diameter and the skin); widen the bed",
                                       per.len, cell));
    lo.y() = per.lo;
    hi.y() = per.lo + per.len;
  }
  for (;;) {
    if (per.on) {
      gy = static_cast<std::size_t>(per.len / cell);
      cell = per.len / static_cast<double>(gy);
    } else {
      gy = static_cast<std::size_t>((hi.y() - lo.y()) / cell) + 1;
    }
    gx = static_cast<std::size_t>((hi.x() - lo.x()) / cell) + 1;
    gz = static_cast<std::size_t>((hi.z() - lo.z()) / cell) + 1;
    if (gx * gy * gz <= cell_limit || (per.on && gy <= 3)) break;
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
  {
    const double* __restrict px = s.x.data();
    const double* __restrict py = s.y.data();
    const double* __restrict pz = s.z.data();
    std::uint32_t* __restrict co = nl.cell_of.data();
    const double lx = lo.x(), ly = lo.y(), lz = lo.z();
    const auto np = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (np >= 4096)
    for (std::ptrdiff_t i = 0; i < np; ++i) {
      auto ix = std::min(static_cast<std::size_t>((px[i] - lx) * inv), gx - 1);
      // Clump members may lie past the periodic seam: binned by their image in the range.
      const double yy = per.on ? per.wrap(py[i]) : py[i];
      auto iy = std::min(static_cast<std::size_t>((yy - ly) * inv), gy - 1);
      auto iz = std::min(static_cast<std::size_t>((pz[i] - lz) * inv), gz - 1);
      co[i] = static_cast<std::uint32_t>((ix * gy + iy) * gz + iz);
    }
  }
  for (std::size_t i = 0; i < n; ++i) ++nl.cell_start[nl.cell_of[i] + 1];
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
  for (auto* v : s.optional_fields()) permute(*v, nl.order, nl.scratch, n);
  permute(s.id, nl.order, nl.cell_of, n);
  if (!s.body.empty()) permute(s.body, nl.order, nl.cell_of, n);
  {
    for (std::size_t k = 0; k < n; ++k) nl.cell_of[k] = s.material[nl.order[k]];
    for (std::size_t k = 0; k < n; ++k) s.material[k] = static_cast<std::uint16_t>(nl.cell_of[k]);
  }
  // index before the rebuild -> index after it: compose the removal with the sort.
  for (std::size_t k = 0; k < n; ++k) nl.cell_of[nl.order[k]] = static_cast<std::uint32_t>(k);
  for (std::uint32_t& k : nl.index_of_id)
    if (k != kNone) k = nl.cell_of[k];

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
      for (std::size_t ix = ix0; ix < ix1; ++ix)
        for (std::size_t iy = 0; iy < gy; ++iy)
          for (std::size_t iz = 0; iz < gz; ++iz) {
            const std::size_t c = (ix * gy + iy) * gz + iz;
            if (cs[c] == cs[c + 1]) continue;
            // The 13 forward neighbour cells (larger linear index) as 5 index ranges: cells
            // iz-1 .. iz+1 of one (ix, iy) column are consecutive, so each forward column is
            // one range. Why: a loop per cell of ~1.5 particles mispredicts its exit at
            // almost every cell; five longer loops mispredict five times. Same pairs, same
            // order as cell by cell.
            const std::size_t z0 = iz > 0 ? iz - 1 : 0, z1 = std::min(iz + 2, gz);
            int nc = 0;
            // Own cell after i and the one above it (lo_j[0] is set per particle), then
            // (0, +1, *), then (+1, -1 .. +1, *).
            std::size_t lo_j[5], hi_j[5];
            lo_j[nc] = cs[c];
            hi_j[nc++] = cs[(ix * gy + iy) * gz + z1];
            for (int d = 0; d < 4; ++d) {
              const std::size_t jx = ix + (d == 0 ? 0 : 1);
              std::ptrdiff_t jy = static_cast<std::ptrdiff_t>(iy) + (d == 0 ? 1 : d - 2);
              if (per.on)
                jy = (jy + static_cast<std::ptrdiff_t>(gy)) % static_cast<std::ptrdiff_t>(gy);
              if (jx >= gx || jy < 0 || jy >= static_cast<std::ptrdiff_t>(gy)) continue;
              const std::size_t col = (jx * gy + static_cast<std::size_t>(jy)) * gz;
              lo_j[nc] = cs[col + z0];
              hi_j[nc++] = cs[col + z1];
            }
            std::size_t bound = 0;
            for (int f = 0; f < nc; ++f) bound += hi_j[f] - lo_j[f];
            for (std::uint32_t i = cs[c]; i < cs[c + 1]; ++i) {
              if (cnt + bound > cap) {
                buf.resize(std::max(cnt + bound, cap + cap / 4));
                out = buf.data();
                cap = buf.size();
              }
              rs[i] = static_cast<std::uint32_t>(cnt);
              const double xi = px[i], yi = py[i], zi = pz[i], ri = pr[i] + skin;
              lo_j[0] = i + 1;
              // Branch-free: the slot counts only if within the cut-off. The image's two
              // compares only in a periodic bed (2.7 % of the dense bed's step otherwise).
              auto scan = [&](auto wrap) __attribute__((always_inline)) {
                for (int f = 0; f < nc; ++f)
                  for (auto j = static_cast<std::uint32_t>(lo_j[f]); j < hi_j[f]; ++j) {
                    const double dx = px[j] - xi, dz = pz[j] - zi;
                    double dy = py[j] - yi;
                    if constexpr (decltype(wrap)::value) dy = per.dy_near(dy);
                    const double cut = ri + pr[j];
                    out[cnt] = j;
                    cnt += dx * dx + dy * dy + dz * dz < cut * cut ? 1u : 0u;
                  }
              };
              if (per.on)
                scan(std::true_type{});
              else
                scan(std::false_type{});
            }
          }
      buf.resize(cnt);
    }
    std::size_t total = 0;
    for (const auto& buf : part) total += buf.size();
    // Grow by an eighth (reserve: resize alone would double): the list is most of the memory.
    if (nl.nbr.capacity() < total) nl.nbr.reserve(total + total / 8);
    nl.nbr.resize(total);
    std::size_t off = 0;
    for (std::size_t t = 0; t < part.size(); ++t) {
      const std::size_t ix0 = gx * t / part.size(), ix1 = gx * (t + 1) / part.size();
      for (std::uint32_t i = cs[ix0 * gy * gz]; i < cs[ix1 * gy * gz]; ++i)
        rs[i] += static_cast<std::uint32_t>(off);
      std::copy(part[t].begin(), part[t].end(), nl.nbr.begin() + static_cast<std::ptrdiff_t>(off));
      off += part[t].size();
    }
    nl.pairs = total;
    rs[n] = static_cast<std::uint32_t>(total);
  }
  nl.row_start[n] = static_cast<std::uint32_t>(nl.pairs);
  if (!s.body.empty()) drop_clump_internal_pairs(s);
  const std::size_t m = nl.pairs;
  if (nl.spring.capacity() < 3 * m) nl.spring.reserve(3 * (m + m / 8));  // by an eighth
  nl.spring.resize(3 * m);
  {
    // Zeroed by all threads: the serial fill (memset) was 1 % of a 2-thread dense-bed
    // profile, with the other thread idle meanwhile.
    double* __restrict sp = nl.spring.data();
    const auto ns = static_cast<std::ptrdiff_t>(3 * m);
#pragma omp parallel for simd schedule(static) if (ns >= 3 * 4096)
    for (std::ptrdiff_t k = 0; k < ns; ++k) sp[k] = 0.0;
  }

  // Slabs: one x-layer of cells each; pairs of slab s reach only slabs s and s + 1.
  nl.slab_start.resize(gx + 1);
  for (std::size_t ix = 0; ix <= gx; ++ix) nl.slab_start[ix] = nl.cell_start[ix * gy * gz];

  // Plane-wall candidates.
  nl.wall_p.clear();
  nl.wall_w.clear();
  {
    const auto& planes = model.planes();
    const double* __restrict px = s.x.data();
    const double* __restrict py = s.y.data();
    const double* __restrict pz = s.z.data();
    const double* __restrict pr = s.radius.data();
    const std::size_t np = planes.size();
    auto near = [&](std::size_t i, std::size_t w) {
      const PlaneWall& p = planes[w];
      const double dist = (px[i] - p.point.x()) * p.normal.x() +
                          (py[i] - p.point.y()) * p.normal.y() +
                          (pz[i] - p.point.z()) * p.normal.z();
      return dist < pr[i] + skin;
    };
    // Threads count their particle ranges' candidates, then write them at the prefix
    // offsets: the serial order (particle, then plane) whatever the thread count.
    const int nt = n >= 4096 ? std::max(1, omp_get_max_threads()) : 1;
    std::vector<std::size_t> off(static_cast<std::size_t>(nt) + 1, 0);
#pragma omp parallel num_threads(nt) if (nt > 1)
    {
      const auto t = static_cast<std::size_t>(omp_get_thread_num());
      const auto nth = static_cast<std::size_t>(omp_get_num_threads());
      const std::size_t i0 = n * t / nth, i1 = n * (t + 1) / nth;
      std::size_t c = 0;
      for (std::size_t i = i0; i < i1; ++i)
        for (std::size_t w = 0; w < np; ++w) c += near(i, w);
      off[t + 1] = c;
#pragma omp barrier
#pragma omp single
      {
        for (std::size_t k = 0; k < nth; ++k) off[k + 1] += off[k];
        nl.wall_p.resize(off[nth]);
        nl.wall_w.resize(off[nth]);
      }
      std::size_t k = off[t];
      for (std::size_t i = i0; i < i1; ++i)
        for (std::size_t w = 0; w < np; ++w)
          if (near(i, w)) {
            nl.wall_p[k] = static_cast<std::uint32_t>(i);
            nl.wall_w[k] = static_cast<std::uint16_t>(w);
            ++k;
          }
    }
  }
  nl.wsx.assign(nl.wall_p.size(), 0.0);
  nl.wsy.assign(nl.wall_p.size(), 0.0);
  nl.wsz.assign(nl.wall_p.size(), 0.0);

  restore_history(s, nl.index_of_id.data(), model.periodic().on);

  nl.x0.resize(n);
  nl.y0.resize(n);
  nl.z0.resize(n);
  // Forces are per index: they no longer match the permuted particles.
  for (auto* v : {&s.fx, &s.fy, &s.fz, &s.tx, &s.ty, &s.tz}) v->resize(n);
  {
    const double* __restrict px = s.x.data();
    const double* __restrict py = s.y.data();
    const double* __restrict pz = s.z.data();
    float* __restrict x0 = nl.x0.data();
    float* __restrict y0 = nl.y0.data();
    float* __restrict z0 = nl.z0.data();
    double* __restrict f[6] = {s.fx.data(), s.fy.data(), s.fz.data(),
                               s.tx.data(), s.ty.data(), s.tz.data()};
    const auto np = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for simd schedule(static) if (np >= 4096)
    for (std::ptrdiff_t i = 0; i < np; ++i) {
      x0[i] = static_cast<float>(px[i]);
      y0[i] = static_cast<float>(py[i]);
      z0[i] = static_cast<float>(pz[i]);
      f[0][i] = f[1][i] = f[2][i] = f[3][i] = f[4][i] = f[5][i] = 0.0;
    }
  }
  s.forces_valid = false;
  nl.valid = true;
  nl.rebuild_requested = false;
  ++nl.builds;
}

}  // namespace tilth::dem
