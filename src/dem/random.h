// dem/random: the deterministic random stream of the DEM module (lattice jitter, particle
// factories), the same on every machine and compiler.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/vec.h"

namespace tilth::dem {

// splitmix64 (Steele, Lea & Flood 2014).
struct SplitMix {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1).
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * unit(); }
  // Standard normal (Box-Muller; 1 - unit() keeps the logarithm finite).
  double normal() {
    const double u = 1.0 - unit(), v = unit();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * v);
  }
};

// A uniformly random rotation (Shoemake 1992, "Uniform random rotations", Graphics Gems III).
inline Quat uniform_rotation(SplitMix& rng) {
  const double u1 = rng.unit(), u2 = rng.unit(), u3 = rng.unit();
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const double t2 = 2.0 * std::numbers::pi * u2, t3 = 2.0 * std::numbers::pi * u3;
  return Quat(b * std::cos(t3), a * std::sin(t2), a * std::cos(t2), b * std::sin(t3));
}

}  // namespace tilth::dem
