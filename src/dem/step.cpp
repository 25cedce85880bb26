// The DEM step: velocity Verlet around the composed contact kernel (see step.h).
#include "dem/step.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include <omp.h>

#include "dem/clones.h"
#include "dem/clumps/clump_motion.h"
#include "dem/contact/contact_batch.h"
#include "dem/drag/air_drag.h"
#include "dem/liquid/liquid.h"
#include "dem/liquid/liquid_parts.h"
#include "dem/mesh/mesh_walls.h"
#include "dem/neighbour/neighbour.h"
#include "dem/state_arrays.h"
#include "dem/step_failure.h"

namespace tilth::dem {

namespace {

// Below this many particles a step runs on one thread (fork/join would cost more).
constexpr std::ptrdiff_t kParallelMin = 4096;

// Sphere-sphere forces of the half-list rows [i0, i1) (one slab), added to the particles in
// row order; returns the largest d / (R_i + R_j) and records the deepest contact in `worst`
// when it exceeds `bound`.
// Wrap: the bed repeats along y (periodic.h); a template flag, so that other beds do
// not pay for the image in their hottest loop (3.5 % of the dense bed's step, measured).
template <class Rolling, bool Uniform, bool Wrap>
TILTH_DEM_CLONES double slab_pairs(const StateArrays& a, NeighbourList& nl,
                                   const PairConstants* table, std::size_t nm, double dt,
                                   double bound, std::uint32_t i0, std::uint32_t i1,
                                   PairBatch& __restrict b, Worst& worst) {
  const double* __restrict x = a.x;
  const double* __restrict y = a.y;
  const double* __restrict z = a.z;
  const double* __restrict vx = a.vx;
  const double* __restrict vy = a.vy;
  const double* __restrict vz = a.vz;
  const double* __restrict wx = a.wx;
  const double* __restrict wy = a.wy;
  const double* __restrict wz = a.wz;
  const double* __restrict rad = a.rad;
  const double* __restrict mass = a.mass;
  const std::uint16_t* __restrict mat = a.mat;
  const std::uint32_t* __restrict row = nl.row_start.data();
  const std::uint32_t* __restrict nbr = nl.nbr.data();
  double* __restrict sp = nl.spring.data();
  double* __restrict fx = a.fx;
  double* __restrict fy = a.fy;
  double* __restrict fz = a.fz;
  double* __restrict tx = a.tx;
  double* __restrict ty = a.ty;
  double* __restrict tz = a.tz;
  const PairConstants& uni = table[0];
  const Periodic per = nl.periodic;
  double max_ov = 0.0;
  int count = 0;
  // Computes the batch and adds it to the particles in gathering order. The sums of the
  // row particle i stay in registers while its pairs follow each other (j > i always, so
  // no other contact of the batch writes to i meanwhile): same additions, same order.
  auto flush = [&]() __attribute__((always_inline)) {
    const double m = batch_forces<Rolling, Uniform>(b, count, dt, uni);
    max_ov = std::max(max_ov, m);
    if (m > bound && m > worst.ov) {
      for (int k = 0; k < count; ++k)
        if (b.ov[k] == m) {
          worst.ov = m;
          worst.a = a.id[b.i[k]];
          worst.b = a.id[b.j[k]];
          break;
        }
    }
    for (int k = 0; k < count; ++k) {
      const std::uint32_t i = b.i[k], j = b.j[k], p = b.p[k];
      sp[3 * p] = b.sx[k];
      sp[3 * p + 1] = b.sy[k];
      sp[3 * p + 2] = b.sz[k];
      fx[i] += b.fx[k];
      fy[i] += b.fy[k];
      fz[i] += b.fz[k];
      fx[j] -= b.fx[k];
      fy[j] -= b.fy[k];
      fz[j] -= b.fz[k];
      tx[i] += b.tix[k];
      ty[i] += b.tiy[k];
      tz[i] += b.tiz[k];
      tx[j] += b.tjx[k];
      ty[j] += b.tjy[k];
      tz[j] += b.tjz[k];
    }
    count = 0;
  };
  for (std::uint32_t i = i0; i < i1; ++i) {
    // The row particle's values once per row (in registers, not reloaded per pair).
    const double xi = x[i], yi = y[i], zi = z[i], ri = rad[i], mi = mass[i];
    const double vxi = vx[i], vyi = vy[i], vzi = vz[i], wxi = wx[i], wyi = wy[i], wzi = wz[i];
    const PairConstants* prow = table + mat[i] * nm;
    for (std::uint32_t p = row[i]; p < row[i + 1]; ++p) {
      const std::uint32_t j = nbr[p];
      const double dx = x[j] - xi, dz = z[j] - zi;
      double dy = y[j] - yi;
      if constexpr (Wrap) dy = per.dy_near(dy);
      const double rs = ri + rad[j];
      const double r2 = dx * dx + dy * dy + dz * dz;
      // Branch-free: every pair is written into the next slot, which only counts when the
      // spheres touch (about a third of the list does not: a branch there mispredicts).
      // An open pair's history is zeroed here; a touching pair's is rewritten by flush().
      const bool touch = r2 < rs * rs;
      const double hx = sp[3 * p], hy = sp[3 * p + 1], hz = sp[3 * p + 2];
      // An integer mask, not a select: the compiler turns a select back into a branch.
      const std::uint64_t keep = 0 - static_cast<std::uint64_t>(touch);
      sp[3 * p] = std::bit_cast<double>(std::bit_cast<std::uint64_t>(hx) & keep);
      sp[3 * p + 1] = std::bit_cast<double>(std::bit_cast<std::uint64_t>(hy) & keep);
      sp[3 * p + 2] = std::bit_cast<double>(std::bit_cast<std::uint64_t>(hz) & keep);
      b.dx[count] = dx;
      b.dy[count] = dy;
      b.dz[count] = dz;
      b.r2[count] = r2;
      b.ri[count] = ri;
      b.rj[count] = rad[j];
      b.mi[count] = mi;
      b.mj[count] = mass[j];
      b.vx[count] = vxi - vx[j];
      b.vy[count] = vyi - vy[j];
      b.vz[count] = vzi - vz[j];
      b.wix[count] = wxi;
      b.wiy[count] = wyi;
      b.wiz[count] = wzi;
      b.wjx[count] = wx[j];
      b.wjy[count] = wy[j];
      b.wjz[count] = wz[j];
      b.sx[count] = hx;
      b.sy[count] = hy;
      b.sz[count] = hz;
      if constexpr (!Uniform) {
        b.pcs.put(count, prow[mat[j]]);
      }
      b.i[count] = i;
      b.j[count] = j;
      b.p[count] = p;
      count += touch ? 1 : 0;
      if (count == kBatch) flush();
    }
  }
  // A batch never spans two slabs (slabs of one phase run concurrently).
  if (count > 0) flush();
  return max_ov;
}

// Sphere-plane forces (planes at rest) of the wall candidates [k0, k1), added after the
// particle's sphere-sphere forces in candidate order; returns the largest d / (2 R).
// Why batched: the scalar law per candidate was 3 % of a dense-bed step.
template <class Rolling>
TILTH_DEM_CLONES double plane_range(const Model& model, const StateArrays& a, NeighbourList& nl,
                                    std::size_t k0, std::size_t k1, PlaneBatch& __restrict b) {
  const auto& planes = model.planes();
  const double dt = model.dt();
  const PairConstants& base = model.pair_table()[0];
  double max_ov = 0.0;
  int count = 0;
  auto flush = [&]() __attribute__((always_inline)) {
    plane_batch_forces<Rolling>(b, count, dt, base);
    for (int c = 0; c < count; ++c) {
      const std::uint32_t i = b.i[c], k = b.k[c];
      nl.wsx[k] = b.sx[c];
      nl.wsy[k] = b.sy[c];
      nl.wsz[k] = b.sz[c];
      a.fx[i] += b.fx[c];
      a.fy[i] += b.fy[c];
      a.fz[i] += b.fz[c];
      a.tx[i] += b.tx[c];
      a.ty[i] += b.ty[c];
      a.tz[i] += b.tz[c];
      max_ov = std::max(max_ov, b.ov[c]);
    }
    count = 0;
  };
  for (std::size_t k = k0; k < k1; ++k) {
    const std::uint32_t i = nl.wall_p[k];
    const PlaneWall& pw = planes[nl.wall_w[k]];
    const double ri = a.rad[i];
    const double dist = (a.x[i] - pw.point.x()) * pw.normal.x() +
                        (a.y[i] - pw.point.y()) * pw.normal.y() +
                        (a.z[i] - pw.point.z()) * pw.normal.z();
    const double d = ri - dist;
    if (d <= 0.0) {
      nl.wsx[k] = nl.wsy[k] = nl.wsz[k] = 0.0;
      continue;
    }
    // Body 1 the sphere, body 2 the wall: n points from the sphere into the wall.
    b.d[count] = d;
    b.nx[count] = -pw.normal.x();
    b.ny[count] = -pw.normal.y();
    b.nz[count] = -pw.normal.z();
    b.vx[count] = a.vx[i];
    b.vy[count] = a.vy[i];
    b.vz[count] = a.vz[i];
    b.wx[count] = a.wx[i];
    b.wy[count] = a.wy[i];
    b.wz[count] = a.wz[i];
    b.ri[count] = ri;
    b.mi[count] = a.mass[i];
    b.sx[count] = nl.wsx[k];
    b.sy[count] = nl.wsy[k];
    b.sz[count] = nl.wsz[k];
    b.pcs.put(count, model.pair(a.mat[i], pw.material));
    b.i[count] = i;
    b.k[count] = static_cast<std::uint32_t>(k);
    if (++count == kBatch) flush();
  }
  if (count > 0) flush();
  return max_ov;
}

// One kick (v += kick a, w likewise) then, if dt > 0, drift (x += dt v) of particles
// [i0, i1); optionally clears f, t for the next force pass while the lines are in cache.
struct Kick {
  double kick = 0.0;              // s, velocity update factor (dt or dt/2)
  double dt = 0.0;                // s, drift (0: none)
  bool clear = false;             // zero f, t after use
  double gx = 0, gy = 0, gz = 0;  // m/s, kick * gravity
  double vmax2 = 0.0;             // m^2/s^2, speed bound squared
  const float *x0 = nullptr, *y0 = nullptr, *z0 = nullptr;  // m, positions at the last build
};

// The three loop variants as separate loops (no branch inside: they vectorise).
template <bool Drift, bool Ref, bool Clear>
[[gnu::always_inline]] inline double kick_loop(const StateArrays& a, const Kick& q,
                                               std::ptrdiff_t i0, std::ptrdiff_t i1, int& bad) {
  double* __restrict x = a.x;
  double* __restrict y = a.y;
  double* __restrict z = a.z;
  double* __restrict vx = a.vx;
  double* __restrict vy = a.vy;
  double* __restrict vz = a.vz;
  double* __restrict wx = a.wx;
  double* __restrict wy = a.wy;
  double* __restrict wz = a.wz;
  double* __restrict fx = a.fx;
  double* __restrict fy = a.fy;
  double* __restrict fz = a.fz;
  double* __restrict tx = a.tx;
  double* __restrict ty = a.ty;
  double* __restrict tz = a.tz;
  const double* __restrict mass = a.mass;
  const double* __restrict inertia = a.inertia;
  const double* __restrict rad = a.rad;
  const float* __restrict x0 = q.x0;
  const float* __restrict y0 = q.y0;
  const float* __restrict z0 = q.z0;
  const double kick = q.kick, dt = q.dt, gx = q.gx, gy = q.gy, gz = q.gz, vmax2 = q.vmax2;
  double disp2 = 0.0;
  int b = 0;
#pragma omp simd reduction(max : disp2) reduction(| : b)
  for (std::ptrdiff_t i = i0; i < i1; ++i) {
    const double im = kick / mass[i];
    const double ii = kick / inertia[i];
    vx[i] += fx[i] * im + gx;
    vy[i] += fy[i] * im + gy;
    vz[i] += fz[i] * im + gz;
    wx[i] += tx[i] * ii;
    wy[i] += ty[i] * ii;
    wz[i] += tz[i] * ii;
    const double v2 = vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i];
    const double w2 = (wx[i] * wx[i] + wy[i] * wy[i] + wz[i] * wz[i]) * rad[i] * rad[i];
    // Written so that NaN fails the test too.
    b |= !(v2 <= vmax2 && w2 <= vmax2) ? 1 : 0;
    if constexpr (Drift) {
      x[i] += dt * vx[i];
      y[i] += dt * vy[i];
      z[i] += dt * vz[i];
      if constexpr (Ref) {
        const double dx = x[i] - static_cast<double>(x0[i]);
        const double dy = y[i] - static_cast<double>(y0[i]);
        const double dz = z[i] - static_cast<double>(z0[i]);
        disp2 = std::max(disp2, dx * dx + dy * dy + dz * dz);
      }
    }
    if constexpr (Clear) {
      fx[i] = fy[i] = fz[i] = 0.0;
      tx[i] = ty[i] = tz[i] = 0.0;
    }
  }
  bad |= b;
  return disp2;
}

TILTH_DEM_CLONES double kick_range(const StateArrays& a, const Kick& q, std::ptrdiff_t i0,
                                   std::ptrdiff_t i1, int& bad) {
  const bool drift = q.dt > 0.0, ref = q.x0 != nullptr;
  if (drift && ref && q.clear) return kick_loop<true, true, true>(a, q, i0, i1, bad);
  if (drift && q.clear) return kick_loop<true, false, true>(a, q, i0, i1, bad);
  if (drift && ref) return kick_loop<true, true, false>(a, q, i0, i1, bad);
  if (drift) return kick_loop<true, false, false>(a, q, i0, i1, bad);
  if (q.clear) return kick_loop<false, false, true>(a, q, i0, i1, bad);
  return kick_loop<false, false, false>(a, q, i0, i1, bad);
}

Kick make_kick(const Model& model, const State& s, double kick, double dt, bool clear) {
  Kick q;
  q.kick = kick;
  q.dt = dt;
  q.clear = clear;
  q.gx = kick * model.gravity().x();
  q.gy = kick * model.gravity().y();
  q.gz = kick * model.gravity().z();
  q.vmax2 = model.max_speed() * model.max_speed();
  if (s.nl.valid && s.nl.x0.size() == s.n) {
    q.x0 = s.nl.x0.data();
    q.y0 = s.nl.y0.data();
    q.z0 = s.nl.z0.data();
  }
  return q;
}

// Sphere-sphere and sphere-plane forces; with `kick`, each slab is also kicked and drifted
// as soon as its forces are complete (fused pass, see advance()).
// Why slabs: pairs of x-slab s touch only slabs s and s + 1, so even slabs then odd slabs
// run in parallel without write conflicts, and every particle sums its contributions in
// the same order whatever the thread count. After odd slab s is done, slabs s and s + 1
// have all their forces and no pair of this pass reads them any more: they can move on.
template <class Rolling, bool Uniform, bool Wrap>
PassResult pair_pass(const Model& model, State& s, const Kick* kick) {
  NeighbourList& nl = s.nl;
  const StateArrays a(s);
  const PairConstants* table = model.pair_table();
  const std::size_t nm = static_cast<std::size_t>(model.material_count());
  const double dt = model.dt();
  const double bound = model.spec().max_overlap_fraction;
  const auto nslab = static_cast<std::ptrdiff_t>(nl.slab_start.size()) - 1;
  const std::uint32_t* slab = nl.slab_start.data();
  const std::uint32_t* row = nl.row_start.data();
  const std::uint32_t* wall_begin = nl.wall_p.data();
  const std::uint32_t* wall_end = wall_begin + nl.wall_p.size();
  // Planes, then the kick, of the particles of slab sl (all their pair forces are in).
  auto finish = [&](std::ptrdiff_t sl, double& ov, double& disp2, int& bad, PlaneBatch& pb) {
    const std::uint32_t i0 = slab[sl], i1 = slab[sl + 1];
    const auto k0 =
        static_cast<std::size_t>(std::lower_bound(wall_begin, wall_end, i0) - wall_begin);
    const auto k1 =
        static_cast<std::size_t>(std::lower_bound(wall_begin, wall_end, i1) - wall_begin);
    ov = std::max(ov, plane_range<Rolling>(model, a, nl, k0, k1, pb));
    if (kick) disp2 = std::max(disp2, kick_range(a, *kick, i0, i1, bad));
  };
  PassResult res;
  double max_ov = 0.0, disp2 = 0.0;
  int bad = 0;
#pragma omp parallel reduction(max              \
                               : max_ov, disp2) \
    reduction(|                                 \
              : bad) if (static_cast <std::ptrdiff_t>(s.n) >= kParallelMin)
  {
    PairBatch b;  // per thread, on the stack: no allocation in the step
    PlaneBatch pb;
    Worst worst;
    const auto t = static_cast<std::uint64_t>(omp_get_thread_num());
    const auto nth = static_cast<std::uint64_t>(omp_get_num_threads());
    for (std::ptrdiff_t phase = 0; phase < 2; ++phase) {
      // Each thread takes one contiguous block of the phase's slabs, the blocks balanced by
      // work (pairs + particles). Why not dynamic scheduling: a thread then finds the
      // particles of its odd slabs in its own cache from the even phase (dynamic, 1 was
      // measured 6 % slower on the dense bed); the weights keep uneven beds balanced.
      const std::ptrdiff_t nk = (nslab - phase + 1) / 2;
      auto weight = [&](std::ptrdiff_t ks) -> std::uint64_t {
        const std::ptrdiff_t sl = 2 * ks + phase;
        return std::uint64_t{row[slab[sl + 1]] - row[slab[sl]]} + (slab[sl + 1] - slab[sl]);
      };
      std::uint64_t total = 0;
      for (std::ptrdiff_t ks = 0; ks < nk; ++ks) total += weight(ks);
      std::uint64_t before = 0;  // weight of the phase's slabs before ks
      for (std::ptrdiff_t ks = 0; ks < nk; before += weight(ks), ++ks) {
        // Owner: the thread whose share of the total this slab starts in (non-decreasing).
        const std::uint64_t owner = total == 0 ? 0 : std::min(nth - 1, before * nth / total);
        if (owner != t) continue;
        const std::ptrdiff_t sl = 2 * ks + phase;
        max_ov =
            std::max(max_ov, slab_pairs<Rolling, Uniform, Wrap>(a, nl, table, nm, dt, bound,
                                                                slab[sl], slab[sl + 1], b, worst));
        if (phase == 1) {
          if (sl == 1) finish(0, max_ov, disp2, bad, pb);
          finish(sl, max_ov, disp2, bad, pb);
          if (sl + 1 < nslab) finish(sl + 1, max_ov, disp2, bad, pb);
        }
      }
#pragma omp barrier
    }
#pragma omp critical(tilth_dem_worst)
    if (worst.ov > res.worst.ov) res.worst = worst;
  }
  if (nslab == 1) {
    PlaneBatch pb;
    finish(0, max_ov, disp2, bad, pb);
  }
  res.max_ov = max_ov;
  res.disp2 = disp2;
  res.bad = bad;
  return res;
}

// Contact forces at the current positions; with `kick` (no meshes), each slab is kicked and
// drifted by the same pass once its forces are complete. Checks the overlap bound.
// zeroed: f and t are already zero (the last kick cleared them). stale: 1 rebuild, 0 lists
// known fresh, -1 check.
template <class Rolling>
PassResult forces_impl(const Model& model, State& s, MeshWalls* meshes, bool zeroed, int stale,
                       const Kick* kick) {
  if (!s.nl.valid || stale > 0 || (stale < 0 && neighbours_stale(s))) {
    rebuild_neighbours(model, s);  // also zeroes f, t
  } else if (!zeroed) {
    const auto n = static_cast<std::ptrdiff_t>(s.n);
    double* __restrict f[6] = {s.fx.data(), s.fy.data(), s.fz.data(),
                               s.tx.data(), s.ty.data(), s.tz.data()};
    for (double* a : f) std::fill(a, a + n, 0.0);
  }
  const Kick* fused = meshes ? nullptr : kick;
  const bool uniform = model.material_count() == 1;
  PassResult r = model.periodic().on
                     ? (uniform ? pair_pass<Rolling, true, true>(model, s, fused)
                                : pair_pass<Rolling, false, true>(model, s, fused))
                     : (uniform ? pair_pass<Rolling, true, false>(model, s, fused)
                                : pair_pass<Rolling, false, false>(model, s, fused));
  if (meshes) {
    r.mesh = mesh_forces(model, s, *meshes);
    if (r.mesh.max_sweep > s.max_mesh_sweep) {
      s.max_mesh_sweep = r.mesh.max_sweep;
      s.max_mesh_sweep_speed = r.mesh.max_sweep_speed;
      s.max_mesh_sweep_time = s.time;
    }
  }
  // Logged: the deepest of pairs, planes and meshes. Bounded: pairs and planes by
  // bed.max_overlap; a mesh contact by its own limits (faces hold past d = R, mesh_walls.h).
  s.max_overlap_fraction = std::max(r.max_ov, r.mesh.deepest);
  s.forces_valid = fused == nullptr;
  if (r.max_ov > model.spec().max_overlap_fraction || r.mesh.exceeded())
    overlap_failure(model, s, r, meshes);
  return r;
}

PassResult forces(const Model& model, State& s, MeshWalls* meshes, bool zeroed, int stale,
                  const Kick* kick = nullptr) {
  switch (model.rolling()) {
    case RollingModel::kNone:
      return forces_impl<NoRolling>(model, s, meshes, zeroed, stale, kick);
    case RollingModel::kConstantTorque:
      break;
    case RollingModel::kEdem:
      return forces_impl<OwnSpinRolling>(model, s, meshes, zeroed, stale, kick);
  }
  return forces_impl<ConstantTorqueRolling>(model, s, meshes, zeroed, stale, kick);
}

// Kick and drift of every particle (static chunks); returns the largest squared
// displacement since the last neighbour build and flags speed/NaN trouble in `bad`.
double kick_drift(const Model& model, State& s, double kick, double dt, bool clear, int& bad) {
  const StateArrays a(s);
  const Kick q = make_kick(model, s, kick, dt, clear);
  const auto n = static_cast<std::ptrdiff_t>(s.n);
  double disp2 = 0.0;
  int b = 0;
#pragma omp parallel reduction(max : disp2) reduction(| : b) if (n >= kParallelMin)
  {
    const std::ptrdiff_t nt = omp_get_num_threads(), t = omp_get_thread_num();
    disp2 = kick_range(a, q, n * t / nt, n * (t + 1) / nt, b);
  }
  bad |= b;
  return disp2;
}

// kick_drift of every particle, with clump members then set by their clumps (their loads
// collected first: the sphere kick may clear them).
double kick_all(const Model& model, State& s, double kick, double dt, bool clear, int& bad) {
  if (s.clumps.size() == 0) {
    if (model.spec().drag) drag_kick(model, s, kick);
    return kick_drift(model, s, kick, dt, clear, bad);
  }
  collect_clump_loads(s);
  if (model.spec().drag) drag_kick(model, s, kick);
  int spheres_bad = 0;
  const double disp2 = kick_drift(model, s, kick, dt, clear, spheres_bad);
  // The sphere kick moved members as if free (overwritten below): only a free sphere's
  // trouble counts (rare path, so a plain scan).
  if (spheres_bad) {
    const double vmax2 = model.max_speed() * model.max_speed();
    for (std::size_t i = 0; i < s.n && !bad; ++i) {
      if (s.is_member(i)) continue;
      const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i];
      const double w2 =
          (s.wx[i] * s.wx[i] + s.wy[i] * s.wy[i] + s.wz[i] * s.wz[i]) * s.radius[i] * s.radius[i];
      bad |= !(v2 <= vmax2 && w2 <= vmax2 && std::isfinite(s.x[i] + s.y[i] + s.z[i])) ? 1 : 0;
    }
  }
  return std::max(disp2, move_clumps(model, s, kick, dt, bad));
}

}  // namespace

void compute_forces(const Model& model, State& s, MeshWalls* meshes) {
  forces(model, s, meshes, false, -1);
}

// Velocity Verlet (Swope et al. 1982), as LIGGGHTS fix nve/sphere: v += dt/2 a; x += dt v;
// forces at the new x (with the half-step velocity in the damping); v += dt/2 a. The same
// for the angular velocity of the spheres (no orientation is tracked). Clumps take the same
// kicks and drifts as rigid bodies (clump_motion.h).
void step(const Model& model, State& s, MeshWalls* meshes) { advance(model, s, 1, meshes); }

// Steps k and k+1 share one pass: the closing half kick of k and the opening half kick of
// k+1 are one full kick (leapfrog form of the same scheme), so the particle arrays are
// streamed once per step instead of twice. Velocities are synchronous at the end.
// Without mesh walls and after_forces hook, that kick is also done inside the force pass,
// slab by slab once a slab's forces are complete (while its particles are in cache): the
// same operations on the same values, so the results are bitwise those of separate passes.
void advance(const Model& model, State& s, std::uint64_t steps, MeshWalls* meshes) {
  advance(model, s, steps, meshes, StepHooks{});
}

void advance(const Model& model, State& s, std::uint64_t steps, MeshWalls* meshes,
             const StepHooks& hooks) {
  if (steps == 0) return;
  if (!s.forces_valid) forces(model, s, meshes, false, -1);
  const double dt = model.dt();
  const double h = 0.5 * dt;
  const bool liquid = model.spec().liquid.has_value();
  const bool fuse = meshes == nullptr && !hooks.after_forces && !liquid && s.clumps.size() == 0 &&
                    !model.spec().drag;
  int bad = 0;
  double disp2 = kick_all(model, s, h, dt, true, bad);
  for (std::uint64_t k = 0; k < steps; ++k) {
    // Positions are now those of t + dt (diagnostics of the force pass report that time).
    s.time += dt;
    ++s.steps;
    s.forces_valid = false;
    if (hooks.before_forces) hooks.before_forces(k);
    const int stale = displacement_exceeds_skin(s.nl, disp2) || s.nl.rebuild_requested ? 1 : 0;
    const bool last = k + 1 == steps;
    if (fuse) {
      // The kick needs the reference positions of the list this pass uses: made after a
      // possible rebuild, inside forces_impl, hence the rebuild first.
      if (stale) rebuild_neighbours(model, s);
      const Kick q = last ? make_kick(model, s, h, 0.0, false) : make_kick(model, s, dt, dt, true);
      const PassResult r = forces(model, s, meshes, true, 0, &q);
      disp2 = r.disp2;
      bad |= r.bad;
      if (last) s.forces_valid = true;
    } else {
      forces(model, s, meshes, true, stale);
      if (hooks.after_forces) hooks.after_forces(k);
      // Liquid moves between the particles that touch at the new positions.
      if (liquid) exchange_liquid(model, s);
      if (liquid && meshes) exchange_liquid_with_parts(model, s, *meshes);
      if (!last) {
        disp2 = kick_all(model, s, dt, dt, true, bad);
      } else {
        kick_all(model, s, h, 0.0, false, bad);
      }
    }
    if (bad) speed_failure(model, s);
  }
}

}  // namespace tilth::dem
