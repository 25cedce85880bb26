// Bed preparation: fill a box with spheres on a jittered lattice, settle under gravity
// until the kinetic energy is below a bound, measure bulk density in cubes (as in M1), and
// save / load a settled bed (versioned binary file, checked on load).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dem/model.h"
#include "dem/state.h"

namespace tilth::dem {

struct LatticeFill {
  Box region;                  // m, sphere centres and surfaces stay inside
  double radius = 0.01;        // m, mean radius
  double radius_spread = 0.0;  // -, radii uniform in radius * [1 - spread, 1 + spread]
  double pitch_factor = 2.1;   // -, lattice pitch = pitch_factor * r_max
  double jitter = 0.04;        // -, positions jittered by +/- jitter * radius
  double density = 2300.0;     // kg/m^3, particle (solid) density
  int material = 0;
  std::uint64_t seed = 1;  // splitmix64 seed
};

// Adds spheres on a cubic lattice filling `region` (x fastest, then y, then z); returns
// how many were added.
std::size_t fill_lattice(State& state, const LatticeFill& fill);
// How many spheres fill_lattice would add (for memory and time estimates), adding none.
std::size_t lattice_count(const LatticeFill& fill);

struct SettleResult {
  std::uint64_t steps = 0;      // steps taken
  double kinetic_energy = 0.0;  // J, at the end
  bool settled = false;         // kinetic energy per particle fell below the bound
};

// Steps until the kinetic energy per particle is below ke_per_particle (J), checked every
// `check_every` steps, or max_steps.
// `ke_history`, when given, gets the kinetic energy per particle (J) at every check.
SettleResult settle(const Model& model, State& state, double ke_per_particle,
                    std::uint64_t max_steps, std::uint64_t check_every = 100,
                    std::vector<double>* ke_history = nullptr);

// Bulk density in cubes of edge `cube` tiling `region` from its low corner (whole cubes
// only): mass of the spheres whose centre is inside a cube over the cube volume (kg/m^3).
struct DensityCubes {
  std::vector<double> values;  // kg/m^3, one per cube (x fastest)
  double mean = 0.0, min = 0.0, max = 0.0;
};
DensityCubes bulk_density_cubes(const State& state, const Box& region, double cube);

// Particle density that turns a measured bulk density into the target one (M1: the
// target bulk density is reached by adjusting the particle density).
inline double adjusted_particle_density(double particle_density, double measured_bulk,
                                        double target_bulk) {
  return particle_density * target_bulk / measured_bulk;
}
// Sets every free sphere's density (mass and inertia) to `density` (clumps keep theirs).
void set_particle_density(State& state, double density);

// Bed file: "TILTHBED", format version, particle count, per-particle arrays (id,
// material, radius, mass, position, velocity, angular velocity), time, next id, and an
// FNV-1a checksum. load_bed throws tilth::InputError on a wrong magic, version, size or
// checksum; the contact history is not stored (a settled bed restarts with open springs).
// Version 2 added the optional per-particle fields (liquid), version 3 the clumps (member
// tags and rigid-body states; their templates come from the scene); older files are read.
inline constexpr std::uint32_t kBedFormatVersion = 3;
void save_bed(const State& state, const std::string& path);
State load_bed(const std::string& path);

}  // namespace tilth::dem
