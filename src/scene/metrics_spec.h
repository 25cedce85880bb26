// MetricsSpec: the published metrics a scene computes at the end of its run (summary.json
// `metrics`), as plain SI structs. Today: SPEC M1's mixing index (metrics/mixing_index.h).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scene/document.h"

namespace tilth::scene {

// metrics.mixing_index.spaces.NAME: one sampling space, centred at (x, y).
struct MixingSpaceSpec {
  std::string name;
  SourceLocation where;
  double x = 0.0;  // m, centre along travel
  double y = 0.0;  // m, centre across
};

// metrics.mixing_index: SPEC M1's sampling spaces (1475 x 340 mm, 100 mm deep, 20 x 5 cells).
struct MixingIndexSpec {
  SourceLocation where;
  double length = 1.475;      // m, along travel
  double width = 0.340;       // m, across
  double depth = 0.100;       // m, the cover layer: everything above top - depth counts
  std::optional<double> top;  // m; absent: the bed's surface when the run starts
  int cells_along = 20;
  int cells_across = 5;
  // Materials whose particles are counted; empty: every solid (not the liquid).
  std::vector<std::pair<std::string, SourceLocation>> materials;
  std::vector<MixingSpaceSpec> spaces;
  bool images = true;  // DIR/mixing_index/NAME.png, a top view of each space
};

struct MetricsSpec {
  std::optional<MixingIndexSpec> mixing_index;
};

}  // namespace tilth::scene
