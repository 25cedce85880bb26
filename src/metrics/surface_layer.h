// Which particles a camera straight above sees: a height map of the sampling space's
// footprint (the top of every sphere over each pixel) and the particle that owns each
// pixel. What a photograph of the ground can see is this surface, not the 100 mm layer:
// the surface index (the index of the visible particles) is what a photo is compared with.
#pragma once

#include <span>
#include <vector>

#include "metrics/sampling_space.h"

namespace tilth::metrics {

// True for the particles (of a counted type) that own at least one pixel of the top view
// of `space`'s x-y footprint at `pixel` m per pixel; spheres of any height take part.
std::vector<bool> visible_from_above(const SamplingSpace& space, double pixel,
                                     std::span<const double> x, std::span<const double> y,
                                     std::span<const double> z, std::span<const double> radius,
                                     std::span<const ParticleType> type);

}  // namespace tilth::metrics
