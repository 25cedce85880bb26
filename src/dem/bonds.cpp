// The bond force pass: ids -> current indices, one ParallelBond::update per bond (in
// parallel, into per-bond scratch), then the loads added to the particles in bond order.
#include "dem/bonds.h"

#include <cassert>
#include <utility>

namespace tilth::dem {

namespace {

template <class V>
std::size_t cap(const V& v) {
  return v.capacity() * sizeof(typename V::value_type);
}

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

inline BondKinematics kinematics(const State& s, std::uint32_t a, std::uint32_t b) {
  BondKinematics k;
  k.d[0] = s.x[b] - s.x[a];
  k.d[1] = s.y[b] - s.y[a];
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
  return cap(params) + cap(constants) + cap(id_a) + cap(id_b) + cap(kind) + cap(history) + cap(ia) +
         cap(ib) + map.bytes() + cap(load) + cap(intact);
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
  const State& s = state;
  // Each bond writes only its own history and scratch: no conflicts, any thread count.
#pragma omp parallel for schedule(static) if (nb >= \
                                              static_cast <std::ptrdiff_t>(bonds.parallel_min))
  for (std::ptrdiff_t b = 0; b < nb; ++b) {
    const auto k = static_cast<std::size_t>(b);
    const BondKinematics kin = kinematics(s, bonds.ia[k], bonds.ib[k]);
    bonds.intact[k] = ParallelBond::update(bonds.constants[bonds.kind[k]], kin, dt,
                                           bonds.history[k], bonds.load[k])
                          ? 1
                          : 0;
  }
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
