// couple/region_mass: output.regions, the mass of the bed's particles whose centres lie in
// a box fixed in space or carried by a machine link (a machine's hold-up: what is in its
// trough, hopper or duct at each logged row).
#pragma once

#include "core/vec.h"
#include "dem/model.h"
#include "dem/state.h"

namespace tilth::couple {

// kg of the particles whose centre, taken into the box's frame (`to_box`: world -> that
// frame), lies in `box`.
double mass_in_box(const dem::State& bed, const Iso3& to_box, const dem::Box& box);

}  // namespace tilth::couple
