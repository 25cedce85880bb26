// Pictures of the mixing index's sampling spaces: the counted particles of a space drawn
// wet in a dye blue and dry in soil brown, from straight above (DIR/mixing_index/NAME.png,
// with the space's index written on it) or from an oblique camera as a field photograph
// would see the frame (the photo-index tests).
#pragma once

#include <string>
#include <vector>

#include "couple/mixing_metric.h"
#include "render/renderer.h"

namespace tilth::couple {

struct SpaceViewOptions {
  // Camera: straight down (orthographic) when false; else from `eye` towards the space's
  // centre on the surface, perspective.
  bool oblique = false;
  Vec3 eye = Vec3::Zero();  // m, world
  double fov_deg = 40.0;
  int width = 1475;         // px
  int height = 340;         // px
  double brightness = 1.0;  // colours times this (a second lighting level)
  bool grid = true;         // the sub-cells' outlines
  // Draw every particle of the bed, not only the space's: a photo sees the ground around
  // the frame, and the bed around hides the space's sides and its layer's bottom.
  bool whole_bed = false;
  std::string text;  // overlay
};

inline constexpr render::Rgb8 kDyeBlue{35, 70, 190};
inline constexpr render::Rgb8 kSoilBrown{150, 108, 66};
inline constexpr render::Rgb8 kNotCounted{200, 190, 150};  // straw, droplets: pale

// The frame of one space; keeps pointers into `arrays`, which must outlive it.
struct SpaceViewArrays {
  std::vector<double> x, y, z, r;
  std::vector<render::Rgb8> rgb;
};
render::Frame space_view(const MixingSpaceResult& space, double surface, const dem::State& bed,
                         const std::vector<metrics::ParticleType>& types,
                         const SpaceViewOptions& options, SpaceViewArrays& arrays);

// DIR/mixing_index/NAME.png for every space, top-down, the index written on it.
void write_mixing_views(const MixingResult& r, const dem::State& bed, const std::string& folder);

}  // namespace tilth::couple
