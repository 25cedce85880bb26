#include "metrics/sampling_space.h"

#include <algorithm>
#include <cmath>

namespace tilth::metrics {

int SamplingSpace::cell_of(double x, double y, double z) const {
  if (!(x >= lo.x() && x < hi.x() && y >= lo.y() && y < hi.y() && z >= lo.z() && z < hi.z()))
    return -1;
  // Clamped: round-off at the hi face must not make a cell cells_x.
  const int ix =
      std::min(cells_x - 1, static_cast<int>((x - lo.x()) / (hi.x() - lo.x()) * cells_x));
  const int iy =
      std::min(cells_y - 1, static_cast<int>((y - lo.y()) / (hi.y() - lo.y()) * cells_y));
  return iy * cells_x + ix;
}

std::vector<CellCount> count_cells(const SamplingSpace& space, std::span<const double> x,
                                   std::span<const double> y, std::span<const double> z,
                                   std::span<const ParticleType> type) {
  std::vector<CellCount> cells(static_cast<std::size_t>(space.cell_count()));
  for (std::size_t i = 0; i < type.size(); ++i) {
    if (type[i] == ParticleType::kIgnored) continue;
    const int c = space.cell_of(x[i], y[i], z[i]);
    if (c < 0) continue;
    auto& cell = cells[static_cast<std::size_t>(c)];
    (type[i] == ParticleType::kWet ? cell.wet : cell.dry) += 1.0;
  }
  return cells;
}

}  // namespace tilth::metrics
