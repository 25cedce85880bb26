// SPEC M2's seedbed metrics that need no machine: the straw on the surface and its burying
// rate, the surface's flatness, and the soil's fragmentation into clods. Computed from the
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
double surface_height_at(const Particles& p, double x, double y);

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
