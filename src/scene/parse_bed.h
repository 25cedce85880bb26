// Reads the bed: section of a scene (used by parse_scene.cpp).
#pragma once

#include <string>

#include "scene/bed_spec.h"
#include "scene/reader.h"

namespace tilth::scene {

// Paths (bed.file) are resolved against `scene_folder`.
BedSpec read_bed(Reader r, const std::string& scene_folder);

}  // namespace tilth::scene
