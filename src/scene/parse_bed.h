// Reads the bed: section of a scene (used by parse_scene.cpp).
#pragma once

#include <array>
#include <string>

#include "scene/bed_spec.h"
#include "scene/reader.h"

namespace tilth::scene {

// Paths (bed.file) are resolved against `scene_folder`.
BedSpec read_bed(Reader r, const std::string& scene_folder);

// A box {lo, hi} (m), hi above lo in every axis (bed.fill, bed.clamps, output.regions).
std::array<Vec3, 2> read_box(Reader r);

}  // namespace tilth::scene
