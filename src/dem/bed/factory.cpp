// Particle sources (see factory.h).
#include "dem/bed/factory.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"
#include "dem/clumps/clump_motion.h"

namespace tilth::dem {

namespace {

double sphere_mass(double r, double density) {
  return density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

// Particles that could touch a new sphere of radius <= r_new centred in [lo, hi].
std::vector<std::uint32_t> near(const State& s, const Vec3& lo, const Vec3& hi, double r_new) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < s.n; ++i) {
    const double m = s.radius[i] + r_new;
    if (s.x[i] >= lo.x() - m && s.x[i] <= hi.x() + m && s.y[i] >= lo.y() - m &&
        s.y[i] <= hi.y() + m && s.z[i] >= lo.z() - m && s.z[i] <= hi.z() + m)
      out.push_back(static_cast<std::uint32_t>(i));
  }
  return out;
}

bool touches_any(const State& s, const std::vector<std::uint32_t>& candidates, const Vec3& p,
                 double r) {
  for (std::uint32_t i : candidates) {
    const double dx = s.x[i] - p.x(), dy = s.y[i] - p.y(), dz = s.z[i] - p.z();
    const double rs = s.radius[i] + r;
    if (dx * dx + dy * dy + dz * dz < rs * rs) return true;
  }
  return false;
}

void check_size(const SizeDistribution& d, const char* what) {
  if (!(d.radius > 0.0) || !(d.radius_sd >= 0.0) || d.radius - 3.0 * d.radius_sd <= 0.0)
    throw InputError({}, fmt::format("dem: {}: radius must be > 0 and > 3 radius_sd", what));
}

}  // namespace

double SizeDistribution::sample(SplitMix& rng) const {
  if (radius_sd <= 0.0) return radius;
  for (;;) {
    const double z = rng.normal();
    if (std::abs(z) <= 3.0) return radius + radius_sd * z;
  }
}

Vec3 spray_direction(SprayPattern pattern, double angle, const Vec3& axis, const Vec3& fan_axis,
                     SplitMix& rng) {
  const Vec3 a = axis.normalized();
  // u: the fan axis made perpendicular to the spray axis; w completes the frame.
  Vec3 u = fan_axis - fan_axis.dot(a) * a;
  if (u.norm() < 1e-9) u = a.unitOrthogonal();
  u.normalize();
  const Vec3 w = a.cross(u);
  const double half = 0.5 * angle;
  if (pattern == SprayPattern::kFlatFan) {
    const double t = (2.0 * rng.unit() - 1.0) * half;
    return std::cos(t) * a + std::sin(t) * u;
  }
  // Uniform over the cap's solid angle: cos(theta) uniform in [cos(half), 1].
  const double c = 1.0 - rng.unit() * (1.0 - std::cos(half));
  const double sn = std::sqrt(std::max(0.0, 1.0 - c * c));
  const double phi = 2.0 * std::numbers::pi * rng.unit();
  return c * a + sn * (std::cos(phi) * u + std::sin(phi) * w);
}

bool angle_window_open(double angle, double from, double to) {
  const double turn = 2.0 * std::numbers::pi;
  auto wrap = [turn](double a) {
    const double w = std::fmod(a, turn);
    return w < 0.0 ? w + turn : w;
  };
  const double a = wrap(angle), f = wrap(from), t = wrap(to);
  return f <= t ? (a >= f && a < t) : (a >= f || a < t);
}

int encoder_count(double angle, int counts) {
  const double turns = angle / (2.0 * std::numbers::pi);
  const double c = std::floor((turns - std::floor(turns)) * counts);
  // Round-off can put an angle just below a whole turn at `counts`: that is count 0.
  return static_cast<int>(c) % counts;
}

bool count_window_open(int count, int counts, int from, int to) {
  const int f = from % counts, t = to % counts;
  return f < t ? (count >= f && count < t) : (count >= f || count < t);
}

Stream::Stream(const Model& model, const StreamSpec& spec)
    : model_(&model), spec_(spec), rng_{spec.seed ^ 0x5EED'F00DULL} {
  // Both 0: a stream switched off, which makes nothing.
  if (spec.rate < 0.0 || spec.mass_rate < 0.0 || (spec.rate > 0.0 && spec.mass_rate > 0.0))
    throw InputError({}, "dem: stream: give a rate or a mass_rate (>= 0), not both");
  const Vec3 room = spec.region.hi - spec.region.lo;
  if (spec.templ >= 0) {
    if (static_cast<std::size_t>(spec.templ) >= model.templates().size())
      throw InputError({}, "dem: stream: no valid clump template");
    const ClumpTemplate& t = model.templates()[static_cast<std::size_t>(spec.templ)];
    if (!spec.centres_only && (room.array() < 2.0 * t.extent).any())
      throw InputError({}, fmt::format("dem: stream: the region is smaller than one '{}' clump "
                                       "({:.4g} m across)",
                                       t.name, 2.0 * t.extent));
    spec_.material = t.material;
    next_radius_ = 0.0;
    return;
  }
  check_size(spec.size, "stream");
  if (spec.material < 0 || spec.material >= model.material_count())
    throw InputError({}, "dem: stream: no valid material");
  if ((room.array() < 2.0 * spec.size.largest()).any())
    throw InputError({}, "dem: stream: the region is smaller than the largest particle");
  density_ = model.materials()[static_cast<std::size_t>(spec.material)].density;
  next_radius_ = spec.size.sample(rng_);
}

bool Stream::place_clump(State& s, std::vector<std::uint32_t>& nearby) {
  const ClumpTemplate& t = model_->templates()[static_cast<std::size_t>(spec_.templ)];
  const Box& b = spec_.region;
  const double e = spec_.centres_only ? 0.0 : t.extent;
  // Why 30 tries: as for spheres (below).
  for (int attempt = 0; attempt < 30; ++attempt) {
    const Vec3 p(b.lo.x() + e + rng_.unit() * (b.hi.x() - b.lo.x() - 2 * e),
                 b.lo.y() + e + rng_.unit() * (b.hi.y() - b.lo.y() - 2 * e),
                 b.lo.z() + e + rng_.unit() * (b.hi.z() - b.lo.z() - 2 * e));
    const Quat q = uniform_rotation(rng_);
    bool free = true;
    for (std::size_t k = 0; k < t.offset.size() && free; ++k)
      free = !touches_any(s, nearby, p + q * t.offset[k], t.radius[k]);
    if (!free) continue;
    add_clump(*model_, s, spec_.templ, p, q, spec_.velocity);
    for (std::size_t k = 0; k < t.offset.size(); ++k)
      nearby.push_back(static_cast<std::uint32_t>(s.n - t.offset.size() + k));
    return true;
  }
  return false;
}

std::size_t Stream::emit(State& s) {
  const double t = std::clamp(s.time - spec_.start, 0.0, spec_.duration);
  const bool clumps = spec_.templ >= 0;
  const ClumpTemplate* tp =
      clumps ? &model_->templates()[static_cast<std::size_t>(spec_.templ)] : nullptr;
  // Owed: a count or a mass; the next particle is made once it fits in what is owed.
  auto owed_next = [&] {
    const double next_mass = clumps ? tp->mass : sphere_mass(next_radius_, density_);
    return spec_.rate > 0.0
               ? static_cast<double>(tally_.made) + 1.0 <= spec_.rate * t * (1.0 + 1e-12)
               : tally_.mass + next_mass <= spec_.mass_rate * t;
  };
  if (!owed_next()) return 0;
  const Box& b = spec_.region;
  double r_new = clumps ? 0.0 : spec_.size.largest();
  if (clumps)
    for (double r : tp->radius) r_new = std::max(r_new, r);
  // Clumps placed by their centres reach one extent past the region.
  const double reach = clumps && spec_.centres_only ? tp->extent : 0.0;
  std::vector<std::uint32_t> nearby =
      near(s, b.lo - Vec3::Constant(reach), b.hi + Vec3::Constant(reach), r_new);
  std::size_t made = 0;
  while (clumps && owed_next()) {
    if (!place_clump(s, nearby)) {
      ++tally_.blocked;
      break;
    }
    ++tally_.made;
    ++made;
    tally_.mass += tp->mass;
  }
  while (!clumps && owed_next()) {
    const double r = next_radius_;
    bool placed = false;
    // Why 30 tries: a sparse region takes the first; a crowded one waits for the next step.
    for (int attempt = 0; attempt < 30 && !placed; ++attempt) {
      const Vec3 p(b.lo.x() + r + rng_.unit() * (b.hi.x() - b.lo.x() - 2 * r),
                   b.lo.y() + r + rng_.unit() * (b.hi.y() - b.lo.y() - 2 * r),
                   b.lo.z() + r + rng_.unit() * (b.hi.z() - b.lo.z() - 2 * r));
      if (touches_any(s, nearby, p, r)) continue;
      s.add_sphere(p, r, density_, spec_.material, spec_.velocity);
      nearby.push_back(static_cast<std::uint32_t>(s.n - 1));
      placed = true;
    }
    if (!placed) {
      ++tally_.blocked;
      break;
    }
    ++tally_.made;
    ++made;
    tally_.mass += s.mass[s.n - 1];
    next_radius_ = spec_.size.sample(rng_);
  }
  return made;
}

Nozzle::Nozzle(const Model& model, const NozzleSpec& spec)
    : spec_(spec), rng_{spec.seed ^ 0xD40'F1E7ULL} {
  check_size(spec.size, "nozzle");
  if (spec.material < 0 || spec.material >= model.material_count())
    throw InputError({}, "dem: nozzle: no valid material");
  if (!(spec.mass_rate > 0.0)) throw InputError({}, "dem: nozzle: mass_rate must be > 0");
  if (!(spec.angle >= 0.0 && spec.angle < std::numbers::pi))
    throw InputError({}, "dem: nozzle: the spray angle must be in [0, 180) deg");
  density_ = model.materials()[static_cast<std::size_t>(spec.material)].density;
  next_radius_ = spec.size.sample(rng_);
}

std::size_t Nozzle::emit(State& s, const NozzlePose& pose, double dt) {
  if (pose.open) owed_ += spec_.mass_rate * dt;
  auto owed_next = [&] { return tally_.mass + sphere_mass(next_radius_, density_) <= owed_; };
  if (!owed_next()) return 0;
  const double r_big = spec_.size.largest();
  std::vector<std::uint32_t> nearby = near(s, pose.position, pose.position, r_big);
  std::size_t made = 0;
  while (owed_next()) {
    const double r = next_radius_;
    // Droplets leave from the orifice point; one still there blocks the next.
    if (touches_any(s, nearby, pose.position, r)) {
      ++tally_.blocked;
      break;
    }
    const Vec3 v = pose.velocity + spec_.speed * spray_direction(spec_.pattern, spec_.angle,
                                                                 pose.axis, pose.fan_axis, rng_);
    s.add_sphere(pose.position, r, density_, spec_.material, v);
    nearby.push_back(static_cast<std::uint32_t>(s.n - 1));
    ++tally_.made;
    ++made;
    tally_.mass += s.mass[s.n - 1];
    next_radius_ = spec_.size.sample(rng_);
  }
  return made;
}

void Stream::write_state(ByteWriter& out) const {
  out.put(rng_.s);
  out.put(next_radius_);
  out.put(tally_);
}

void Stream::read_state(ByteReader& in) {
  rng_.s = in.get<std::uint64_t>();
  next_radius_ = in.get<double>();
  tally_ = in.get<SourceTally>();
}

void Nozzle::write_state(ByteWriter& out) const {
  out.put(rng_.s);
  out.put(next_radius_);
  out.put(owed_);
  out.put(tally_);
}

void Nozzle::read_state(ByteReader& in) {
  rng_.s = in.get<std::uint64_t>();
  next_radius_ = in.get<double>();
  owed_ = in.get<double>();
  tally_ = in.get<SourceTally>();
}

}  // namespace tilth::dem
