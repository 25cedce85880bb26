// SPEC M2's seedbed metrics: the straw on the surface and its burying rate, straw by depth
// layer, fertiliser depth, tillage depth and its stability, the surface's flatness, and the
// soil's fragmentation into clods. Computed from the
// particles (positions, radii, masses, which piece or bond joins them); which particles
// are soil or straw, and where the samples lie, is the caller's (the scene's metric).
//
// Definitions decided here (docs/metrics.md, "M2 seedbed"):
//   - Straw "on the surface": a piece of straw (a clump, or a free sphere of straw) is on
//     the surface when at least one of its spheres is seen from straight above, i.e. owns a
//     pixel of the top view of the sample (the highest sphere top over the pixel's centre,
//     soil and straw alike). A piece with one end out of the soil counts whole: the field
//     method picks up and weighs the pieces it sees. A piece under soil everywhere is buried.
//   - Burying rate Y = (M_before - M_after) / M_before (SPEC M2), M the straw mass on the
//     surface in the samples; NaN when nothing lay on the surface before.
//   - Flatness (SPEC M2): along each line, the surface heights' standard deviation (n - 1)
//     (measured below the line's highest point, which leaves it unchanged); the flatness is
//     the lines' mean.
//   - Clods (SPEC M2, "bonded clusters"): the sample is cut out of the bed (bonds to
//     particles outside it are cut, as digging one does); a clod is a set of particles
//     joined by intact bonds, its size the longest edge of its bounding box (spheres
//     included); a loose particle is a clod of its own diameter. Fragmentation is the mass
//     share of clods smaller than the sieve (40 mm).
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace tilth::metrics {

// An axis-aligned rectangle of the field (m), seen from above.
struct Rect {
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
  bool contains(double x, double y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

// The particles a sample sees: positions (m), radii (m), masses (kg).
struct Particles {
  std::span<const double> x, y, z, radius, mass;
};

// Straw mass (kg) on the surface of `sample`: the pieces (`piece`: equal for the spheres of
// one piece, e.g. a clump's id) with an `is_straw` sphere that owns a pixel (`pixel` m) of
// the top view of all the spheres over the rectangle. Pieces are cut at the sample's edges:
// their spheres with centres inside it count.
double straw_on_surface(const Particles& p, std::span<const std::int64_t> piece,
                        std::span<const std::uint8_t> is_straw, const Rect& sample, double pixel);

// Y = (before - after) / before; NaN when before is 0.
double burying_rate(double before, double after);

// The mean over lines of each line's sample standard deviation of its heights (m); a line
// needs two heights at least.
double surface_flatness(const std::vector<std::vector<double>>& heights_per_line);

// The surface's height at (x, y): the highest sphere top over the point, or NaN with none.
// With a `foot` (m): where a flat horizontal disc of that radius centred over the point,
// lowered from above, comes to rest (a profile meter's foot, which does not fall into the
// gaps between the top spheres as a point does).
double surface_height_at(const Particles& p, double x, double y, double foot = 0.0);

// Straw by depth layer (SPEC M2: a 500 x 500 x 150 mm block, upper 0-50, middle 50-100,
// lower 100-150 mm): the mass (kg) of the `is_straw` spheres whose centres lie in `block`
// (from above) by their depth below `top` (the block's surface, m), each sphere by itself
// (a straw across two layers splits its mass). Spheres above `top` (straw lying on the
// surface) count to the upper layer; below the last layer they are `below`.
struct StrawLayers {
  std::vector<double> mass;  // kg, per layer from the top
  double below = 0.0;        // kg, deeper than the last layer
};
StrawLayers straw_by_layer(const Particles& p, std::span<const std::uint8_t> is_straw,
                           const Rect& block, double top,
                           const std::vector<double>& layer_bottoms = {0.05, 0.10, 0.15});

// Fertiliser depth at points of a fertiliser row (SPEC M2: 5 random points per row; the
// range and the mean): at each point (x, row_y), the mean depth of the fertiliser spheres'
// centres within `half_window` m along travel and `half_band` m across of it below the
// surface there (`surface_height_at` of all the spheres `p`, with `foot`); NaN at a point
// with none.
struct FertiliserDepth {
  std::vector<double> depth;                           // m, per point
  double mean = 0.0, shallowest = 0.0, deepest = 0.0;  // m, over the points that have one
};
FertiliserDepth fertiliser_depth(const Particles& p, const Particles& fertiliser, double row_y,
                                 const std::vector<double>& points_x, double half_window,
                                 double half_band, double foot = 0.0);
// The mean and range of depths per point (NaN points left out), e.g. of several rows.
FertiliserDepth fertiliser_depth_of(std::vector<double> depth);

// Tillage depth at points (SPEC M2: 10 points per band; stability U = (1 - s / mean) x 100 %):
// at each point, the original surface's height there (with `foot`) less the lowest starting height
// of the soil spheres within `half_width` of it (from above) that have moved more than `moved` m
// from where they started (the bottom of the disturbed layer); 0 where nothing moved.
struct TillageDepth {
  std::vector<double> depth;  // m, per point
  double mean = 0.0;          // m
  double stability = 0.0;     // %, U; NaN when the mean is 0
};
TillageDepth tillage_depth(const Particles& start, const Particles& now,
                           const std::vector<std::pair<double, double>>& points, double half_width,
                           double moved, double foot = 0.0);
// The mean and stability of depths per point, e.g. of several bands.
TillageDepth tillage_depth_of(std::vector<double> depth);

struct ClodSizes {
  double fine_share = 0.0;              // -, mass share of clods below the sieve; NaN if empty
  double mass = 0.0;                    // kg, the sample's
  std::vector<double> size, clod_mass;  // m and kg, per clod
};

// The clods of the particles `in_sample` (indices into p) joined by the intact `bonds`
// (index pairs into p); `period_y` > 0: the bed repeats along y with that period (a clod
// across the seam is measured whole).
ClodSizes clods(const Particles& p, std::span<const std::uint32_t> in_sample,
                std::span<const std::pair<std::uint32_t, std::uint32_t>> bonds, double sieve,
                double period_y = 0.0);

}  // namespace tilth::metrics
