// SPEC M3's rotary cutting rig (docs/models/rigs.md, "Rotary cutting rig"): a rotary tillage
// blade of 245 mm rotary radius on a shaft along y, and a carriage on a vertical prismatic
// joint (the cam's feed) that carries the straws' clamps under the shaft.
#pragma once

#include <map>
#include <string>

#include "m1_model.h"
#include "mesh.h"

namespace tilth::meshgen {

// Sizes in millimetres and degrees (docs/models/rigs.md gives the reason for each).
struct RotaryRigSizes {
  double r_in = 80.0;          // mm, where the side part leaves the flange
  double r_out = 245.0;        // mm, the blade's rotary radius (a "245" blade)
  double width = 50.0;         // mm, the side part across (along the turn)
  double thick = 7.0;          // mm, the plate
  double edge = 0.5;           // mm, the ground side edge
  double bevel = 10.0;         // mm, from the edge to the plate's full thickness
  double slip_deg = 40.0;      // deg, the side edge's angle to the radius at r_ref
  double r_ref = 165.0;        // mm, where slip_deg holds and the start angle is taken
  double start_deg = 20.0;     // deg, the edge at r_ref behind the bottom line at zero
  double flange_r = 85.0;      // mm, the flange disc the blade is bolted to
  double flange_thick = 8.0;   // mm
  double hub_r = 30.0;         // mm, the shaft's hub
  double hub_len = 60.0;       // mm
  double carriage_z = -200.0;  // mm, the feed joint's origin below the shaft
  double feed_travel = 10.0;   // mm, the cam's lift (the joint's upper limit)
  int stations = 67;           // along the side part (every 2.5 mm of radius)
  int segments = 64;           // facets of the flange and the hub
};

struct RotaryRig {
  RotaryRigSizes s;
  LinkPart base, blade, carriage;
};

// The blade's side edge at radius r (mm): its angle (rad) ahead of the bottom line at the
// zero pose (negative: behind it). An Archimedes spiral swept back by slip_deg at r_ref.
double rotary_edge_angle(const RotaryRigSizes& s, double r);

RotaryRig build_rotary_rig(const RotaryRigSizes& s = {});

// The generated files (STL and URDF), by path relative to the repository root.
std::map<std::string, std::string> generate_rotary_rig();

}  // namespace tilth::meshgen
