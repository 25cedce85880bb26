// Signals made fit to plot: thinned to what a chart can show without losing a peak, and
// folded over a crank's turns.
#pragma once

#include <cstddef>
#include <vector>

namespace tilth::report {

struct XY {
  std::vector<double> x, y;
};

// At most 2 * buckets points: the first and last points, and in each of `buckets` equal
// runs of points its lowest and highest, in x order. Shorter series come back whole.
XY min_max_thin(const std::vector<double>& x, const std::vector<double>& y, std::size_t buckets);

// A signal against the crank angle: the rows with t >= from, binned by angle modulo one
// turn (degrees, `bins` equal bins from 0), with the mean, min and max of each bin. Bins
// with no row are NaN. `turns` counts the whole and partial turns the rows covered.
struct CrankCycle {
  std::vector<double> angle_deg;  // bin centres
  std::vector<double> mean, min, max;
  double turns = 0.0;
};
CrankCycle fold_by_angle(const std::vector<double>& t, const std::vector<double>& angle_rad,
                         const std::vector<double>& value, double from, std::size_t bins);

}  // namespace tilth::report
