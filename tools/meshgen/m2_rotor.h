// SPEC M2's stubble-burying, anti-blocking deep-fertilising rotary device: the rotor (a
// 150 mm tube with deep and shallow curved blades and straight anti-blocking blades in 17
// bands), the rhombic fertilising shovels behind the seedbed bands and the levelling board,
// generated from SPEC's formulas (docs/models/m2_rotor.md gives every assumption).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "m1_model.h"

namespace tilth::meshgen {

// SPEC M2's general rule for a blade's side edge, the Archimedes spiral rho = rho_a + c theta
// (mm, theta in rad, growing backwards from the edge's start): rho_a is the radius, about the
// rotor axis, of the point where the previous cut's track (the tip circle of radius R at
// tillage depth b, one cutting pitch S back) meets the soil surface,
//   rho_a = sqrt(R^2 + S^2 - 2 S sqrt(2 R b - b^2)),
// and c sets the sliding angle tau (between the edge and the radius, tan tau = rho / c) to
// tau_n at the end radius rho_b: c = rho_b / tan(tau_n).
double spiral_start_radius(double R, double S, double b);
double spiral_coefficient(double rho_b, double tau_n_deg);

// One blade shape, in mm and degrees. The edge runs radially from the tube (r_root) to
// rho_a, then along the spiral to rho_b; the plate trails `plate_width` behind it. A curved
// blade's tip bends sideways into a front part `working_width` wide (the plate included).
struct BladeShape {
  double rho_a = 0.0;             // mm, the spiral's start
  double c = 0.0;                 // mm/rad
  double rho_b = 0.0;             // mm, the spiral's end: the blade's tip radius
  double working_width = 0.0;     // mm along the shaft; 0: a straight (flat) blade
  double plate_width = 50.0;      // mm, the plate behind its edge (assumed)
  double thick = 7.0;             // mm (assumed)
  double edge = 0.5;              // mm, the ground edge
  double edge_angle_deg = 40.0;   // deg, between the edge's two bevels (SPEC: straight blade)
  double front_slide_deg = 45.0;  // deg, the front part's edge against the shaft's line
                                  // (SPEC: concave front edge, 35-55 deg)
  double front_thick = 7.0;       // mm, the front part's plate, radially (assumed)
};

// SPEC M2's three blades (the side-edge spirals from the general rule; the depths b it
// needs are the tillage depth 150 mm for the deep blade and, for the shallow blade, the
// 114.3 mm that its published spiral implies: docs/models/m2_rotor.md).
BladeShape deep_blade();
BladeShape shallow_blade();
BladeShape straight_blade();

// A curved blade from SPEC's rule: tip radius R, cutting pitch S at tillage depth b, the
// spiral ending at the tip with sliding angle tau_n, and its working width (mm, deg).
BladeShape curved_blade(double R, double S, double b, double working_width, double tau_n_deg);

// The three blade shapes a machine is built with: SPEC M2's by default, or those of a blade
// file (m2_blade_file.h).
struct M2Blades {
  BladeShape deep = deep_blade();
  BladeShape shallow = shallow_blade();
  BladeShape straight = straight_blade();
  // The shape of a BladePlace's kind ("deep", "shallow" or "straight").
  const BladeShape& of(const std::string& kind) const;
};

// Angle (rad) of a blade's edge at radius r, behind the edge's start (>= 0).
double blade_edge_lag(const BladeShape& b, double r);

// A blade on the rotor: its plate's mid-plane at `y` (mm), its front part bending towards
// +y (bend = +1, a left-hand blade), -y (-1, right-hand) or none (0), and the angle of its
// edge's start (deg, in the rotor's turning sense from straight down at the zero pose).
struct BladePlace {
  const char* kind;  // "deep", "shallow" or "straight"
  double y;
  int bend;
  double phase_deg;
};

// Sizes in mm. Frame origin on the rotor axis at the machine's centre plane; x travel,
// y left, z up. The rotor turns up-cut: its joint's axis is -y, so a positive speed moves
// the blades at the bottom forwards (+x).
struct M2Layout {
  double shaft_d = 150.0;        // SPEC M2
  double seedbed_band = 100.0;   // SPEC M2
  double stubble_band = 150.0;   // SPEC M2
  int seedbed_bands = 8;         // SPEC M2
  double half_offset_deg = 5.0;  // SPEC M2, the right half against the left
  double depth = 150.0;          // SPEC M2 tillage depth: the soil surface R - depth below the axis
  M2Blades blades;               // SPEC M2's (the deep blade's depth b is `depth`)
  // The fertilising shovels (one behind each seedbed band).
  double shovel_arc_r = 255.0;      // SPEC M2, concentric with the rotor
  double shovel_angle_deg = 75.0;   // SPEC M2, between the two side faces
  double shovel_width = 30.0;       // mm across y (assumed)
  double shovel_tip_depth = 180.0;  // mm below the soil surface (assumed)
  double edge_tau_a_deg = 40.0;     // SPEC M2, ground-breaking edge
  double edge_k = -1.0;             // SPEC M2
  double edge_r_a = 120.0;          // SPEC M2
  double edge_r_b = 209.0;          // SPEC M2
  double tube_bend_deg = 32.0;      // SPEC M2, the fertiliser tube against the vertical
  double tube_d = 25.0;             // mm, the tube's bore (assumed)
  // The levelling board behind the shovels (assumed: SPEC names it only).
  double board_x = -420.0;       // mm behind the axis, its front face
  double board_height = 120.0;   // mm
  double board_thick = 8.0;      // mm
  double board_clearance = 0.0;  // mm above the soil surface, its lower edge
  double frame_bar = 60.0;       // mm square, the bar that carries shovels and board (assumed)
  double bar_x = -300.0;         // mm, its centre behind the axis (assumed, clear of the
  double bar_z = 230.0;          // mm, ... straight blades' 310 mm) and above it
  int segments = 72;
};

// Which part of the rotor to build: the whole width, or the strip of one seedbed band and
// the stubble band to its left (y = y0 .. y0 + 250 mm) that a periodic bed repeats.
enum class M2Extent { whole, strip };

struct M2Machine {
  M2Layout lay;
  M2Extent extent = M2Extent::whole;
  double y_lo = 0.0, y_hi = 0.0;   // mm, the rotor's (and the strip's) extent
  std::vector<BladePlace> blades;  // the strip's (or the whole rotor's) own
  // The strip only: the neighbours' blades copied into its parts past the seams.
  std::vector<BladePlace> copies;
  std::vector<double> shovel_y;  // mm, the shovels' mid-planes
  LinkPart frame, rotor;
};

// The bands' layout from the centre plane outwards (mm, y0 .. y1 and kind), the blades in
// them and their phases (the assumptions in docs/models/m2_rotor.md).
std::vector<BladePlace> m2_blade_layout(const M2Layout& lay);
// Seedbed band centres (mm).
std::vector<double> m2_seedbed_centres(const M2Layout& lay);

M2Machine build_m2_machine(M2Extent extent, const M2Layout& lay = {});
std::map<std::string, std::string> generate_m2_machine(const M2Layout& lay = {});
std::string m2_machine_report_text(const M2Machine& m);

// The ground-breaking edge's curve, r = r_a (sin(tau_a + k theta) / sin(tau_a))^(1/k)
// (SPEC M2), at theta (rad).
double sine_exponential_radius(double r_a, double tau_a_deg, double k, double theta);

}  // namespace tilth::meshgen
