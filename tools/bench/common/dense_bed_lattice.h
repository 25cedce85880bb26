// Initial state and parameters of the dense-bed benchmark (issue 3, "Speed"), shared by
// tilth's benchmark and the LIGGGHTS peer so both start from bit-identical positions.
// Header-only, no dependencies beyond the standard library.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tilth::bench {

// Layout (all lengths in m; r = 0.010, pitch p = 2.1 r = 0.021):
//   nx = ny = 66 columns, nz = 20 layers -> 66 * 66 * 20 = 87,120 spheres.
//   x, y: 66 * p = 1.386 m of lattice, centred in the 1.4 m box, so the 7 mm spare is split
//         evenly: centres at x_i = 0.007 + p/2 + i p = 0.0175 ... 1.3825 m (wall gap 7.5 mm).
//   z:    centres at z_k = p/2 + k p = 0.0105 ... 0.4095 m, i.e. 20 layers of 21 mm fill the
//         box to 0.42 m (top of the highest sphere at 0.4195 m, bottom gap 0.5 mm).
//   Jitter: every coordinate gets u in [-0.04 r, +0.04 r) (0.4 mm) from splitmix64 with a
//         fixed seed, drawn in the order (x, y, z) per sphere; spheres ordered with i (x)
//         fastest, then j (y), then k (z). Neighbour gap before jitter 1 mm, after >= 0.2 mm,
//         so the initial state has no overlaps and no sphere touches a wall.
struct DenseBedParams {
  double radius = 0.010;      // m, sphere radius
  double pitch = 0.021;       // m, lattice pitch (2.1 r)
  double jitter = 0.0004;     // m, half-width of the uniform jitter (0.04 r)
  int nx = 66;                // columns along x
  int ny = 66;                // columns along y
  int nz = 20;                // layers along z
  double box_x = 1.4;         // m, box extent x in [0, box_x]
  double box_y = 1.4;         // m, box extent y in [0, box_y]
  double fill_height = 0.42;  // m, lattice fills z in [0, fill_height]
  double box_z = 0.6;  // m, domain top (open box; only codes needing a bounded domain use it)
  std::uint64_t seed = 0x7117'0003'BED5'EED5ULL;  // splitmix64 seed of the jitter

  // M1 soil-soil parameters (../shared/SPEC.md).
  double shear_modulus = 1.0e6;    // Pa, G
  double poisson = 0.38;           // -, nu
  double density = 2300.0;         // kg/m^3, rho
  double restitution = 0.37;       // -, e
  double friction = 0.44;          // -, mu (static/sliding)
  double rolling_friction = 0.12;  // -, mu_r (constant directional torque)
  double gravity = 9.81;           // m/s^2, along -z

  double dt = 2.5e-4;       // s, time step
  int settle_steps = 3000;  // untimed settling steps
  int timed_steps = 1000;   // timed steps

  // Young's modulus from G and nu (isotropic): E = 2 G (1 + nu).
  constexpr double youngs_modulus() const { return 2.0 * shear_modulus * (1.0 + poisson); }
  constexpr std::size_t count() const {
    return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) *
           static_cast<std::size_t>(nz);
  }
};

// splitmix64 (Steele, Lea, Flood 2014; public-domain reference by S. Vigna): fixed integer
// arithmetic, hence the same stream on every machine and compiler.
struct SplitMix64 {
  std::uint64_t state;
  constexpr std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1) with 53 random bits; exact in IEEE double.
  constexpr double next_unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

// Sphere centres (m), count() of them, in the order documented above.
inline std::vector<std::array<double, 3>> dense_bed_positions(const DenseBedParams& p = {}) {
  std::vector<std::array<double, 3>> pos;
  pos.reserve(p.count());
  SplitMix64 rng{p.seed};
  // Centre the lattice in x and y; start it half a pitch above the floor.
  const double x0 = 0.5 * (p.box_x - p.nx * p.pitch) + 0.5 * p.pitch;
  const double y0 = 0.5 * (p.box_y - p.ny * p.pitch) + 0.5 * p.pitch;
  const double z0 = 0.5 * p.pitch;
  for (int k = 0; k < p.nz; ++k) {
    for (int j = 0; j < p.ny; ++j) {
      for (int i = 0; i < p.nx; ++i) {
        const double jx = (2.0 * rng.next_unit() - 1.0) * p.jitter;
        const double jy = (2.0 * rng.next_unit() - 1.0) * p.jitter;
        const double jz = (2.0 * rng.next_unit() - 1.0) * p.jitter;
        pos.push_back({x0 + i * p.pitch + jx, y0 + j * p.pitch + jy, z0 + k * p.pitch + jz});
      }
    }
  }
  return pos;
}

}  // namespace tilth::bench
