// Rayleigh and Hertz time-step estimates (see timestep.h).
#include "dem/timestep.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"

namespace tilth::dem {

double rayleigh_time(const Material& m, double radius) {
  return std::numbers::pi * radius * std::sqrt(m.density / m.shear_modulus) /
         (0.1631 * m.poisson + 0.8766);
}

double hertz_peak_overlap(double e_star, double r_star, double m_star, double v) {
  return std::pow(15.0 * m_star * v * v / (16.0 * e_star * std::sqrt(r_star)), 0.4);
}

WeightOverlap weight_overlap(const Model& model, const State& s, std::size_t a, std::size_t b) {
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.n; ++i) top = std::max(top, s.z[i] + s.radius[i]);
  const double ra = s.radius[a], rb = s.radius[b];
  WeightOverlap w;
  w.column = std::max(0.0, top - std::max(s.z[a], s.z[b])) / (ra + rb);
  w.weight = w.column * 0.5 * (s.mass[a] + s.mass[b]) * model.gravity().norm();
  w.e_star = model.pair(s.material[a], s.material[b]).e_star;
  const double delta =
      std::pow(3.0 * w.weight / (4.0 * w.e_star * std::sqrt(ra * rb / (ra + rb))), 2.0 / 3.0);
  w.fraction = delta / (ra + rb);
  return w;
}

double hertz_contact_time(double e_star, double r_star, double m_star, double v) {
  return 2.868 * std::pow(m_star * m_star / (r_star * e_star * e_star * v), 0.2);
}

std::string StepEstimate::describe() const {
  return fmt::format(
      "Rayleigh time {:.4g} s, Hertz contact time {:.4g} s (impact at {:.3g} m/s), "
      "dt auto {:.4g} s ({} T_R), largest stable dt {:.4g} s",
      rayleigh_time, hertz_time, speed, auto_dt, kAutoDtFraction, stable_dt);
}

StepEstimate estimate_time_step(const Model& model, std::span<const ParticleKind> kinds,
                                double v_char) {
  StepEstimate e;
  if (!(v_char > 0.0))
    v_char =
        std::sqrt(2.0 * model.gravity().norm() * (model.domain().hi.z() - model.domain().lo.z())) +
        1.0;
  e.speed = v_char;
  e.rayleigh_time = std::numeric_limits<double>::infinity();
  e.hertz_time = std::numeric_limits<double>::infinity();
  for (const ParticleKind& a : kinds) {
    const Material& ma = model.materials()[static_cast<std::size_t>(a.material)];
    e.rayleigh_time = std::min(e.rayleigh_time, rayleigh_time(ma, a.radius));
    const double m_a = ma.density * 4.0 / 3.0 * std::numbers::pi * std::pow(a.radius, 3);
    for (const ParticleKind& b : kinds) {
      const Material& mb = model.materials()[static_cast<std::size_t>(b.material)];
      const double m_b = mb.density * 4.0 / 3.0 * std::numbers::pi * std::pow(b.radius, 3);
      const double rs = a.radius * b.radius / (a.radius + b.radius);
      const double ms = m_a * m_b / (m_a + m_b);
      e.hertz_time =
          std::min(e.hertz_time,
                   hertz_contact_time(model.pair(a.material, b.material).e_star, rs, ms, v_char));
    }
    for (const PlaneWall& p : model.planes())
      e.hertz_time = std::min(
          e.hertz_time,
          hertz_contact_time(model.pair(a.material, p.material).e_star, a.radius, m_a, v_char));
  }
  e.auto_dt = kAutoDtFraction * e.rayleigh_time;
  e.stable_dt = std::min(kRayleighLimit * e.rayleigh_time, kHertzLimit * e.hertz_time);
  return e;
}

StepEstimate estimate_time_step(const Model& model, const State& s, double v_char) {
  std::vector<ParticleKind> kinds;
  for (std::size_t i = 0; i < s.n; ++i) {
    auto it = std::find_if(kinds.begin(), kinds.end(),
                           [&](const ParticleKind& k) { return k.material == s.material[i]; });
    if (it == kinds.end())
      kinds.push_back({s.material[i], s.radius[i]});
    else
      it->radius = std::min(it->radius, s.radius[i]);
  }
  return estimate_time_step(model, kinds, v_char);
}

void check_time_step(const Model& model, std::span<const ParticleKind> kinds, double v_char) {
  const StepEstimate e = estimate_time_step(model, kinds, v_char);
  if (model.dt() > model.spec().dt_safety * e.stable_dt)
    throw InputError({}, fmt::format("dem: time step {:.4g} s is above the stable range: {}; "
                                     "use dt <= {:.4g} s (or dt: auto)",
                                     model.dt(), e.describe(), e.stable_dt));
}

}  // namespace tilth::dem
