// dem::State: everything a DEM run changes (SoA particle arrays, neighbour lists with the
// contact history, wall contacts, time, removal counters). Written by dem::step only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec.h"
#include "dem/clumps/clumps.h"
#include "dem/id_map.h"
#include "dem/model.h"

namespace tilth::dem {

// Verlet neighbour list (half list, pairs i < j in sorted order) and its contact history.
// Rebuilt by neighbour.cpp when a particle moved more than skin/2; history survives the
// rebuild keyed by particle ids.
struct NeighbourList {
  double skin = 0.0;                     // m
  double cell = 0.0;                     // m, grid cell edge (>= 2 r_max + skin)
  Vec3 grid_lo = Vec3::Zero();           // m, corner of cell (0, 0, 0)
  std::size_t gx = 0, gy = 0, gz = 0;    // grid cells per axis; cell id (ix gy + iy) gz + iz
  double r_max = 0.0;                    // m, largest radius at the last build
  Periodic periodic;                     // the model's y period at the last build (periodic.h)
  std::vector<std::uint32_t> row_start;  // first pair of particle i (n + 1)
  std::vector<std::uint32_t> nbr;        // j of each pair (pairs; capacity may be larger)
  std::size_t pairs = 0;                 // pairs in the list
  // m, tangential displacement of each pair: x, y, z of pair p at 3p, 3p + 1, 3p + 2 (3 x
  // pairs). Why interleaved: the force pass reads and writes the three together (one line,
  // one pointer).
  std::vector<double> spring;
  std::vector<std::uint32_t> slab_start;  // first particle of each x-slab (slabs + 1)
  std::vector<float> x0, y0, z0;          // m, positions at the last build (n)
  // Plane-wall candidates: particle within r + skin of plane (wall pairs).
  std::vector<std::uint32_t> wall_p;  // particle index (wall pairs), ascending
  std::vector<std::uint16_t> wall_w;  // plane index (wall pairs)
  std::vector<double> wsx, wsy, wsz;  // m, tangential displacement (wall pairs)
  // Scratch kept between rebuilds so a rebuild does not allocate once sizes settle.
  std::vector<std::uint32_t> cell_of;           // cell of each particle (n)
  std::vector<std::uint32_t> cell_start;        // (cells + 1)
  std::vector<std::uint32_t> order;             // new -> old index (n)
  std::vector<std::uint32_t> index_of_id;       // id -> current index, or kNone (ids)
  std::vector<double> scratch;                  // (n)
  std::vector<std::uint32_t> saved_a, saved_b;  // ids of open contacts (contacts)
  // m, 3 per saved contact. Why float: this buffer is ~20 % of the memory per particle;
  // rounding the spring to 7 digits once per rebuild changes F_t by ~1e-7 of itself.
  std::vector<float> saved_s;
  bool valid = false;
  bool rebuild_requested = false;  // rebuild at the next step even if nothing moved far
  std::uint64_t builds = 0;        // how many rebuilds so far
};

struct State {
  std::size_t n = 0;                    // particles alive
  std::vector<double> x, y, z;          // m, position (n)
  std::vector<double> vx, vy, vz;       // m/s, velocity (n)
  std::vector<double> wx, wy, wz;       // rad/s, angular velocity (n)
  std::vector<double> fx, fy, fz;       // N, contact force of the last step (n)
  std::vector<double> tx, ty, tz;       // N m, contact torque of the last step (n)
  std::vector<double> radius;           // m (n)
  std::vector<double> mass;             // kg (n)
  std::vector<double> inertia;          // kg m^2, 2/5 m r^2 for a solid sphere (n)
  std::vector<std::uint16_t> material;  // index into Model::materials (n)
  std::vector<std::uint32_t> id;        // stable particle id, never reused (n)
  // Clump each particle is a member of (its Clumps::id), kNone for a free sphere (n); empty
  // while the state has no clumps. Members of one clump never touch each other.
  std::vector<std::uint32_t> body;
  Clumps clumps;  // rigid bodies made of member spheres (dem/clumps/clump_motion.h)
  // Liquid (dem/liquid/liquid.h), allocated only when the model has a liquid: liquid mass each
  // particle holds, and what it held when made (kg, n). NaN: not yet set (a particle added
  // since the last exchange; dem/liquid/liquid.cpp gives it the model's initial content).
  std::vector<double> liquid, liquid_initial;
  bool liquid_unset = false;  // a particle was added since the liquid was last given out

  double time = 0.0;            // s
  std::uint64_t steps = 0;      // steps taken
  std::uint32_t next_id = 0;    // id the next added particle gets
  std::uint64_t removed = 0;    // particles that left the domain
  double removed_mass = 0.0;    // kg, their mass
  double removed_liquid = 0.0;  // kg, liquid they held
  std::uint64_t spent = 0;      // liquid particles absorbed to the end and removed
  // Clump ids to take out at the next neighbour build, not counted as removed (landed stalk
  // a probe keeps the record of: couple/landing.h); emptied by the build.
  std::vector<std::uint32_t> retire;
  bool forces_valid = false;          // f, t hold the forces of the current positions
  double max_overlap_fraction = 0.0;  // -, max d/(R_i+R_j) of the last step
  // The largest |v_t| dt / R (sliding speed) of any mesh contact so far: how far a part's
  // surface moved past a particle in one step; its speed and time (mesh/mesh_walls.h).
  double max_mesh_sweep = 0.0, max_mesh_sweep_speed = 0.0, max_mesh_sweep_time = 0.0;

  NeighbourList nl;

  // Append a solid sphere at rest (or with the given velocity); returns its id. The next
  // step rebuilds the neighbour list (keeping the contact history). Forces already computed
  // stay valid (the new sphere's are zero): add spheres where they touch nothing, or into a
  // state whose forces are not yet computed.
  std::uint32_t add_sphere(const Vec3& pos, double r, double density, int material,
                           const Vec3& vel = Vec3::Zero(), const Vec3& omega = Vec3::Zero());
  void reserve(std::size_t count);
  // Drops the particles for which `drop(index)` is true, keeping the order of the rest;
  // returns their mass (kg). The caller decides what the removal means (left the domain,
  // struck off a bed); the neighbour list is rebuilt at the next step.
  template <class Pred>
  double remove_where(Pred drop);
  // The optional per-particle fields in use (liquid ...): moved, permuted and saved with
  // the particles.
  std::vector<std::vector<double>*> optional_fields();
  std::vector<const std::vector<double>*> optional_fields() const;
  // Bytes held by every array of the state (capacity), for the memory figure.
  std::size_t bytes() const;
  // The same by feature: what a scene without liquid or clumps holds none of.
  struct Memory {
    std::size_t particles = 0;   // positions, velocities, forces, radii, masses, ids
    std::size_t neighbours = 0;  // neighbour lists, contact history, sort scratch
    std::size_t liquid = 0;      // liquid content (bed.liquid): the optional fields
    std::size_t clumps = 0;      // member-to-clump map and the rigid bodies (clumps)
    std::size_t total() const { return particles + neighbours + liquid + clumps; }
  };
  Memory memory() const;
  // J, translational + rotational; a clump counts as its rigid body, not its members.
  double kinetic_energy() const;
  Vec3 momentum() const;  // kg m/s, likewise
  bool is_member(std::size_t i) const { return !body.empty() && body[i] != IdIndexMap::kMissing; }
  // What is wrong with the clumps as read from a file (a member missing or tagged with
  // another clump, a member without its clump, an id past next_id), or "" (bed files and
  // checkpoints check it before anything steps).
  std::string clump_inconsistency();
};

inline constexpr std::uint32_t kNone = IdIndexMap::kMissing;
// Particle ids a state may have given out (268 million): the id -> index maps take 4 bytes
// per id ever given, so a file claiming more (over 1 GB of map) is refused as corrupt rather
// than allocated. A run making a 20 s M1 spray's droplets uses about 0.2 million.
inline constexpr std::uint32_t kMaxParticleIds = 1u << 28;

template <class Pred>
double State::remove_where(Pred drop) {
  std::size_t w = 0;
  double mass_dropped = 0.0;
  const std::vector<std::vector<double>*> extra = optional_fields();
  for (std::size_t i = 0; i < n; ++i) {
    if (drop(i)) {
      mass_dropped += mass[i];
      continue;
    }
    if (w != i) {
      for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz,
                      &radius, &mass, &inertia})
        (*v)[w] = (*v)[i];
      for (auto* v : extra) (*v)[w] = (*v)[i];
      material[w] = material[i];
      id[w] = id[i];
      if (!body.empty()) body[w] = body[i];
    }
    ++w;
  }
  if (w == n) return 0.0;
  n = w;
  nl.valid = false;
  for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &radius,
                  &mass, &inertia})
    v->resize(w);
  for (auto* v : extra) v->resize(w);
  material.resize(w);
  id.resize(w);
  if (!body.empty()) body.resize(w);
  return mass_dropped;
}

}  // namespace tilth::dem
