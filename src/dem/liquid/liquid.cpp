// The liquid-transfer model of SPEC M1 (see liquid.h); the scheme is explained in
// docs/physics.md, "Liquid".
#include "dem/liquid/liquid.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace tilth::dem {

namespace {

// One exchange of this step: `dm` (kg) from `giver` to `receiver`, before the limits.
struct Transfer {
  std::uint32_t giver, receiver;
  double dm;
};

// Per-particle sums of the step, kept between calls so a step does not allocate; only the
// entries the step's transfers touch are used and reset.
struct Scratch {
  std::vector<Transfer> all;
  std::vector<std::vector<Transfer>> per_thread;
  std::vector<double> factor;       // -, limit factor of each transfer
  std::vector<double> out, in;      // kg, asked from / offered to each particle
  std::vector<std::uint32_t> best;  // receiver of each droplet's largest transfer
  std::vector<double> best_dm;      // kg, that transfer
  std::vector<double> mass_before;  // kg, each droplet's mass before the step's exchanges
};

Scratch& scratch() {
  static Scratch s;
  return s;
}

// Radius of a liquid particle of mass m (it shrinks as it is absorbed; constant density).
double liquid_radius(double m, double density) {
  return std::cbrt(3.0 * m / (4.0 * std::numbers::pi * density));
}

// Moves dm of liquid from g to r. The mass moves with the liquid at g's velocity, so the
// receiver's velocity is the mass-weighted mean (linear momentum is conserved exactly).
void move_liquid(State& s, std::uint32_t g, std::uint32_t r, double dm) {
  const double mr = s.mass[r] + dm;
  s.vx[r] = (s.mass[r] * s.vx[r] + dm * s.vx[g]) / mr;
  s.vy[r] = (s.mass[r] * s.vy[r] + dm * s.vy[g]) / mr;
  s.vz[r] = (s.mass[r] * s.vz[r] + dm * s.vz[g]) / mr;
  s.mass[r] = mr;
  s.liquid[r] += dm;
  s.mass[g] -= dm;
  s.liquid[g] -= dm;
}

}  // namespace

void init_liquid(const Model& model, State& s) {
  const auto& l = model.spec().liquid;
  if (!l) return;
  const double unset = std::numeric_limits<double>::quiet_NaN();
  if (s.liquid.size() != s.n) {
    s.liquid.assign(s.n, unset);
    s.liquid_initial.assign(s.n, unset);
  }
  for (std::size_t i = 0; i < s.n; ++i) {
    if (!std::isnan(s.liquid[i])) continue;
    s.liquid[i] = initial_liquid(model, s, i);
    s.liquid_initial[i] = s.liquid[i];
  }
  s.liquid_unset = false;
}

void exchange_liquid(const Model& model, State& s) {
  const LiquidSpec& l = *model.spec().liquid;
  if (s.liquid.size() != s.n || s.liquid_unset) init_liquid(model, s);
  const NeighbourList& nl = s.nl;
  const auto lm = static_cast<std::uint16_t>(l.material);
  const double ka = model.dt() / l.absorption_time;  // share of a droplet absorbed per step
  const double kc = model.dt() / l.conduction_time;
  Scratch& sc = scratch();
  const auto n = static_cast<std::ptrdiff_t>(s.n);
  const int nt = n >= 4096 ? std::max(1, omp_get_max_threads()) : 1;
  sc.per_thread.resize(static_cast<std::size_t>(nt));
  // Find the exchanges: contiguous row ranges per thread, joined in thread order, give the
  // serial row order for any thread count (the results do not depend on it).
#pragma omp parallel num_threads(nt) if (nt > 1)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nth = static_cast<std::ptrdiff_t>(omp_get_num_threads());
    std::vector<Transfer>& mine = sc.per_thread[t];
    mine.clear();
    const std::ptrdiff_t i0 = n * static_cast<std::ptrdiff_t>(t) / nth;
    const std::ptrdiff_t i1 = n * (static_cast<std::ptrdiff_t>(t) + 1) / nth;
    for (std::ptrdiff_t ii = i0; ii < i1; ++ii) {
      const auto i = static_cast<std::uint32_t>(ii);
      for (std::uint32_t p = nl.row_start[i]; p < nl.row_start[i + 1]; ++p) {
        const std::uint32_t j = nl.nbr[p];
        const bool li = s.material[i] == lm, lj = s.material[j] == lm;
        if (li && lj) continue;
        const double dx = s.x[j] - s.x[i], dy = s.nl.periodic.dy(s.y[j] - s.y[i]);
        const double dz = s.z[j] - s.z[i];
        const double rs = s.radius[i] + s.radius[j];
        // Contact is detected on the solid cores (the film does not widen them).
        if (dx * dx + dy * dy + dz * dz >= rs * rs) continue;
        if (li || lj) {
          // Absorption: dm = m_liquid_initial dt / t_a per step (SPEC M1).
          const std::uint32_t g = li ? i : j, r = li ? j : i;
          if (s.liquid[g] > 0.0) mine.push_back({g, r, s.liquid_initial[g] * ka});
          continue;
        }
        // Conduction from the wetter to the drier: dm = d_omega m_total dt / t_c.
        const double wi = s.liquid[i] / s.mass[i], wj = s.liquid[j] / s.mass[j];
        if (std::abs(wi - wj) <= l.min_gradient) continue;
        const std::uint32_t g = wi > wj ? i : j, r = wi > wj ? j : i;
        mine.push_back({g, r, std::abs(wi - wj) * s.mass[g] * kc});
      }
    }
  }
  sc.all.clear();
  for (const auto& v : sc.per_thread) sc.all.insert(sc.all.end(), v.begin(), v.end());
  if (sc.all.empty()) return;

  // Limits: no giver gives more than it holds, and a droplet not below min_volume_fraction
  // of its initial liquid (it is spent there, below); no receiver goes above saturation.
  // Each exchange is scaled by the tighter of its two particles' factors, so both hold.
  // Why the droplet floor: a droplet shrunk further (say next to a saturated solid) has a
  // contact time too short for the step.
  sc.out.resize(s.n, 0.0);
  sc.in.resize(s.n, 0.0);
  sc.best.resize(s.n, kNone);
  sc.best_dm.resize(s.n, 0.0);
  sc.mass_before.resize(s.n, 0.0);
  for (const Transfer& t : sc.all) {
    sc.out[t.giver] += t.dm;
    sc.in[t.receiver] += t.dm;
  }
  auto capacity = [&](std::uint32_t r) { return saturation_room(l, s, r); };
  sc.factor.resize(sc.all.size());
  for (std::size_t k = 0; k < sc.all.size(); ++k) {
    const Transfer& t = sc.all[k];
    const double floor =
        s.material[t.giver] == lm ? l.min_volume_fraction * s.liquid_initial[t.giver] : 0.0;
    const double fg = std::min(1.0, std::max(0.0, s.liquid[t.giver] - floor) / sc.out[t.giver]);
    const double fr = std::min(1.0, capacity(t.receiver) / sc.in[t.receiver]);
    sc.factor[k] = std::min(fg, fr);
  }
  for (std::size_t k = 0; k < sc.all.size(); ++k) {
    const Transfer& t = sc.all[k];
    const double dm = t.dm * sc.factor[k];
    if (s.material[t.giver] == lm && sc.best[t.giver] == kNone)
      sc.mass_before[t.giver] = s.mass[t.giver];
    if (dm > 0.0) move_liquid(s, t.giver, t.receiver, dm);
    // The receiver of a droplet's largest exchange gets its rest when it is spent.
    if (s.material[t.giver] == lm && (sc.best[t.giver] == kNone || dm > sc.best_dm[t.giver])) {
      sc.best[t.giver] = t.receiver;
      sc.best_dm[t.giver] = dm;
    }
  }

  // Droplets below min_volume_fraction of their initial volume give their rest to the
  // solid they touch (if it has room) and are spent: removed by the next rebuild.
  const double density = model.materials()[l.material].density;
  bool any_spent = false;
  for (const Transfer& t : sc.all) {
    const std::uint32_t g = t.giver;
    if (s.material[g] != lm || sc.best[g] == kNone) continue;
    const std::uint32_t r = sc.best[g];
    sc.best[g] = kNone;  // each droplet once
    sc.best_dm[g] = 0.0;
    // At the floor (to round-off): spent, when the solid has room for the rest.
    const double floor = l.min_volume_fraction * s.liquid_initial[g];
    if (s.liquid[g] <= floor * (1.0 + 1e-12) && s.liquid[g] <= capacity(r)) {
      // Why the ghost keeps a mass (the one it had before this step): it exerts no more
      // force (it is removed before the next force pass) but is still kicked once; its
      // liquid, the conserved quantity, is now 0 exactly.
      move_liquid(s, g, r, s.liquid[g]);
      s.mass[g] = sc.mass_before[g];
      s.liquid[g] = 0.0;
      any_spent = true;
    } else if (s.liquid[g] > 0.0) {
      s.radius[g] = liquid_radius(s.mass[g], density);
    }
  }
  // New masses: inertia of solid spheres of the new mass (solids keep their radius).
  for (const Transfer& t : sc.all)
    for (std::uint32_t k : {t.giver, t.receiver}) {
      s.inertia[k] = 0.4 * s.mass[k] * s.radius[k] * s.radius[k];
      sc.out[k] = sc.in[k] = 0.0;
    }
  if (any_spent) s.nl.rebuild_requested = true;
}

LiquidTotals liquid_totals(const Model& model, const State& s) {
  LiquidTotals t;
  t.removed = s.removed_liquid;
  const auto& l = model.spec().liquid;
  if (!l || s.liquid.size() != s.n) return t;
  for (std::size_t i = 0; i < s.n; ++i) {
    if (std::isnan(s.liquid[i])) continue;
    if (s.material[i] == l->material) {
      t.in_flight += s.liquid[i];
    } else {
      t.in_solids += s.liquid[i];
      t.absorbed += s.liquid[i] - s.liquid_initial[i];
    }
  }
  return t;
}

}  // namespace tilth::dem
