// A sampling space of the mixing index: a box split into cells_x x cells_y columns (along
// travel x, across y), through which particles are counted by type. Cells are numbered
// i = iy * cells_x + ix (ix along travel), the order of mixing_index's cells and the CSV.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/vec.h"
#include "metrics/mixing_index.h"

namespace tilth::metrics {

struct SamplingSpace {
  std::string name;
  Vec3 lo = Vec3::Zero();  // m
  Vec3 hi = Vec3::Zero();  // m; a centre on the hi face is outside (half-open box)
  int cells_x = 20;        // along travel
  int cells_y = 5;         // across
  int cell_count() const { return cells_x * cells_y; }
  // The cell of a point in the box, or -1 outside.
  int cell_of(double x, double y, double z) const;
};

// Particle types for counting: dry, wet, or not counted (liquid, another material).
enum class ParticleType : std::int8_t { kIgnored = -1, kDry = 0, kWet = 1 };

// Counts the particles whose centres lie in the space, by cell and type.
std::vector<CellCount> count_cells(const SamplingSpace& space, std::span<const double> x,
                                   std::span<const double> y, std::span<const double> z,
                                   std::span<const ParticleType> type);

}  // namespace tilth::metrics
