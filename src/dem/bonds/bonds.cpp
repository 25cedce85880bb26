// The bond force pass: ids -> current indices, ParallelBond::step of every bond in batches
// of 32 (in parallel, into per-bond scratch), then the loads added to the particles in bond
// order.
#include "dem/bonds/bonds.h"

#include <algorithm>
#include <cassert>
#include <utility>

#include "dem/capacity_bytes.h"
#include "dem/clones.h"
#include "dem/state_arrays.h"

namespace tilth::dem {

namespace {

// Keeps the bonds for which keep[b] is non-zero, in order; returns how many went.
std::size_t compact(Bonds& bonds, const std::vector<std::uint8_t>& keep) {
  std::size_t w = 0;
  const std::size_t nb = bonds.size();
  for (std::size_t b = 0; b < nb; ++b) {
    if (!keep[b]) continue;
    if (w != b) {
      bonds.id_a[w] = bonds.id_a[b];
      bonds.id_b[w] = bonds.id_b[b];
      bonds.kind[w] = bonds.kind[b];
      bonds.history[w] = bonds.history[b];
      bonds.ia[w] = bonds.ia[b];
      bonds.ib[w] = bonds.ib[b];
    }
    ++w;
  }
  for (auto* v : {&bonds.id_a, &bonds.id_b, &bonds.ia, &bonds.ib}) v->resize(w);
  bonds.kind.resize(w);
  bonds.history.resize(w);
  bonds.load.resize(w);
  bonds.intact.resize(w);
  return nb - w;
}

// Refreshes the id -> index map and each bond's indices when the state may have been
// re-sorted or changed: a neighbour rebuild (nl.builds), a removal or insertion (n,
// next_id) or another state. Bonds whose particle is gone are dropped (Bonds::lost).
void map_indices(const State& s, Bonds& bonds) {
  if (!bonds.map.refresh(s) && bonds.indices_valid) {
#ifndef NDEBUG
    for (std::size_t b = 0; b < bonds.size(); ++b)
      assert(s.id[bonds.ia[b]] == bonds.id_a[b] && s.id[bonds.ib[b]] == bonds.id_b[b]);
#endif
    return;
  }
  const std::size_t nb = bonds.size();
  bonds.ia.resize(nb);
  bonds.ib.resize(nb);
  bool gone = false;
  for (std::size_t b = 0; b < nb; ++b) {
    bonds.ia[b] = bonds.map[bonds.id_a[b]];
    bonds.ib[b] = bonds.map[bonds.id_b[b]];
    bonds.intact[b] = bonds.ia[b] != kNone && bonds.ib[b] != kNone ? 1 : 0;
    gone |= bonds.intact[b] == 0;
  }
  if (gone) bonds.lost += compact(bonds, bonds.intact);
  bonds.indices_valid = true;
}

// The particle arrays and the bond arrays of the vectorised update loop (through State&
// and Bonds& the compiler would assume aliasing between what it reads and writes).
struct BondArrays {
  StateArrays p;
  const std::uint32_t *ia, *ib;
  const std::uint16_t* kind;
  BondHistory* history;
  BondLoad* load;
  std::uint8_t* intact;
  Periodic per;
  BondArrays(State& s, Bonds& b)
      : p(s),
        ia(b.ia.data()),
        ib(b.ib.data()),
        kind(b.kind.data()),
        history(b.history.data()),
        load(b.load.data()),
        intact(b.intact.data()),
        per(s.nl.periodic) {}
};

// Bonds are updated in batches of kBatch: gathered into plain arrays, updated by one loop
// without branches over them (it vectorises: contiguous inputs, no pointers into records),
// written back.
constexpr int kBatch = 32;

struct BondBatch {
  double dx[kBatch], dy[kBatch], dz[kBatch];              // m, x_b - x_a
  double vax[kBatch], vay[kBatch], vaz[kBatch];           // m/s
  double vbx[kBatch], vby[kBatch], vbz[kBatch];           // m/s
  double wax[kBatch], way[kBatch], waz[kBatch];           // rad/s
  double wbx[kBatch], wby[kBatch], wbz[kBatch];           // rad/s
  double ra[kBatch], rb[kBatch];                          // m
  double ma[kBatch], mb[kBatch], ia[kBatch], ib[kBatch];  // kg, kg m^2 (damped only)
  double fn[kBatch], mn[kBatch];                          // history in/out
  double ftx[kBatch], fty[kBatch], ftz[kBatch];
  double mtx[kBatch], mty[kBatch], mtz[kBatch];
  double nx[kBatch], ny[kBatch], nz[kBatch];
  double fx[kBatch], fy[kBatch], fz[kBatch];     // N, load out
  double tax[kBatch], tay[kBatch], taz[kBatch];  // N m
  double tbx[kBatch], tby[kBatch], tbz[kBatch];
  std::uint8_t ok[kBatch];
};

// ParallelBond::step of the bonds [b0, b0 + count), count <= kBatch. Uniform: one kind of
// bond, its constants not looked up per bond.
template <bool Damped, bool Uniform>
[[gnu::always_inline]] inline void update_batch(const BondArrays& a, const BondConstants* kc,
                                                double dt, std::ptrdiff_t b0, int count,
                                                BondBatch& __restrict t) {
  using bond_detail::V3;
  for (int k = 0; k < count; ++k) {
    const std::uint32_t i = a.ia[b0 + k], j = a.ib[b0 + k];
    t.dx[k] = a.p.x[j] - a.p.x[i];
    t.dy[k] = a.per.dy_near(a.p.y[j] - a.p.y[i]);
    t.dz[k] = a.p.z[j] - a.p.z[i];
    t.vax[k] = a.p.vx[i];
    t.vay[k] = a.p.vy[i];
    t.vaz[k] = a.p.vz[i];
    t.vbx[k] = a.p.vx[j];
    t.vby[k] = a.p.vy[j];
    t.vbz[k] = a.p.vz[j];
    t.wax[k] = a.p.wx[i];
    t.way[k] = a.p.wy[i];
    t.waz[k] = a.p.wz[i];
    t.wbx[k] = a.p.wx[j];
    t.wby[k] = a.p.wy[j];
    t.wbz[k] = a.p.wz[j];
    t.ra[k] = a.p.rad[i];
    t.rb[k] = a.p.rad[j];
    if constexpr (Damped) {
      t.ma[k] = a.p.mass[i];
      t.mb[k] = a.p.mass[j];
      t.ia[k] = a.p.inertia[i];
      t.ib[k] = a.p.inertia[j];
    }
    const BondHistory& h = a.history[b0 + k];
    t.fn[k] = h.fn;
    t.mn[k] = h.mn;
    t.ftx[k] = h.ft[0];
    t.fty[k] = h.ft[1];
    t.ftz[k] = h.ft[2];
    t.mtx[k] = h.mt[0];
    t.mty[k] = h.mt[1];
    t.mtz[k] = h.mt[2];
    t.nx[k] = h.n[0];
    t.ny[k] = h.n[1];
    t.nz[k] = h.n[2];
  }
  // No `omp simd` here: with it GCC 12 keeps the law's locals in per-lane arrays and gives up;
  // without it this loop is vectorised (-fopt-info-vec), 2 or 4 bonds at a time.
  for (int k = 0; k < count; ++k) {
    const BondConstants& p = Uniform ? kc[0] : kc[a.kind[b0 + k]];
    BondSprings h{t.fn[k],
                  {t.ftx[k], t.fty[k], t.ftz[k]},
                  t.mn[k],
                  {t.mtx[k], t.mty[k], t.mtz[k]},
                  {t.nx[k], t.ny[k], t.nz[k]}};
    V3 f, ta, tb;
    t.ok[k] =
        ParallelBond::step<Damped>(p, {t.dx[k], t.dy[k], t.dz[k]}, {t.vax[k], t.vay[k], t.vaz[k]},
                                   {t.vbx[k], t.vby[k], t.vbz[k]}, {t.wax[k], t.way[k], t.waz[k]},
                                   {t.wbx[k], t.wby[k], t.wbz[k]}, t.ra[k], t.rb[k],
                                   Damped ? t.ma[k] : 0.0, Damped ? t.mb[k] : 0.0,
                                   Damped ? t.ia[k] : 0.0, Damped ? t.ib[k] : 0.0, dt, h, f, ta, tb)
            ? 1
            : 0;
    t.fn[k] = h.fn;
    t.mn[k] = h.mn;
    t.ftx[k] = h.ft.x;
    t.fty[k] = h.ft.y;
    t.ftz[k] = h.ft.z;
    t.mtx[k] = h.mt.x;
    t.mty[k] = h.mt.y;
    t.mtz[k] = h.mt.z;
    t.nx[k] = h.n.x;
    t.ny[k] = h.n.y;
    t.nz[k] = h.n.z;
    t.fx[k] = f.x;
    t.fy[k] = f.y;
    t.fz[k] = f.z;
    t.tax[k] = ta.x;
    t.tay[k] = ta.y;
    t.taz[k] = ta.z;
    t.tbx[k] = tb.x;
    t.tby[k] = tb.y;
    t.tbz[k] = tb.z;
  }
  for (int k = 0; k < count; ++k) {
    BondHistory& h = a.history[b0 + k];
    h.fn = t.fn[k];
    h.mn = t.mn[k];
    h.ft[0] = t.ftx[k];
    h.ft[1] = t.fty[k];
    h.ft[2] = t.ftz[k];
    h.mt[0] = t.mtx[k];
    h.mt[1] = t.mty[k];
    h.mt[2] = t.mtz[k];
    h.n[0] = t.nx[k];
    h.n[1] = t.ny[k];
    h.n[2] = t.nz[k];
    BondLoad& l = a.load[b0 + k];
    l.f[0] = t.fx[k];
    l.f[1] = t.fy[k];
    l.f[2] = t.fz[k];
    l.ta[0] = t.tax[k];
    l.ta[1] = t.tay[k];
    l.ta[2] = t.taz[k];
    l.tb[0] = t.tbx[k];
    l.tb[1] = t.tby[k];
    l.tb[2] = t.tbz[k];
    a.intact[b0 + k] = t.ok[k];
  }
}

// The bonds [b0, b1) in batches.
TILTH_DEM_CLONES void update_range(const BondArrays& a, const BondConstants* kc, bool damped,
                                   bool uniform, double dt, std::ptrdiff_t b0, std::ptrdiff_t b1) {
  BondBatch t;
  for (std::ptrdiff_t b = b0; b < b1; b += kBatch) {
    const int count = static_cast<int>(std::min<std::ptrdiff_t>(kBatch, b1 - b));
    if (damped && uniform)
      update_batch<true, true>(a, kc, dt, b, count, t);
    else if (damped)
      update_batch<true, false>(a, kc, dt, b, count, t);
    else if (uniform)
      update_batch<false, true>(a, kc, dt, b, count, t);
    else
      update_batch<false, false>(a, kc, dt, b, count, t);
  }
}

inline BondKinematics kinematics(const State& s, std::uint32_t a, std::uint32_t b) {
  BondKinematics k;
  k.d[0] = s.x[b] - s.x[a];
  k.d[1] = s.nl.periodic.dy(s.y[b] - s.y[a]);
  k.d[2] = s.z[b] - s.z[a];
  k.va[0] = s.vx[a];
  k.va[1] = s.vy[a];
  k.va[2] = s.vz[a];
  k.vb[0] = s.vx[b];
  k.vb[1] = s.vy[b];
  k.vb[2] = s.vz[b];
  k.wa[0] = s.wx[a];
  k.wa[1] = s.wy[a];
  k.wa[2] = s.wz[a];
  k.wb[0] = s.wx[b];
  k.wb[1] = s.wy[b];
  k.wb[2] = s.wz[b];
  k.ra = s.radius[a];
  k.rb = s.radius[b];
  k.ma = s.mass[a];
  k.mb = s.mass[b];
  k.ia = s.inertia[a];
  k.ib = s.inertia[b];
  return k;
}

// Adds the loads of the intact bonds to the particles, in bond order (serial: the sums are
// the same whatever the thread count of the pass that computed the loads).
void scatter(State& s, const Bonds& bonds) {
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    if (!bonds.intact[b]) continue;
    const BondLoad& l = bonds.load[b];
    const std::uint32_t i = bonds.ia[b], j = bonds.ib[b];
    s.fx[i] -= l.f[0];
    s.fy[i] -= l.f[1];
    s.fz[i] -= l.f[2];
    s.fx[j] += l.f[0];
    s.fy[j] += l.f[1];
    s.fz[j] += l.f[2];
    s.tx[i] += l.ta[0];
    s.ty[i] += l.ta[1];
    s.tz[i] += l.ta[2];
    s.tx[j] += l.tb[0];
    s.ty[j] += l.tb[1];
    s.tz[j] += l.tb[2];
  }
}

}  // namespace

std::size_t Bonds::bytes() const {
  return capacity_bytes(params) + capacity_bytes(constants) + capacity_bytes(id_a) +
         capacity_bytes(id_b) + capacity_bytes(kind) + capacity_bytes(history) +
         capacity_bytes(ia) + capacity_bytes(ib) + map.bytes() + capacity_bytes(load) +
         capacity_bytes(intact);
}

double Bonds::energy() const {
  double e = 0.0;
  for (std::size_t b = 0; b < size(); ++b) e += ParallelBond::energy(params[kind[b]], history[b]);
  return e;
}

std::size_t Bonds::find(std::uint32_t a, std::uint32_t b) const {
  if (a > b) std::swap(a, b);
  for (std::size_t k = 0; k < size(); ++k)
    if (id_a[k] == a && id_b[k] == b) return k;
  return size();
}

void add_bond_forces(const Model& model, State& state, Bonds& bonds) {
  map_indices(state, bonds);
  const auto nb = static_cast<std::ptrdiff_t>(bonds.size());
  const double dt = model.dt();
  const BondArrays arrays(state, bonds);
  bool damped = false;
  for (const BondConstants& c : bonds.constants) damped |= c.damping > 0.0;
  const bool uniform = bonds.constants.size() == 1;
  // Each bond writes only its own history and scratch: no conflicts, any thread count.
  // Chunks of whole cache lines of bonds per thread.
  constexpr std::ptrdiff_t kChunk = 256;
  const std::ptrdiff_t chunks = (nb + kChunk - 1) / kChunk;
#pragma omp parallel for schedule(static) if (nb >= \
                                              static_cast <std::ptrdiff_t>(bonds.parallel_min))
  for (std::ptrdiff_t q = 0; q < chunks; ++q)
    update_range(arrays, bonds.constants.data(), damped, uniform, dt, q * kChunk,
                 std::min(nb, (q + 1) * kChunk));
  scatter(state, bonds);
  std::size_t broke = 0;
  for (std::ptrdiff_t b = 0; b < nb; ++b)
    broke += bonds.intact[static_cast<std::size_t>(b)] ? 0 : 1;
  if (broke > 0) bonds.broken += compact(bonds, bonds.intact);
}

void apply_bond_forces(State& state, Bonds& bonds) {
  map_indices(state, bonds);
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    ParallelBond::load(kinematics(state, bonds.ia[b], bonds.ib[b]), bonds.history[b],
                       bonds.load[b]);
    bonds.intact[b] = 1;
  }
  scatter(state, bonds);
}

void advance_bonded(const Model& model, State& state, Bonds& bonds, std::uint64_t steps,
                    MeshWalls* meshes, const StepHooks& hooks) {
  if (steps == 0) return;
  // advance() would make this first force pass itself, but without the bonds.
  if (!state.forces_valid) {
    compute_forces(model, state, meshes);
    apply_bond_forces(state, bonds);
  }
  StepHooks h;
  h.before_forces = hooks.before_forces;
  h.after_forces = [&](std::uint64_t k) {
    add_bond_forces(model, state, bonds);
    if (hooks.after_forces) hooks.after_forces(k);
  };
  advance(model, state, steps, meshes, h);
}

}  // namespace tilth::dem
