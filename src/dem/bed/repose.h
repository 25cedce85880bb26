// The angle of repose of a granular material by the lifted-cylinder method: a square tube
// (a moving mesh wall) on a floor is filled with spheres, lifted slowly until clear, the
// spheres flow out and come to rest, and the slope of the heap's flank is fitted to the
// highest sphere tops in rings about the axis. Used to calibrate a soil's rolling and
// sliding friction against a measured angle, and to test what coarse graining keeps.
#pragma once

#include <cstdint>

#include "dem/model.h"

namespace tilth::dem {

struct HeapSpec {
  // Materials and pairs: the particles are material 0, the floor plane (z = 0, which the
  // caller adds to `model.planes`) any other. domain and dt are the caller's.
  ModelSpec model;
  double radius = 0.005;       // m, sphere radius (mean)
  double radius_spread = 0.1;  // relative, uniform
  double density = 2300;       // kg/m^3
  double half_width = 0.061;   // m, of the square tube
  double fill_height = 0.3;    // m, the tube is filled to this height
  double lift_speed = 0.1;     // m/s
  std::uint64_t seed = 5;
  // J, the rest bound per sphere for 5 mm spheres; it scales with the sphere's mass (r^3).
  double rest_at_5mm = 1e-9;
};

struct HeapResult {
  double angle_deg = 0.0;  // fitted flank slope
  std::size_t spheres = 0;
  std::uint64_t steps = 0;      // of the final settling
  double kinetic_energy = 0.0;  // J, left at the end
  double spin_share = 0.0;      // of it, rotational
  double heap_radius = 0.0;     // m, farthest sphere centre from the axis
  int flank_rings = 0;          // rings in the fit (the flank, 25 % .. 75 % of the height)
  bool rested = false;          // the rest bound was reached
};

// Runs the whole procedure on the current OpenMP threads; throws NumericalError on a blow-up.
HeapResult measure_repose(const HeapSpec& spec);

}  // namespace tilth::dem
