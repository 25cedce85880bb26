#include "dem/clamps/clamp.h"

#include <stdexcept>

#include <fmt/format.h>

namespace tilth::dem {

std::size_t Clamp::grip(const State& s, const Box& region, const BodyMotion& body) {
  ids_.clear();
  local_.clear();
  mass_ = 0.0;
  const Iso3 to_body = body.pose.inverse();
  for (std::size_t i = 0; i < s.n; ++i) {
    if (!region.contains(s.x[i], s.y[i], s.z[i])) continue;
    if (s.is_member(i))
      throw std::invalid_argument(fmt::format(
          "particle {} at ({:.4f}, {:.4f}, {:.4f}) m is a member of a clump: a clump is a rigid "
          "body of its own and cannot be held",
          s.id[i], s.x[i], s.y[i], s.z[i]));
    ids_.push_back(s.id[i]);
    local_.push_back(to_body * Vec3(s.x[i], s.y[i], s.z[i]));
    mass_ += s.mass[i];
  }
  map_ = IdIndexMap{};
  return ids_.size();
}

void Clamp::refresh_indices(const State& s) {
  if (!map_.refresh(s) && index_.size() == ids_.size()) return;
  index_.resize(ids_.size());
  missing_ = 0;
  for (std::size_t k = 0; k < ids_.size(); ++k) {
    index_[k] = map_[ids_[k]];
    if (index_[k] == IdIndexMap::kMissing) ++missing_;
  }
}

void Clamp::hold(State& s, const BodyMotion& body) {
  refresh_indices(s);
  // Why a rebuild check here: the lists' displacement test saw the kick's drift, not where
  // the body has put its particles since.
  const double limit2 = 0.25 * s.nl.skin * s.nl.skin;
  for (std::size_t k = 0; k < ids_.size(); ++k) {
    const std::uint32_t i = index_[k];
    if (i == IdIndexMap::kMissing) continue;
    const Vec3 p = body.pose * local_[k];
    const Vec3 v = body.v + body.w.cross(p - body.com);
    s.x[i] = p.x();
    s.y[i] = p.y();
    s.z[i] = p.z();
    s.vx[i] = v.x();
    s.vy[i] = v.y();
    s.vz[i] = v.z();
    s.wx[i] = body.w.x();
    s.wy[i] = body.w.y();
    s.wz[i] = body.w.z();
    if (s.nl.valid && i < s.nl.x0.size()) {
      const double dx = p.x() - s.nl.x0[i], dy = p.y() - s.nl.y0[i], dz = p.z() - s.nl.z0[i];
      if (dx * dx + dy * dy + dz * dz > limit2) s.nl.rebuild_requested = true;
    }
  }
}

Wrench Clamp::take_loads(State& s, const Vec3& gravity, const Vec3& point) {
  refresh_indices(s);
  WrenchAccumulator acc(point);
  for (std::size_t k = 0; k < ids_.size(); ++k) {
    const std::uint32_t i = index_[k];
    if (i == IdIndexMap::kMissing) continue;
    const Vec3 weight = s.mass[i] * gravity;
    acc.add_force(Vec3(s.x[i], s.y[i], s.z[i]), Vec3(s.fx[i], s.fy[i], s.fz[i]) + weight);
    acc.add_couple(Vec3(s.tx[i], s.ty[i], s.tz[i]));
    // The kick adds dt (f / m + g): with f = -m g the velocity stays the body's.
    s.fx[i] = -weight.x();
    s.fy[i] = -weight.y();
    s.fz[i] = -weight.z();
    s.tx[i] = s.ty[i] = s.tz[i] = 0.0;
  }
  return acc.wrench();
}

void Clamp::write_state(ByteWriter& out) const {
  out.put_vector(ids_);
  for (const Vec3& p : local_)
    for (int c = 0; c < 3; ++c) out.put(p[c]);
  out.put(mass_);
}

void Clamp::read_state(ByteReader& in, const State& s) {
  in.get_vector(ids_);
  local_.resize(ids_.size());
  for (Vec3& p : local_)
    for (int c = 0; c < 3; ++c) p[c] = in.get<double>();
  mass_ = in.get<double>();
  for (std::uint32_t id : ids_)
    if (id >= s.next_id) in.fail(fmt::format("holds particle id {}, never given out", id));
  map_ = IdIndexMap{};
  index_.clear();
}

}  // namespace tilth::dem
