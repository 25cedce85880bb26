// The DEM step: velocity Verlet around the composed contact kernel (see step.h).
#include "dem/step.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "dem/contact_kernel.h"
#include "dem/neighbour.h"
#include "dem/timestep.h"
#include "dem/mesh_walls.h"

namespace tilth::dem {

namespace {

// Below this many particles a step runs on one thread (fork/join would cost more).
constexpr std::ptrdiff_t kParallelMin = 4096;

// Contacts are gathered into batches of kBatch: the force loop over a batch has no
// branches and contiguous inputs, so it vectorises and independent contacts overlap.
constexpr int kBatch = 64;

struct PairBatch {
  // Inputs, gathered from the particle arrays.
  double dx[kBatch], dy[kBatch], dz[kBatch], r2[kBatch];  // m, m^2: x_j - x_i
  double ri[kBatch], rj[kBatch], mi[kBatch], mj[kBatch];  // m, kg
  double vx[kBatch], vy[kBatch], vz[kBatch];              // m/s, v_i - v_j
  double wix[kBatch], wiy[kBatch], wiz[kBatch];           // rad/s
  double wjx[kBatch], wjy[kBatch], wjz[kBatch];           // rad/s
  double sx[kBatch], sy[kBatch], sz[kBatch];              // m, history in/out
  // Pair constants of each contact (copied: the force loop then reads plain arrays).
  double e_star[kBatch], g_star[kBatch], damp[kBatch], tdr[kBatch], mu[kBatch], mu_r[kBatch];
  // Outputs.
  double fx[kBatch], fy[kBatch], fz[kBatch];     // N, on i
  double tix[kBatch], tiy[kBatch], tiz[kBatch];  // N m, on i
  double tjx[kBatch], tjy[kBatch], tjz[kBatch];  // N m, on j
  double ov[kBatch];                             // -, d / (R_i + R_j)
  std::uint32_t i[kBatch], j[kBatch], p[kBatch];
};

template <class Rolling>
inline double batch_forces(PairBatch& __restrict b, int count, double dt) {
  for (int k = 0; k < count; ++k) {
    const double r = std::sqrt(b.r2[k]);
    const double inv_r = 1.0 / r;
    const double n[3] = {b.dx[k] * inv_r, b.dy[k] * inv_r, b.dz[k] * inv_r};
    const double ri = b.ri[k], rj = b.rj[k];
    const double rs = ri + rj;
    const double d = rs - r;
    // One division for R* and m*.
    const double msum = b.mi[k] + b.mj[k];
    const double inv = 1.0 / (rs * msum);
    const double r_star = ri * rj * msum * inv;
    const double m_star = b.mi[k] * b.mj[k] * rs * inv;
    // Contact point in the middle of the overlap: lever arms a_i = R_i - d/2 and
    // a_j = R_j - d/2 add up to the distance, so angular momentum is conserved.
    const double ai = ri - 0.5 * d, aj = rj - 0.5 * d;
    // v = (v_i - v_j) + (a_i w_i + a_j w_j) x n.
    const double lx = ai * b.wix[k] + aj * b.wjx[k];
    const double ly = ai * b.wiy[k] + aj * b.wjy[k];
    const double lz = ai * b.wiz[k] + aj * b.wjz[k];
    const double v[3] = {b.vx[k] + ly * n[2] - lz * n[1], b.vy[k] + lz * n[0] - lx * n[2],
                         b.vz[k] + lx * n[1] - ly * n[0]};
    const double w[3] = {b.wix[k] - b.wjx[k], b.wiy[k] - b.wjy[k], b.wiz[k] - b.wjz[k]};
    double h[3] = {b.sx[k], b.sy[k], b.sz[k]};
    PairConstants pc;
    pc.e_star = b.e_star[k];
    pc.g_star = b.g_star[k];
    pc.damp = b.damp[k];
    pc.t_damp_ratio = b.tdr[k];
    pc.friction = b.mu[k];
    pc.rolling_friction = b.mu_r[k];
    ContactResult c;
    contact_force<Rolling>(pc, d, r_star, m_star, n, v, w, dt, h, c);
    b.sx[k] = h[0];
    b.sy[k] = h[1];
    b.sz[k] = h[2];
    b.fx[k] = c.f[0];
    b.fy[k] = c.f[1];
    b.fz[k] = c.f[2];
    b.tix[k] = ai * c.tt[0] + ri * c.mr[0];
    b.tiy[k] = ai * c.tt[1] + ri * c.mr[1];
    b.tiz[k] = ai * c.tt[2] + ri * c.mr[2];
    b.tjx[k] = aj * c.tt[0] - rj * c.mr[0];
    b.tjy[k] = aj * c.tt[1] - rj * c.mr[1];
    b.tjz[k] = aj * c.tt[2] - rj * c.mr[2];
    b.ov[k] = d / rs;
  }
  double max_ov = 0.0;
  for (int k = 0; k < count; ++k) max_ov = std::max(max_ov, b.ov[k]);
  return max_ov;
}

// Sphere-sphere forces over the half list. Why slabs: pairs of x-slab s touch only slabs
// s and s + 1, so even slabs then odd slabs run in parallel without write conflicts, and
// every particle sums its contributions in the same order whatever the thread count.
template <class Rolling>
double pair_forces(const Model& model, State& s) {
  const NeighbourList& nl = s.nl;
  const PairConstants* table = model.pair_table();
  const std::size_t nm = static_cast<std::size_t>(model.material_count());
  const double dt = model.dt();
  const double* __restrict x = s.x.data();
  const double* __restrict y = s.y.data();
  const double* __restrict z = s.z.data();
  const double* __restrict vx = s.vx.data();
  const double* __restrict vy = s.vy.data();
  const double* __restrict vz = s.vz.data();
  const double* __restrict wx = s.wx.data();
  const double* __restrict wy = s.wy.data();
  const double* __restrict wz = s.wz.data();
  const double* __restrict rad = s.radius.data();
  const double* __restrict mass = s.mass.data();
  const std::uint16_t* mat = s.material.data();
  const std::uint32_t* row = s.nl.row_start.data();
  const std::uint32_t* nbr = s.nl.nbr.data();
  double* __restrict sx = s.nl.sx.data();
  double* __restrict sy = s.nl.sy.data();
  double* __restrict sz = s.nl.sz.data();
  double* __restrict fx = s.fx.data();
  double* __restrict fy = s.fy.data();
  double* __restrict fz = s.fz.data();
  double* __restrict tx = s.tx.data();
  double* __restrict ty = s.ty.data();
  double* __restrict tz = s.tz.data();
  const auto nslab = static_cast<std::ptrdiff_t>(nl.slab_start.size()) - 1;
  const std::uint32_t* slab = nl.slab_start.data();
  double max_ov = 0.0;

#pragma omp parallel reduction(max : max_ov) if (static_cast <std::ptrdiff_t>(s.n) >= kParallelMin)
  {
    PairBatch b;  // per thread, on the stack: no allocation in the step
    int count = 0;
    // Computes the batch and adds it to the particles in gathering order.
    auto flush = [&]() {
      max_ov = std::max(max_ov, batch_forces<Rolling>(b, count, dt));
      for (int k = 0; k < count; ++k) {
        const std::uint32_t i = b.i[k], j = b.j[k], p = b.p[k];
        sx[p] = b.sx[k];
        sy[p] = b.sy[k];
        sz[p] = b.sz[k];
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
    for (std::ptrdiff_t phase = 0; phase < 2; ++phase) {
#pragma omp for schedule(dynamic, 1)
      for (std::ptrdiff_t ks = 0; ks < (nslab - phase + 1) / 2; ++ks) {
        const std::ptrdiff_t sl = 2 * ks + phase;
        for (std::uint32_t i = slab[sl]; i < slab[sl + 1]; ++i) {
          const double xi = x[i], yi = y[i], zi = z[i], ri = rad[i];
          const PairConstants* prow = table + mat[i] * nm;
          for (std::uint32_t p = row[i]; p < row[i + 1]; ++p) {
            const std::uint32_t j = nbr[p];
            const double dx = x[j] - xi, dy = y[j] - yi, dz = z[j] - zi;
            const double rs = ri + rad[j];
            const double r2 = dx * dx + dy * dy + dz * dz;
            if (r2 >= rs * rs) {
              sx[p] = sy[p] = sz[p] = 0.0;
              continue;
            }
            b.dx[count] = dx;
            b.dy[count] = dy;
            b.dz[count] = dz;
            b.r2[count] = r2;
            b.ri[count] = ri;
            b.rj[count] = rad[j];
            b.mi[count] = mass[i];
            b.mj[count] = mass[j];
            b.vx[count] = vx[i] - vx[j];
            b.vy[count] = vy[i] - vy[j];
            b.vz[count] = vz[i] - vz[j];
            b.wix[count] = wx[i];
            b.wiy[count] = wy[i];
            b.wiz[count] = wz[i];
            b.wjx[count] = wx[j];
            b.wjy[count] = wy[j];
            b.wjz[count] = wz[j];
            b.sx[count] = sx[p];
            b.sy[count] = sy[p];
            b.sz[count] = sz[p];
            const PairConstants& pc = prow[mat[j]];
            b.e_star[count] = pc.e_star;
            b.g_star[count] = pc.g_star;
            b.damp[count] = pc.damp;
            b.tdr[count] = pc.t_damp_ratio;
            b.mu[count] = pc.friction;
            b.mu_r[count] = pc.rolling_friction;
            b.i[count] = i;
            b.j[count] = j;
            b.p[count] = p;
            if (++count == kBatch) flush();
          }
        }
        // A batch never spans two slabs (slabs of one phase run concurrently).
        if (count > 0) flush();
      }
    }
  }
  return max_ov;
}

// Sphere-plane forces (plane at rest). Serial: few particles touch the walls, and one
// particle can touch several planes.
template <class Rolling>
double plane_forces(const Model& model, State& s) {
  NeighbourList& nl = s.nl;
  const auto& planes = model.planes();
  const double dt = model.dt();
  double max_ov = 0.0;
  for (std::size_t k = 0; k < nl.wall_p.size(); ++k) {
    const std::uint32_t i = nl.wall_p[k];
    const PlaneWall& pw = planes[nl.wall_w[k]];
    const double ri = s.radius[i];
    const double dist = (s.x[i] - pw.point.x()) * pw.normal.x() +
                        (s.y[i] - pw.point.y()) * pw.normal.y() +
                        (s.z[i] - pw.point.z()) * pw.normal.z();
    const double d = ri - dist;
    if (d <= 0.0) {
      nl.wsx[k] = nl.wsy[k] = nl.wsz[k] = 0.0;
      continue;
    }
    // Body 1 the sphere, body 2 the wall: n points from the sphere into the wall.
    const double n[3] = {-pw.normal.x(), -pw.normal.y(), -pw.normal.z()};
    const double wxi = s.wx[i], wyi = s.wy[i], wzi = s.wz[i];
    const double ai = ri - 0.5 * d;  // lever arm to the middle of the overlap
    const double v[3] = {s.vx[i] + ai * (wyi * n[2] - wzi * n[1]),
                         s.vy[i] + ai * (wzi * n[0] - wxi * n[2]),
                         s.vz[i] + ai * (wxi * n[1] - wyi * n[0])};
    const double w[3] = {wxi, wyi, wzi};
    double h[3] = {nl.wsx[k], nl.wsy[k], nl.wsz[k]};
    ContactResult c;
    contact_force<Rolling>(model.pair(s.material[i], pw.material), d, ri, s.mass[i], n, v, w, dt, h,
                           c);
    nl.wsx[k] = h[0];
    nl.wsy[k] = h[1];
    nl.wsz[k] = h[2];
    s.fx[i] += c.f[0];
    s.fy[i] += c.f[1];
    s.fz[i] += c.f[2];
    s.tx[i] += ai * c.tt[0] + ri * c.mr[0];
    s.ty[i] += ai * c.tt[1] + ri * c.mr[1];
    s.tz[i] += ai * c.tt[2] + ri * c.mr[2];
    max_ov = std::max(max_ov, 0.5 * d / ri);
  }
  return max_ov;
}

[[noreturn]] void overlap_failure(const Model& model, const State& s, double max_ov) {
  // Find the deepest contact to name it.
  std::uint32_t a = kNone, b = kNone;
  double worst = -1.0;
  const NeighbourList& nl = s.nl;
  for (std::size_t i = 0; i < s.n; ++i)
    for (std::uint32_t p = nl.row_start[i]; p < nl.row_start[i + 1]; ++p) {
      const std::uint32_t j = nl.nbr[p];
      const double rs = s.radius[i] + s.radius[j];
      const double r = std::hypot(s.x[j] - s.x[i], s.y[j] - s.y[i], s.z[j] - s.z[i]);
      if ((rs - r) / rs > worst) {
        worst = (rs - r) / rs;
        a = s.id[i];
        b = s.id[j];
      }
    }
  const StepEstimate est = estimate_time_step(model, s);
  throw NumericalError(
      s.time,
      fmt::format("dem: overlap of {:.3g} of the radii sum (bound {:.3g}){} at t = {:.6g} s; "
                  "likely cause: time step too large for the stiffness or a wall pushing "
                  "particles through each other (dt = {:.3g} s, Rayleigh time {:.3g} s, "
                  "Hertz contact time {:.3g} s); reduce dt or the wall speed",
                  max_ov, model.spec().max_overlap_fraction,
                  worst >= max_ov * 0.999 ? fmt::format(" between particles {} and {}", a, b)
                                          : std::string(" at a wall"),
                  s.time, model.dt(), est.rayleigh_time, est.hertz_time));
}

[[noreturn]] void speed_failure(const Model& model, const State& s) {
  const double vmax2 = model.max_speed() * model.max_speed();
  for (std::size_t i = 0; i < s.n; ++i) {
    const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i];
    const double w2 =
        (s.wx[i] * s.wx[i] + s.wy[i] * s.wy[i] + s.wz[i] * s.wz[i]) * s.radius[i] * s.radius[i];
    const bool nan = !std::isfinite(v2) || !std::isfinite(w2) || !std::isfinite(s.x[i]) ||
                     !std::isfinite(s.y[i]) || !std::isfinite(s.z[i]);
    if (nan || !(v2 <= vmax2 && w2 <= vmax2)) {
      throw NumericalError(
          s.time,
          fmt::format("dem: particle {} {} at t = {:.6g} s (position {:.4g} {:.4g} {:.4g} m, "
                      "speed {:.4g} m/s, surface spin speed {:.4g} m/s, bound {:.4g} m/s); "
                      "likely cause: {}",
                      s.id[i], nan ? "has a non-finite state (NaN)" : "moves far too fast", s.time,
                      s.x[i], s.y[i], s.z[i], std::sqrt(v2), std::sqrt(w2), model.max_speed(),
                      nan ? "an unstable time step (reduce dt) or invalid input"
                          : "the time step is too large for the contact stiffness (reduce "
                            "dt), or particles were created overlapping"));
    }
  }
  throw NumericalError(s.time, "dem: blow-up detected but no particle found");
}

template <class Rolling>
void forces_impl(const Model& model, State& s, MeshWalls* meshes, bool zeroed, int stale) {
  if (!s.nl.valid || stale > 0 || (stale < 0 && neighbours_stale(s))) {
    rebuild_neighbours(model, s);  // also zeroes f, t
  } else if (!zeroed) {
    const auto n = static_cast<std::ptrdiff_t>(s.n);
    double* __restrict f[6] = {s.fx.data(), s.fy.data(), s.fz.data(),
                               s.tx.data(), s.ty.data(), s.tz.data()};
    for (double* a : f) std::fill(a, a + n, 0.0);
  }
  double max_ov = pair_forces<Rolling>(model, s);
  max_ov = std::max(max_ov, plane_forces<Rolling>(model, s));
  if (meshes) max_ov = std::max(max_ov, mesh_forces(model, s, *meshes));
  s.max_overlap_fraction = max_ov;
  s.forces_valid = true;
  if (max_ov > model.spec().max_overlap_fraction) overlap_failure(model, s, max_ov);
}

// zeroed: f and t are already zero (the first half kick cleared them). stale: 1 rebuild,
// 0 lists known fresh, -1 check.
void forces(const Model& model, State& s, MeshWalls* meshes, bool zeroed, int stale) {
  switch (model.rolling()) {
    case RollingModel::kNone:
      forces_impl<NoRolling>(model, s, meshes, zeroed, stale);
      break;
    case RollingModel::kConstantTorque:
      forces_impl<ConstantTorqueRolling>(model, s, meshes, zeroed, stale);
      break;
  }
}

}  // namespace

void compute_forces(const Model& model, State& s, MeshWalls* meshes) {
  forces(model, s, meshes, false, -1);
}

// Kick (v += kick * a, w likewise) then, if dt > 0, drift (x += dt v); returns the largest
// squared displacement since the last neighbour build and flags speed/NaN trouble.
// Raw restrict pointers: through State& the compiler would reload every array's address
// after each store (possible aliasing) and could not vectorise.
static double kick_drift(const Model& model, State& s, double kick, double dt, bool clear,
                         int& bad) {
  const double gx = kick * model.gravity().x(), gy = kick * model.gravity().y(),
               gz = kick * model.gravity().z();
  const double vmax2 = model.max_speed() * model.max_speed();
  const auto n = static_cast<std::ptrdiff_t>(s.n);
  double* __restrict x = s.x.data();
  double* __restrict y = s.y.data();
  double* __restrict z = s.z.data();
  double* __restrict vx = s.vx.data();
  double* __restrict vy = s.vy.data();
  double* __restrict vz = s.vz.data();
  double* __restrict wx = s.wx.data();
  double* __restrict wy = s.wy.data();
  double* __restrict wz = s.wz.data();
  double* __restrict fx = s.fx.data();
  double* __restrict fy = s.fy.data();
  double* __restrict fz = s.fz.data();
  double* __restrict tx = s.tx.data();
  double* __restrict ty = s.ty.data();
  double* __restrict tz = s.tz.data();
  const double* __restrict mass = s.mass.data();
  const double* __restrict inertia = s.inertia.data();
  const double* __restrict rad = s.radius.data();
  const bool have_ref = s.nl.valid && s.nl.x0.size() == s.n;
  const float* __restrict x0 = s.nl.x0.data();
  const float* __restrict y0 = s.nl.y0.data();
  const float* __restrict z0 = s.nl.z0.data();
  double disp2 = 0.0;
  int b = 0;
#pragma omp parallel for simd schedule(static) reduction(max      \
                                                         : disp2) \
    reduction(|                                                   \
              : b) if (n >= kParallelMin)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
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
    if (dt > 0.0) {
      x[i] += dt * vx[i];
      y[i] += dt * vy[i];
      z[i] += dt * vz[i];
      if (have_ref) {
        const double dx = x[i] - static_cast<double>(x0[i]);
        const double dy = y[i] - static_cast<double>(y0[i]);
        const double dz = z[i] - static_cast<double>(z0[i]);
        disp2 = std::max(disp2, dx * dx + dy * dy + dz * dz);
      }
    }
    if (clear) {
      // Clear the accumulators for the next force pass while the lines are in cache.
      fx[i] = fy[i] = fz[i] = 0.0;
      tx[i] = ty[i] = tz[i] = 0.0;
    }
  }
  bad |= b;
  return disp2;
}

// Velocity Verlet (Swope et al. 1982), as LIGGGHTS fix nve/sphere: v += dt/2 a; x += dt v;
// forces at the new x (with the half-step velocity in the damping); v += dt/2 a. The same
// for the angular velocity of the spheres (no orientation is tracked).
void step(const Model& model, State& s, MeshWalls* meshes) { advance(model, s, 1, meshes); }

// Steps k and k+1 share one pass: the closing half kick of k and the opening half kick of
// k+1 are one full kick (leapfrog form of the same scheme), so the particle arrays are
// streamed once per step instead of twice. Velocities are synchronous at the end.
void advance(const Model& model, State& s, std::uint64_t steps, MeshWalls* meshes) {
  advance(model, s, steps, meshes, StepHooks{});
}

void advance(const Model& model, State& s, std::uint64_t steps, MeshWalls* meshes,
             const StepHooks& hooks) {
  if (steps == 0) return;
  if (!s.forces_valid) forces(model, s, meshes, false, -1);
  const double dt = model.dt();
  const double h = 0.5 * dt;
  int bad = 0;
  double disp2 = kick_drift(model, s, h, dt, true, bad);
  for (std::uint64_t k = 0; k < steps; ++k) {
    // Positions are now those of t + dt (diagnostics of the force pass report that time).
    s.time += dt;
    ++s.steps;
    s.forces_valid = false;
    if (hooks.before_forces) hooks.before_forces(k);
    forces(model, s, meshes, true, displacement_exceeds_skin(s.nl, disp2) ? 1 : 0);
    if (hooks.after_forces) hooks.after_forces(k);
    if (k + 1 < steps) {
      disp2 = kick_drift(model, s, dt, dt, true, bad);
    } else {
      kick_drift(model, s, h, 0.0, false, bad);
    }
    if (bad) speed_failure(model, s);
  }
}

}  // namespace tilth::dem
