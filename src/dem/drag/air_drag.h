// Still air's drag on particles in flight (SPEC M4: F = -(C_a S rho_air / 2) |v| v, C_a =
// 0.36 for chopped cotton stalk): quadratic in the speed, opposite to the velocity, on the
// materials the scene gives a coefficient (the rest feel none). S is the area the particle
// shows the motion: pi r^2 for a sphere; for a line clump (straw, stalk) the capsule of its
// end spheres seen at its angle to the motion. The drag acts through the centre of mass
// (a symmetric body in uniform flow: no net torque; the rotation is not damped by the air).
#pragma once

#include <vector>

#include "core/vec.h"

namespace tilth::dem {

class Model;
struct State;
struct ClumpTemplate;

struct DragSpec {
  double air_density = 1.205;       // kg/m^3, dry air at 20 deg C and 1 atm
  std::vector<double> coefficient;  // -, C_a by material index (0: the material feels none)
};

// A line clump as drag sees it: a capsule along `axis` (body frame, unit) of `radius`, its
// end centres `span` apart.
struct DragShape {
  Vec3 axis = Vec3::UnitX();
  double span = 0.0;    // m
  double radius = 0.0;  // m
};

// The shape of a clump template whose member centres lie on one line; throws
// tilth::InputError otherwise (only line clumps have a drag area here).
DragShape drag_shape(const ClumpTemplate& t);

// m^2, area of a capsule of radius r and end-centre distance l seen along a direction at
// angle theta to its axis: S = 2 r l |sin theta| + pi r^2 (the projected rectangle between
// the end spheres plus the disc of one sphere). `along` is the unit axis, `v` the velocity.
double capsule_area(double r, double l, const Vec3& along, const Vec3& v);

// Adds `kick` seconds of drag to the velocity of every free sphere and clump whose material
// has a coefficient, the drag taken at the velocity half way through the kick (a midpoint
// step with the other loads of the kick: f / m + g for spheres, the collected clump load for
// clumps), so the pair of half kicks of a step is second order in dt. Call before the kick
// of the other loads, with f (and the clumps' collected f) those of the kick.
void drag_kick(const Model& model, State& s, double kick);

}  // namespace tilth::dem
