// SPEC M4's throwing width and uniformity at a run's end (scene metrics.throwing): from the
// landed record (couple/landing.h) and what still lies at rest in the bed, the metrics in
// summary.json, the bins as CSV, every landed piece as CSV, and the sampled stretch from
// above coloured by landed mass.
#pragma once

#include <string>
#include <vector>

#include "couple/landing.h"
#include "metrics/throwing.h"
#include "model/model.h"
#include "post/json.h"

namespace tilth::couple {

struct ThrowingResult {
  std::vector<LandedPiece> landed;  // every landed piece, stretch or not
  metrics::ThrowingWidth width;     // of the pieces in the stretch
  metrics::ThrowingUniformity uniformity;
  double in_stretch = 0.0;   // kg, landed in the stretch of travel
  double outside = 0.0;      // kg, landed before or after the stretch
  double not_landed = 0.0;   // kg, clumps of the material still in the bed, not at rest
  double left_domain = 0.0;  // kg, every particle that left the domain (State::removed_mass)
};

ThrowingResult throwing_of(const model::Model& m, const Landing& landing, const dem::State& bed);
// summary.json metrics: throwing_width_m, throwing_uniformity (a fraction), the bin masses
// and the mass balance (kg).
void add_throwing_metrics(const ThrowingResult& r, post::Json& metrics);
// DIR/throwing_width_bins.csv, DIR/throwing_uniformity_bins.csv, DIR/landed.csv.
void write_throwing_csv(const model::Model& m, const ThrowingResult& r, const std::string& dir);
// DIR/throwing.png: the stretch from above (travel left to right, the throw downwards), one
// square of bin_width per cell coloured by the landed mass in it.
void write_throwing_view(const model::Model& m, const ThrowingResult& r, const std::string& path);

}  // namespace tilth::couple
