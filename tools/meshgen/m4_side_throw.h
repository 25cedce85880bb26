// SPEC M4's side-throwing device, as far as the scene needs it: the double-flight screw
// conveyor in its trough with the outlet at the left end, and the throwing wheel under the
// outlet with one rubber blade (the scene's machine.patterns makes 2, 3 or 4 of it), open
// all round (SPEC names no casing; one with rigid blades shears stalk at its lip). The
// crushing rotor is left out: the scene's three stalk factories stand for its output.
#pragma once

#include <map>
#include <string>

#include "m1_model.h"

namespace tilth::meshgen {

// Sizes in mm. Frame origin on the conveyor axis at the middle of the working width; x
// travel, y left (the conveyor carries to +y), z up.
struct M4Layout {
  double width = 2100.0;         // SPEC M4 working width: the trough's feed length
  double screw_d = 310.0;        // SPEC M4
  double shaft_d = 90.0;         // SPEC M4
  double pitch = 310.0;          // SPEC M4
  double clearance = 16.0;       // SPEC M4, flight tip to trough
  double flight_t = 4.0;         // assumed: 4 mm steel flights
  double wall_t = 4.0;           // assumed: 4 mm steel trough
  double back_wall_top = 400.0;  // assumed: the trough's rear wall and cover, above the axis
  double housing_front = 420.0;  // assumed: the rotor housing's front wall, ahead of the axis
  // Assumed: the housing's floor slopes down into the trough, steeper than stalk on steel
  // stays put (atan 0.45 = 24.2 deg). A level floor at the axis' height (runs A to D) held
  // 1.75 kg of the 3.8 kg in the machine at 2.5 s, out of the flights' reach.
  double housing_floor_slope_deg = 30.0;
  // Assumed: the outlet, the trough's bottom open full width, all of it past the flights'
  // end (over two stalk lengths, so that no stalk is pinned between them and the end
  // wall). With the flights 155 mm into it they flung the stalk over the outlet up to the
  // cover, and a stalk jammed at their end went to 77 m/s (run C, t = 2.99 s).
  // Over two stalk lengths (2 x 126 mm) and the disc's diameter.
  double outlet_len = 280.0;
  double screw_into_outlet = 0.0;  // the flights end where the outlet begins
  double axis_height = 650.0;      // assumed: conveyor axis above the ground
  double disc_d = 280.0;           // SPEC M4
  double disc_t = 8.0;             // assumed
  double disc_height = 250.0;      // SPEC M4: the disc above the ground
  double blade_r_in = 30.0;        // assumed: the blade from the hub ...
  double blade_h = 80.0;           // assumed: ... 80 mm tall ...
  double blade_t = 10.0;           // assumed: ... 10 mm thick rubber
  // Assumed: the duct under the outlet ends +/- these about the wheel's axis (x, y) and
  // funnel_gap above the blades. A funnel narrowing to 200 x 200 mm (runs A to E) held
  // 0.9 kg of stalk bridged across its mouth at 1.73 s (run E): 126 mm rods arch over an
  // opening of less than two lengths. Now its walls are upright (the U's 45 deg edges are
  // 121 mm either side of the axis).
  // Its lower edge ends more than a stalk's length (126 mm) above the blades: 30 mm above
  // them, a stalk standing in the duct on the disc was caught between a blade and the edge
  // and driven 0.9 of a radius into the blade (run H, t = 2.06 s), as at a casing's lip.
  double funnel_half_x = 121.0;
  double funnel_half_y = 140.0;
  double funnel_gap = 135.0;
  double rubber_density = 1200.0;  // kg/m^3, assumed
  int segments = 72;
};

struct M4Machine {
  M4Layout lay;
  LinkPart frame, screw, wheel, blade;
  Vec3 screw_origin = Vec3::Zero();         // m, in the frame
  Vec3 wheel_origin = Vec3::Zero();         // m, in the frame: the disc's top face on its axis
  double outlet_y0 = 0.0, outlet_y1 = 0.0;  // mm
};

M4Machine build_m4_machine(const M4Layout& lay = {});
std::map<std::string, std::string> generate_m4_machine();
std::string m4_machine_report_text(const M4Machine& m);

}  // namespace tilth::meshgen
