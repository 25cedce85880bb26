// SPEC M4's throwing metrics (the side-throwing cotton-stalk device): how far the throwing
// wheel spreads the chopped stalk across the field, and how evenly along travel. Computed
// from the landed stalk's positions and masses; which stalk has landed is the caller's
// choice (the scene's metric decides and documents it).
//
// Throwing width (SPEC M4): bins `bin_width` (25 mm) wide along the throw direction, side
// by side outward from the throw's origin line (82 of them: 2.05 m), each as long as the
// sampled stretch of travel (5 m); the mass is accumulated outward from the origin and the
// width is the distance at which 95 % of the thrown mass is reached. Decided here:
//   - the thrown mass is what lies in the bins (as trays on the field would catch it); mass
//     beyond the last bin or behind the origin line is reported, not counted;
//   - the width is the outer edge of the bin in which the cumulative mass first reaches
//     95 % (a tray measurement resolves no finer than a bin), so it is a multiple of the
//     bin width; with nothing in the bins it is NaN.
// Uniformity (SPEC M4): 5 bins along travel (1000 x 2000 mm each), M_l their masses,
//   Y = (1 - s / mean) * 100 %,  s = sqrt(sum_l (M_l - mean)^2 / (L - 1))  (SPEC's / 4);
// NaN when the bins hold nothing.
#pragma once

#include <vector>

namespace tilth::metrics {

struct ThrowingWidth {
  double width = 0.0;            // m, a multiple of bin_width; NaN when the bins are empty
  double thrown = 0.0;           // kg, in the bins
  double short_of_origin = 0.0;  // kg, at a distance < 0 (behind the origin line)
  double beyond = 0.0;           // kg, past the last bin
  std::vector<double> bin_mass;  // kg, per bin from the origin outward
};

// `distance` (m, from the origin line along the throw direction) and `mass` (kg) of each
// landed piece; `bins` bins of `bin_width` (m).
ThrowingWidth throwing_width(const std::vector<double>& distance, const std::vector<double>& mass,
                             double bin_width = 0.025, int bins = 82, double share = 0.95);

struct ThrowingUniformity {
  double percent = 0.0;          // Y, %; NaN when the bins hold nothing
  std::vector<double> bin_mass;  // kg, per bin along travel
};

// The uniformity of the masses of consecutive bins along travel (SPEC: 5 of 1000 mm).
ThrowingUniformity throwing_uniformity(const std::vector<double>& bin_mass);

// Sums `mass` into `bins` bins of `length` (m) along travel from `start` (m) by `position`
// (m along travel); pieces outside are left out.
std::vector<double> bins_along(const std::vector<double>& position, const std::vector<double>& mass,
                               double start, double length, int bins);

}  // namespace tilth::metrics
