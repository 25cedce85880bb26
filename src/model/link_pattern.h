// Circular patterns of links (machine.patterns): copies of a link on a fixed joint, turned
// evenly about its parent's joint axis, so that a count (the M4 wheel's blades) is a scene
// parameter and the URDF holds one copy.
#pragma once

#include <vector>

#include "model/machine.h"
#include "scene/spec.h"

namespace tilth::model {

// The links each pattern made: the original first, then its copies NAME_2 .. NAME_count.
struct PatternLinks {
  int original = -1;
  std::vector<int> copies;
};

// Adds count - 1 copies of the pattern's link (with its collision and visual geometry,
// mass and inertia) on copies of its fixed joint, the k-th turned by k 360/count deg about
// the axis of the parent link's own joint through the parent's origin. Throws InputError at
// the pattern when the link is missing, not on a fixed joint, or its parent does not turn.
std::vector<PatternLinks> apply_patterns(Machine& m, const std::vector<scene::PatternSpec>& specs);

}  // namespace tilth::model
