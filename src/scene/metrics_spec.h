// MetricsSpec: the published metrics a scene computes at the end of its run (summary.json
// `metrics`), as plain SI structs: SPEC M1's mixing index (metrics/mixing_index.h), M4's
// throwing width and uniformity (metrics/throwing.h), M2's seedbed metrics
// (metrics/seedbed.h), and signals' peaks (M3's torque).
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

// metrics.throwing: SPEC M4's throwing width and uniformity of the landed stalk
// (metrics/throwing.h; what counts as landed: couple/landing.h). Travel is along world +x;
// the throw goes along `direction` (+y or -y) from the origin line x = any, y = origin_y.
struct ThrowingSpec {
  SourceLocation where;
  std::string material;  // the clumps counted (the stalk)
  SourceLocation material_where;
  double origin_y = 0.0;      // m, the origin line of the distances (the wheel's axis)
  double direction = -1.0;    // -1: the throw goes towards -y (to the right of +x travel), +1
  double bin_width = 0.025;   // m, SPEC M4
  int bins = 82;              // SPEC M4
  double share = 0.95;        // SPEC M4
  double along_from = 0.0;    // m, where the sampled stretch of travel starts (world x)
  double along_length = 5.0;  // m, SPEC M4
  int along_bins = 5;         // SPEC M4
  double rest_speed = 0.05;   // m/s: every member slower than this ...
  double height = 0.03;       // m: ... and the centre this close to the floor: landed
  bool remove = true;         // landed stalk leaves the bed, its mass kept in the record
  double every = 0.01;        // s between landing sweeps
  bool image = true;          // DIR/throwing.png, the stretch from above by landed mass
};

// metrics.peaks.NAME: the largest magnitude a logged signal reached over the logged rows
// from output.stats_from on (SPEC M3's peak shaft torque while cutting), under NAME.
struct PeakSpec {
  std::string name;  // e.g. peak_cutting_torque_Nm: the unit in the name
  SourceLocation where;
  std::string signal;  // a log.csv column
  SourceLocation signal_where;
};

// metrics.seedbed.bands.NAME / fertiliser.rows.NAME: a line along travel at y (world).
struct SeedbedLineSpec {
  std::string name;
  SourceLocation where;
  double y = 0.0;  // m
};

// metrics.seedbed: SPEC M2's six seedbed metrics (metrics/seedbed.h) over the worked stretch
// x = from .. to (world) of the bed, the bed at the run's start against the bed at its end.
struct SeedbedSpec {
  SourceLocation where;
  std::string soil;   // material of the soil (tillage depth, clods)
  std::string straw;  // material of the straw (burying rate, straw by layer)
  // Template names of the standing and the lying straw (bed.templates), for the straw by
  // layer per kind; empty: the straw is counted together only.
  std::string standing, lying;
  double from = 0.0, to = 0.0;         // m, the worked stretch along travel
  int samples = 5;                     // SPEC M2: 5 random squares ...
  double square = 0.5;                 // m ... of 500 x 500 mm (across: at most the bin's width)
  int seed = 1;                        // where the squares fall
  double pixel = 0.002;                // m, the top view's pixel (straw on the surface)
  double foot = 0.02;                  // m, radius of the disc that reads a surface height
  double flight_speed = 0.5;           // m/s: faster is in flight, not the surface
  int lines = 3;                       // SPEC M2: surface flatness along 3 lines across ...
  int line_points = 10;                // ... of 10 heights each
  std::vector<SeedbedLineSpec> bands;  // tillage depth along each band's centre line ...
  int band_points = 10;                // ... at 10 points (SPEC M2)
  double probe = 0.02;                 // m, half the side of the column a depth point sees
  double moved = 0.01;                 // m: a soil sphere moved farther than this was tilled
  double sieve = 0.04;                 // m, SPEC M2's 40 mm clods
  // Fertiliser depth (SPEC M2: 5 random points per row): the material and its rows.
  std::string fertiliser;
  std::vector<SeedbedLineSpec> rows;
  int row_points = 5;
  double row_window = 0.025;  // m, half the stretch along travel a point averages
};

struct MetricsSpec {
  std::optional<MixingIndexSpec> mixing_index;
  std::optional<SeedbedSpec> seedbed;
  std::optional<ThrowingSpec> throwing;
  std::vector<PeakSpec> peaks;
};

}  // namespace tilth::scene
