// Which particles a camera straight above sees: a height map of the sampling space's
// footprint (the top of every sphere over each pixel) and the particle that owns each
// pixel. What a photograph of the ground can see is this surface, not the 100 mm layer:
// the surface index (the index of the visible particles) is what a photo is compared with.
#pragma once

#include <functional>
#include <span>
#include <vector>

#include "metrics/sampling_space.h"

namespace tilth::metrics {

// The top view of the rectangle [x0, x1) x [y0, y1) at about `pixel` m per pixel: for each
// pixel (row-major, iy * nx + ix) the particle whose sphere top is highest over the pixel's
// centre among those `counted`, or -1 over none.
std::vector<long> top_view_owners(double x0, double x1, double y0, double y1, double pixel,
                                  std::span<const double> x, std::span<const double> y,
                                  std::span<const double> z, std::span<const double> radius,
                                  const std::function<bool(std::size_t)>& counted);

// True for the particles (of a counted type) that own at least one pixel of the top view
// of `space`'s x-y footprint at `pixel` m per pixel; spheres of any height take part.
std::vector<bool> visible_from_above(const SamplingSpace& space, double pixel,
                                     std::span<const double> x, std::span<const double> y,
                                     std::span<const double> z, std::span<const double> radius,
                                     std::span<const ParticleType> type);

}  // namespace tilth::metrics
