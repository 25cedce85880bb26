// Planar kinematics of the M1 crank-rocker four-bar with its three-hinge shovel member
// (SPEC.md, M1 "Mechanism"): positions, the mount angle, and the cycle analysis.
#pragma once

#include "mesh.h"

namespace tilth::meshgen {

// Lengths in metres. Angles in the x-z plane are counter-clockwise with x (travel) to the
// right and z up, which is a positive rotation about -y: every joint axis is (0 -1 0).
struct FourBar {
  double a = 0.121;   // m, crank A-B
  double b = 0.314;   // m, coupler B-C
  double c = 0.314;   // m, rocker C-D
  double d = 0.422;   // m, frame A-D
  double be = 0.597;  // m, B to tip E along B->C extended (SPEC's B'E)
  double psi = 0.0;   // rad, A->D measured from straight down, positive towards +x (travel)
  int branch = 1;     // +1: C to the left of B->D (x right, z up); -1: to the right
};

// Positions (x, z) in metres in the frame link (origin A, world-aligned axes).
struct FourBarPose {
  Pt2 a, b, c, d, e;
  double crank = 0.0;    // rad, in-plane angle of A->B
  double coupler = 0.0;  // rad, in-plane angle of B->C
  double rocker = 0.0;   // rad, in-plane angle of D->C
};

// In-plane angle of A->D.
double frame_angle(const FourBar& fb);

// Pose at crank joint angle theta (SPEC's theta: the angle from A->D to A->B, counted in
// the direction of positive crank rotation).
FourBarPose pose(const FourBar& fb, double theta);

// Height of E above A at theta; its maximum over a revolution (dense sampling, then
// golden-section refinement) and where it occurs.
double tip_height(const FourBar& fb, double theta);
double max_tip_height(const FourBar& fb, double* theta_at_max);
double min_tip_height(const FourBar& fb, double* theta_at_min);

// Mount angle psi for which the highest point of E is at the height of D
// (SPEC: "when the member is at its top position, E is at the height of hinge D"),
// by bisection on [lo, hi] (the sign of max z_E - z_D must change there).
double solve_mount_angle(FourBar fb, double lo, double hi);

// Figures of one crank revolution.
struct CycleReport {
  double e_z_max = 0, e_z_min = 0;         // m, height of E above A
  double e_x_max = 0, e_x_min = 0;         // m
  double theta_top = 0, theta_bottom = 0;  // rad, crank angle of E's highest/lowest point
  // Entry angle: angle between the shovel head axis (F->E) and the horizontal, minimum
  // over the crank angles where E is within `band` of its lowest point.
  double head_angle_min = 0, head_angle_max = 0;  // rad
  // Angle of E's path (relative to the frame) below the horizontal, same crank angles.
  double path_angle_min = 0;                          // rad
  double e_vx_in_band_min = 0, e_vx_in_band_max = 0;  // m/rad, dx_E/dtheta in the band
  // At entry: E descending through (lowest point + band), i.e. the soil surface when the
  // lowest point is at the working depth.
  double theta_entry = 0;           // rad
  double head_angle_entry = 0;      // rad, head axis to the horizontal
  double path_angle_entry = 0;      // rad, E's path relative to the frame, below horizontal
  double path_angle_entry_abs = 0;  // rad, E's path relative to the soil (travel and crank
                                    // speed of CycleReport's arguments), below horizontal
  double pressure_spec_max = 0;     // rad, max of SPEC's alpha formula
  double pressure_std_max = 0;      // rad, max of |90 deg - transmission angle BCD|
  // Crank-coupler collinear positions (extended and overlapped).
  double theta_extended = 0, theta_overlapped = 0;  // rad
  double c_z_extended = 0, c_z_overlapped = 0;      // m
  double e_z_extended = 0, e_z_overlapped = 0;      // m
};

// travel: m/s forward speed; omega: rad/s crank speed (for the absolute path angle).
CycleReport analyse_cycle(const FourBar& fb, double band, int samples, double travel, double omega);

// SPEC's pressure angle: l = sqrt(a^2 + d^2 - 2 a d cos theta),
// alpha = |acos((l^2 + c^2 - b^2) / (2 l c)) - acos((d^2 + l^2 - a^2) / (2 d l))|.
double spec_pressure_angle(const FourBar& fb, double theta);

}  // namespace tilth::meshgen
