// param_limits: the values a model accepts for a scene parameter (SPEC M4: 2 to 4 blades,
// a wheel that turns), checked once the parameters are read.
#pragma once

#include "scene/reader.h"

namespace tilth::scene {

// Reads `param_limits.NAME: {min, max}` (inclusive) and `above` (exclusive), each in the
// parameter's own unit, and throws InputError at the parameter's value (its file position,
// or the --set that gave it) when the value is outside them.
void check_param_limits(const Document& doc, Reader& root);

}  // namespace tilth::scene
