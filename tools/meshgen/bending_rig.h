// The three-point bending rig of SPEC M3 (the straw bending test, docs/models/rigs.md): two
// cylindrical supports 60 mm apart on a base and a cylindrical loading nose on a vertical
// prismatic joint.
#pragma once

#include <map>
#include <string>

#include "m1_model.h"
#include "mesh.h"

namespace tilth::meshgen {

// Sizes in millimetres (docs/models/rigs.md gives the reason for each).
struct BendingRigSizes {
  double span = 60.0;          // mm, between the support axes (SPEC M3)
  double support_r = 5.0;      // mm, support cylinder radius (assumption)
  double nose_r = 5.0;         // mm, loading nose radius (assumption)
  double width = 20.0;         // mm, cylinders' length across the specimen (y)
  double nose_start = 7.0;     // mm, nose's lowest line above the supports' tops at zero
  double base_x = 100.0;       // mm, base plate along the specimen (x)
  double base_thick = 5.0;     // mm, base plate under the supports
  double travel_upper = 30.0;  // mm, the nose joint's limit downwards
  int segments = 64;           // facets of each cylinder (a vertex at top and bottom)
};

struct BendingRig {
  BendingRigSizes s;
  LinkPart base, support_left, support_right, nose;
};

BendingRig build_bending_rig(const BendingRigSizes& s = {});

struct RotaryRigSizes;
// The bending test's nose replaced by the 245 rotary blade's side edge (SPEC M3): the
// blade's section across its edge, edge down at z = 0, along y over the rig's width.
TriMesh blade_edge_nose(const BendingRigSizes& s, const RotaryRigSizes& blade);

// The generated files (STL and URDF), by path relative to the repository root.
std::map<std::string, std::string> generate_bending_rig();

}  // namespace tilth::meshgen
