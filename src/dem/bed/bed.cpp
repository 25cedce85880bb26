// Bed preparation and bed files (see bed.h).
#include "dem/bed/bed.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <fmt/format.h>

#include "core/byte_io.h"
#include "core/error.h"
#include "dem/random.h"
#include "dem/step.h"

namespace tilth::dem {

namespace {

constexpr char kMagic[8] = {'T', 'I', 'L', 'T', 'H', 'B', 'E', 'D'};

}  // namespace

std::size_t lattice_count(const LatticeFill& f) {
  const double rmax = f.radius * (1.0 + f.radius_spread);
  const double pitch = f.pitch_factor * rmax;
  const double margin = rmax + f.jitter * f.radius;
  const Vec3 span = f.region.hi - f.region.lo - Vec3::Constant(2.0 * margin);
  if ((span.array() < 0.0).any()) return 0;
  return (static_cast<std::size_t>(span.x() / pitch) + 1) *
         (static_cast<std::size_t>(span.y() / pitch) + 1) *
         (static_cast<std::size_t>(span.z() / pitch) + 1);
}

std::size_t fill_lattice(State& s, const LatticeFill& f) {
  const double rmax = f.radius * (1.0 + f.radius_spread);
  const double pitch = f.pitch_factor * rmax;
  const double margin = rmax + f.jitter * f.radius;
  const Vec3 lo = f.region.lo + Vec3::Constant(margin);
  const Vec3 span = f.region.hi - f.region.lo - Vec3::Constant(2.0 * margin);
  if ((span.array() < 0.0).any()) return 0;
  const auto nx = static_cast<std::size_t>(span.x() / pitch) + 1;
  const auto ny = static_cast<std::size_t>(span.y() / pitch) + 1;
  const auto nz = static_cast<std::size_t>(span.z() / pitch) + 1;
  // Centre the lattice in x and y; start at the bottom.
  const double ox = lo.x() + 0.5 * (span.x() - static_cast<double>(nx - 1) * pitch);
  const double oy = lo.y() + 0.5 * (span.y() - static_cast<double>(ny - 1) * pitch);
  SplitMix rng{f.seed};
  s.reserve(s.n + nx * ny * nz);
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        const double jx = (2.0 * rng.unit() - 1.0) * f.jitter * f.radius;
        const double jy = (2.0 * rng.unit() - 1.0) * f.jitter * f.radius;
        const double jz = (2.0 * rng.unit() - 1.0) * f.jitter * f.radius;
        const double r = f.radius * (1.0 + f.radius_spread * (2.0 * rng.unit() - 1.0));
        s.add_sphere(
            Vec3(ox + static_cast<double>(i) * pitch + jx, oy + static_cast<double>(j) * pitch + jy,
                 lo.z() + static_cast<double>(k) * pitch + jz),
            r, f.density, f.material);
      }
  return nx * ny * nz;
}

SettleResult settle(const Model& model, State& s, double ke_per_particle, std::uint64_t max_steps,
                    std::uint64_t check_every, std::vector<double>* ke_history) {
  SettleResult r;
  while (r.steps < max_steps) {
    const std::uint64_t k = std::min(check_every, max_steps - r.steps);
    advance(model, s, k);
    r.steps += k;
    r.kinetic_energy = s.kinetic_energy();
    if (ke_history) ke_history->push_back(s.n ? r.kinetic_energy / static_cast<double>(s.n) : 0.0);
    if (s.n > 0 && r.kinetic_energy < ke_per_particle * static_cast<double>(s.n)) {
      r.settled = true;
      break;
    }
  }
  return r;
}

DensityCubes bulk_density_cubes(const State& s, const Box& region, double cube) {
  DensityCubes d;
  const Vec3 span = region.hi - region.lo;
  const auto nx = static_cast<std::size_t>(span.x() / cube);
  const auto ny = static_cast<std::size_t>(span.y() / cube);
  const auto nz = static_cast<std::size_t>(span.z() / cube);
  d.values.assign(nx * ny * nz, 0.0);
  if (d.values.empty()) return d;
  for (std::size_t i = 0; i < s.n; ++i) {
    const double fx = (s.x[i] - region.lo.x()) / cube;
    const double fy = (s.y[i] - region.lo.y()) / cube;
    const double fz = (s.z[i] - region.lo.z()) / cube;
    if (fx < 0 || fy < 0 || fz < 0) continue;
    const auto ix = static_cast<std::size_t>(fx);
    const auto iy = static_cast<std::size_t>(fy);
    const auto iz = static_cast<std::size_t>(fz);
    if (ix >= nx || iy >= ny || iz >= nz) continue;
    d.values[(iz * ny + iy) * nx + ix] += s.mass[i];
  }
  const double vol = cube * cube * cube;
  d.min = 1e300;
  d.max = 0.0;
  for (double& v : d.values) {
    v /= vol;
    d.mean += v;
    d.min = std::min(d.min, v);
    d.max = std::max(d.max, v);
  }
  d.mean /= static_cast<double>(d.values.size());
  return d;
}

void set_particle_density(State& s, double density) {
  for (std::size_t i = 0; i < s.n; ++i) {
    if (s.is_member(i)) continue;  // a clump's mass is its template's
    const double r = s.radius[i];
    s.mass[i] = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    s.inertia[i] = 0.4 * s.mass[i] * r * r;
  }
  s.forces_valid = false;
}

void save_bed(const State& s, const std::string& path) {
  ByteWriter b;
  const std::size_t n = s.n;
  b.put(static_cast<std::uint64_t>(n));
  b.put(s.time);
  b.put(s.next_id);
  b.put_array(s.id, n);
  b.put_array(s.material, n);
  for (const auto* v :
       {&s.radius, &s.mass, &s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz, &s.wx, &s.wy, &s.wz})
    b.put_array(*v, n);
  // Version 2: the optional fields follow, flagged (bit 0: liquid and liquid_initial;
  // version 3, bit 1: clumps).
  const bool wet = s.liquid.size() == n && n > 0;
  const bool clumped = s.body.size() == n && n > 0;
  b.put(static_cast<std::uint32_t>((wet ? 1u : 0u) | (clumped ? 2u : 0u)));
  if (wet) {
    b.put_array(s.liquid, n);
    b.put_array(s.liquid_initial, n);
    b.put(s.removed_liquid);
  }
  if (clumped) {
    const Clumps& c = s.clumps;
    const std::size_t nc = c.size();
    b.put_array(s.body, n);
    b.put(static_cast<std::uint64_t>(nc));
    b.put(c.next_id);
    b.put_array(c.id, nc);
    b.put_array(c.templ, nc);
    b.put_array(c.first, nc);
    b.put_array(c.members, nc);
    b.put_array(c.mass, nc);
    for (const auto* v : {&c.x, &c.v, &c.L, &c.inertia}) b.put_array(*v, nc);
    b.put_array(c.q, nc);
  }
  // Atomic (temporary name and rename): a killed save never leaves half a bed.
  write_framed_file(path, kMagic, kBedFormatVersion, b.bytes(), false);
}

State load_bed(const std::string& path) {
  const FramedFile file =
      read_framed_file(path, kMagic, kBedFormatVersion, "bed file", "prepare the bed again");
  const std::uint32_t version = file.version;
  State s;
  ByteReader r(file.payload, path, "bed file");
  const auto n = static_cast<std::size_t>(r.get<std::uint64_t>());
  s.time = r.get<double>();
  s.next_id = r.get<std::uint32_t>();
  if (s.next_id > kMaxParticleIds)
    throw InputError({path}, "bed file holds more particle ids than tilth keeps");
  r.get_array(s.id, n);
  r.get_array(s.material, n);
  for (auto* v : {&s.radius, &s.mass, &s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz, &s.wx, &s.wy, &s.wz})
    r.get_array(*v, n);
  if (version >= 2) {
    const auto flags = r.get<std::uint32_t>();
    if (flags & ~3u) throw InputError({path}, "bed file holds fields this build does not know");
    if (flags & 1u) {
      r.get_array(s.liquid, n);
      r.get_array(s.liquid_initial, n);
      s.removed_liquid = r.get<double>();
    }
    if (flags & 2u) {
      Clumps& c = s.clumps;
      r.get_array(s.body, n);
      const auto nc = static_cast<std::size_t>(r.get<std::uint64_t>());
      if (nc > n) throw InputError({path}, "bed file holds more clumps than particles");
      c.next_id = r.get<std::uint32_t>();
      r.get_array(c.id, nc);
      r.get_array(c.templ, nc);
      r.get_array(c.first, nc);
      r.get_array(c.members, nc);
      r.get_array(c.mass, nc);
      for (auto* v : {&c.x, &c.v, &c.L, &c.inertia}) r.get_array(*v, nc);
      r.get_array(c.q, nc);
      c.f.assign(nc, Vec3::Zero());
      c.t.assign(nc, Vec3::Zero());
    }
  }
  if (!r.at_end()) throw InputError({path}, "bed file has trailing data");
  s.n = n;
  s.inertia.resize(n);
  for (std::size_t i = 0; i < n; ++i) s.inertia[i] = 0.4 * s.mass[i] * s.radius[i] * s.radius[i];
  for (auto* v : {&s.fx, &s.fy, &s.fz, &s.tx, &s.ty, &s.tz}) v->assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    if (s.id[i] >= s.next_id) throw InputError({path}, "bed file has an id beyond next_id");
  if (std::string why = s.clump_inconsistency(); !why.empty())
    throw InputError({path}, "bed file: " + why);
  return s;
}

}  // namespace tilth::dem
