// An M2 blade file (tools/meshgen/m2_blades.yaml): the inputs of SPEC M2's general rule for
// each blade's side edge, read and checked so that a rule with no solution is refused at the
// key that causes it (file:line:column), before any mesh is made.
#pragma once

#include <string>

#include "m2_rotor.h"

namespace tilth::meshgen {

// Reads `path` into the layout's blades (and its tillage depth, the deep blade's b); throws
// InputError with the offending key's position when a blade has no spiral or no place on the
// rotor (the checks in m2_blade_file.cpp).
M2Layout read_m2_blade_file(const std::string& path);

}  // namespace tilth::meshgen
