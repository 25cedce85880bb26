// The whole M1 machine (SPEC M1): six shovel units on one crankshaft, the straw-blocking
// grid and the press roller on its swinging arm, as one URDF (docs/models/m1_machine.md).
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "m1_model.h"
#include "test_rigs.h"

namespace tilth::meshgen {

// Layout in millimetres and degrees (assumptions; docs/models/m1_machine.md gives each).
struct M1MachineLayout {
  int units = 6;              // 6 x 225 mm = SPEC's 1350 mm; one bottom nozzle each
  double unit_pitch = 225.0;  // mm, across travel (y)
  double shaft_r = 25.0;      // mm, crankshaft between the units' crank hubs
  double gearbox_x = 200.0, gearbox_y = 160.0, gearbox_z = 200.0;  // mm, solid box
  double beam_half = 795.0;  // mm, main beam along y, |y| <= beam_half
  // Straw-blocking grid: round bars, axis inclined back from the vertical.
  double grid_x = -420.0;       // mm, bars' lower ends behind A
  double grid_z0 = -400.0;      // mm, bars' lower ends (111 mm above the start surface)
  double grid_z1 = 0.0;         // mm, bars' upper ends (on the grid's top rail)
  double grid_tilt_deg = 20.0;  // deg, the top leans back (-x) from the vertical
  double grid_bar_r = 10.0;     // mm, bar radius (20 mm bars)
  double grid_pitch = 60.0;     // mm, centre to centre: 40 mm gaps, two soil diameters
  double grid_half = 690.0;     // mm, bars within |y| <= grid_half
  // Press roller on its arm (the rig's, made 1400 mm long): arm pivot P in the frame.
  double pivot_x = -650.0;     // mm
  double pivot_z = -80.0;      // mm: roller bottom 30 mm above the start surface
  double roller_len = 1400.0;  // mm, covers the 1350 mm worked width
  double rail_y = 800.0;       // mm, |y| of the two side rails (beam to the roller's pivot)
};

struct M1Machine {
  M1MachineLayout lay;
  M1Unit unit;                          // the unit's linkage and parts (one unit, at y = 0)
  std::vector<double> unit_y;           // mm, unit centre planes
  std::vector<int> pair;                // 1 innermost (next to the gearbox) .. 3 outermost
  std::vector<double> phase;            // rad, crank angle of each unit at the zero pose
  LinkPart frame, grid, arm, roller;    // one each
  std::vector<LinkPart> cranks;         // one per unit (the crankshaft's share)
  Rigs press;                           // roller parts (arm, roller) in their link frames
  double pivot_x = 0.0, pivot_z = 0.0;  // m, arm pivot P in the frame
  int grid_bars = 0;
};

// Pair of unit k (0-based, counted along +y): pairs are symmetric about the gearbox.
int unit_pair(int k, int units);

M1Machine build_m1_machine(const M1MachineLayout& lay = {});

// Every generated file of the machine, by path relative to the repository root.
std::map<std::string, std::string> generate_m1_machine();

// The machine figures printed by `tilth_meshgen --report` (quoted in the model's page).
std::string m1_machine_report_text(const M1Machine& m);

}  // namespace tilth::meshgen
