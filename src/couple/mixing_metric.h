// SPEC M1's mixing index from a bed at the end of a run (scene metrics.mixing_index): the
// particles' types (wet above the initial liquid content, dry at or below it, the liquid
// and unlisted materials not counted), the sampling spaces' counts and indices, and the
// outputs: summary.json's metrics, DIR/mixing_index_cells.csv, a top view per space.
#pragma once

#include <string>
#include <vector>

#include "dem/state.h"
#include "metrics/mixing_index.h"
#include "metrics/sampling_space.h"
#include "model/model.h"
#include "post/json.h"

namespace tilth::couple {

struct MixingSpaceResult {
  metrics::SamplingSpace space;
  std::vector<metrics::CellCount> counts;
  metrics::MixingIndex index;
  metrics::MixingIndex surface;  // of the particles seen from straight above, same cells
};

struct MixingResult {
  std::vector<MixingSpaceResult> spaces;
  metrics::IndexSpread spread;
  metrics::IndexSpread surface_spread;
  double top = 0.0;                          // m, the cover layer's top (its bottom is top - depth)
  std::vector<metrics::ParticleType> types;  // of every particle of the bed, as counted
};

// Why a tolerance: a solid that never took liquid holds initial_content * mass, whose
// quotient by its mass may be a last digit above initial_content.
constexpr double kWetTolerance = 1e-9;  // relative, on the liquid content

// Type of every particle of `bed` (needs the scene's bed.liquid and a liquid in the state).
std::vector<metrics::ParticleType> particle_types(const model::Model& model, const dem::State& bed);

// Top views are taken at this resolution for the surface index (m per pixel): a quarter of
// the smallest liquid droplet's spent radius, 1.84 mm, and 1/40 of a soil sphere.
constexpr double kSurfacePixel = 0.0005;

// The surface index of `space`: the index of the particles a camera straight above sees
// (metrics/surface_layer.h), in the same cells: what a photograph is compared with.
metrics::MixingIndex surface_index_of(const metrics::SamplingSpace& space, const dem::State& bed,
                                      const std::vector<metrics::ParticleType>& types);

// The sampling spaces of scene.metrics.mixing_index, their cells counted in `bed`;
// `surface0`: the bed's surface at the start (m), the layer's top unless the scene gives one.
MixingResult mixing_index_of(const model::Model& model, const dem::State& bed, double surface0);

// summary.json's entries: mixing_index (the mean), mixing_index_spaces (NAME: I),
// mixing_index_cv, mixing_index_counts (NAME: {dry, wet}), and the surface index's
// mixing_index_surface (the mean) and mixing_index_surface_spaces (NAME: I).
void add_mixing_metrics(const MixingResult& r, post::Json& metrics);

// DIR/mixing_index_cells.csv: one row per sub-cell (space, ix, iy, bounds, counts, I_i).
void write_mixing_cells(const MixingResult& r, const std::string& path);

}  // namespace tilth::couple
