// Particle insertion and whole-state measures of dem::State.
#include "dem/state.h"
#include "dem/capacity_bytes.h"

#include <limits>
#include <numbers>
#include <stdexcept>

namespace tilth::dem {

std::uint32_t State::add_sphere(const Vec3& pos, double r, double density, int mat, const Vec3& vel,
                                const Vec3& omega) {
  // Why here: a state past the limit could not be read back from its checkpoint.
  if (next_id >= kMaxParticleIds)
    throw std::runtime_error("more than 268 million particles made in one run: tilth's limit");
  const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  x.push_back(pos.x());
  y.push_back(pos.y());
  z.push_back(pos.z());
  vx.push_back(vel.x());
  vy.push_back(vel.y());
  vz.push_back(vel.z());
  wx.push_back(omega.x());
  wy.push_back(omega.y());
  wz.push_back(omega.z());
  fx.push_back(0.0);
  fy.push_back(0.0);
  fz.push_back(0.0);
  tx.push_back(0.0);
  ty.push_back(0.0);
  tz.push_back(0.0);
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(0.4 * m * r * r);
  material.push_back(static_cast<std::uint16_t>(mat));
  id.push_back(next_id);
  if (!body.empty()) body.push_back(kNone);
  // The liquid module fills in a new particle's content (it knows the model).
  for (auto* v : optional_fields()) {
    v->push_back(std::numeric_limits<double>::quiet_NaN());
    liquid_unset = true;
  }
  ++n;
  // The list stays valid for the particles it holds (a new one only appends): the next
  // step rebuilds it and keeps their contact history.
  nl.rebuild_requested = true;
  // The forces stay valid: a particle made where it touches nothing (sources) has no
  // contact force. Dropping them would make the next step recompute the pass at the old
  // positions, advancing every contact spring twice in that step.
  return next_id++;
}

void State::reserve(std::size_t count) {
  for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &radius,
                  &mass, &inertia})
    v->reserve(count);
  material.reserve(count);
  id.reserve(count);
  if (!body.empty()) body.reserve(count);
  for (auto* v : optional_fields()) v->reserve(count);
}

std::vector<std::vector<double>*> State::optional_fields() {
  std::vector<std::vector<double>*> f;
  if (!liquid.empty() || !liquid_initial.empty()) {
    f.push_back(&liquid);
    f.push_back(&liquid_initial);
  }
  return f;
}

std::vector<const std::vector<double>*> State::optional_fields() const {
  std::vector<const std::vector<double>*> f;
  if (!liquid.empty() || !liquid_initial.empty()) {
    f.push_back(&liquid);
    f.push_back(&liquid_initial);
  }
  return f;
}

State::Memory State::memory() const {
  Memory m;
  for (const auto* v : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz,
                        &radius, &mass, &inertia})
    m.particles += capacity_bytes(*v);
  m.particles += capacity_bytes(material) + capacity_bytes(id);
  for (const auto* v : {&nl.spring, &nl.wsx, &nl.wsy, &nl.wsz, &nl.scratch})
    m.neighbours += capacity_bytes(*v);
  m.neighbours += capacity_bytes(nl.wall_w);
  for (const auto* v : {&nl.row_start, &nl.nbr, &nl.slab_start, &nl.wall_p, &nl.cell_of,
                        &nl.cell_start, &nl.order, &nl.index_of_id, &nl.saved_a, &nl.saved_b})
    m.neighbours += capacity_bytes(*v);
  m.neighbours += capacity_bytes(nl.x0) + capacity_bytes(nl.y0) + capacity_bytes(nl.z0) +
                  capacity_bytes(nl.saved_s);
  // The optional per-particle fields: the liquid's (today the only ones).
  for (const auto* v : optional_fields()) m.liquid += capacity_bytes(*v);
  m.clumps = capacity_bytes(body) + clumps.bytes();
  return m;
}

std::size_t State::bytes() const { return memory().total(); }

double State::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (!is_member(i))
      e += 0.5 * mass[i] * (vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i]) +
           0.5 * inertia[i] * (wx[i] * wx[i] + wy[i] * wy[i] + wz[i] * wz[i]);
  // Rigid body: 1/2 M v^2 + 1/2 sum_k pi_k^2 / I_k, pi = R^T L (body frame).
  for (std::size_t c = 0; c < clumps.size(); ++c) {
    const Vec3 pi = clumps.q[c].conjugate() * clumps.L[c];
    e += 0.5 * clumps.mass[c] * clumps.v[c].squaredNorm() +
         0.5 * pi.cwiseProduct(pi).cwiseQuotient(clumps.inertia[c]).sum();
  }
  return e;
}

Vec3 State::momentum() const {
  Vec3 p = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i)
    if (!is_member(i)) p += mass[i] * Vec3(vx[i], vy[i], vz[i]);
  for (std::size_t c = 0; c < clumps.size(); ++c) p += clumps.mass[c] * clumps.v[c];
  return p;
}

std::string State::clump_inconsistency() {
  Clumps& c = clumps;
  if (body.empty()) return c.size() == 0 ? "" : "clumps without members";
  c.map.refresh(*this);
  std::size_t members = 0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (c.id[k] >= c.next_id) return "a clump id beyond next_id";
    for (std::uint32_t m = 0; m < c.members[k]; ++m) {
      const std::uint32_t i = c.map[c.first[k] + m];
      if (i == kNone || body[i] != c.id[k])
        return "clump " + std::to_string(c.id[k]) + " misses member " + std::to_string(m);
    }
    members += c.members[k];
  }
  std::size_t tagged = 0;
  for (std::size_t i = 0; i < n; ++i) tagged += body[i] != kNone ? 1 : 0;
  return tagged == members ? "" : "clump members without their clump";
}

}  // namespace tilth::dem
