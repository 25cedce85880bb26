// Simple machine models for the coupling scenes and tests (docs/models/rigs.md): a flat
// tine on a frame, a press roller on a swinging arm, a block and a wheel on an axle.
#pragma once

#include <map>
#include <string>

#include "m1_model.h"
#include "mesh.h"

namespace tilth::meshgen {

// Sizes in millimetres (docs/models/rigs.md gives the reason for each).
struct RigSizes {
  // Tine rig.
  double tine_width = 100.0;   // mm, across travel (y)
  double tine_thick = 10.0;    // mm, along travel (x)
  double tine_height = 400.0;  // mm, lower edge at z = 0
  double toolbar = 60.0;       // mm, square toolbar section (x and z)
  double toolbar_len = 300.0;  // mm, along y
  // Press roller rig.
  double arm_length = 500.0;     // mm, pivot P to roller axis R
  double arm_angle_deg = 30.0;   // deg, P->R below the horizontal, trailing (-x), zero pose
  double arm_lower_deg = -20.0;  // deg, joint limit (roller further down)
  double arm_upper_deg = 15.0;   // deg, joint limit (roller up)
  double arm_plate_r = 25.0;     // mm, half-width of the arm side plates
  double arm_plate_t = 15.0;     // mm, side plate thickness (y)
  double arm_plate_y = 205.0;    // mm, inner face of each side plate, |y|
  double pivot_tube_r = 25.0;    // mm, cross tube at P joining the side plates
  double roller_r = 150.0;       // mm, outer radius (300 mm diameter)
  double roller_len = 400.0;     // mm, along y
  double roller_wall = 20.0;     // mm, shell wall and end plate thickness
  double press_bar = 60.0;       // mm, frame bar section
  double press_bar_len = 500.0;  // mm, frame bar along y
  double press_bar_z = 70.0;     // mm, frame bar centre above P
  double lug_t = 15.0;           // mm, frame lug thickness (y)
  double lug_y = 222.0;          // mm, inner face of each lug, |y|
  // Block.
  double block_x = 200.0, block_y = 200.0, block_z = 100.0;  // mm
  // Wheel rig.
  double wheel_r = 200.0;      // mm, vertex radius (400 mm diameter)
  double wheel_width = 100.0;  // mm, along y
  double axle_side = 40.0;     // mm, square section of the axle stubs (x and z)
  double axle_y0 = 60.0;       // mm, inner end of each axle stub, |y|
  double axle_y1 = 120.0;      // mm, outer end of each axle stub, |y|
  int roller_segments = 96;    // facets of the roller circle
  int wheel_segments = 96;     // facets of the wheel circle
  int small_segments = 32;     // facets of the arm's pivot tube and half-discs (x2)
};

// All rig parts (meshes in their link frames, mm; mass properties SI).
struct Rigs {
  RigSizes s;
  LinkPart tine_frame, tine, tine_50mm;
  LinkPart press_frame, arm, roller;
  LinkPart block;
  LinkPart axle, wheel;
  // Roller axis in the arm (and frame) link at the zero pose, m.
  double roller_x = 0.0, roller_z = 0.0;
};

Rigs build_rigs(const RigSizes& s = {});

// Every generated rig file, by path relative to the repository root.
std::map<std::string, std::string> generate_rigs();

// The rig figures printed by `tilth_meshgen --report` (quoted in docs/models/rigs.md).
std::string rigs_report_text(const Rigs& r);

}  // namespace tilth::meshgen
