// Small helpers shared by the DEM tests: M1 soil-like materials, one-material models, and
// the bonded 1 mm spheres of the bond tests.
#pragma once

#include "dem/bonds/bond_law.h"
#include "dem/model.h"
#include "dem/state.h"

namespace tilth::dem::test {

// One material, one pair (with itself), no walls, gravity off unless set.
inline ModelSpec one_material(double g_mod, double nu, double rho, double e, double mu, double mu_r,
                              double dt) {
  ModelSpec s;
  s.materials.push_back({"m", rho, g_mod, nu});
  s.pairs.push_back({0, 0, {e, mu, mu_r}});
  s.gravity = Vec3::Zero();
  s.dt = dt;
  s.domain = {Vec3::Constant(-10.0), Vec3::Constant(10.0)};
  return s;
}

// The bond tests' spheres: radius, density, surface gap of bonded neighbours (no contact)
// and bond length (centre distance).
inline constexpr double kBondR = 1.0e-3;                   // m
inline constexpr double kBondRho = 1000.0;                 // kg/m^3
inline constexpr double kBondGap = 0.05 * kBondR;          // m
inline constexpr double kBondL = 2.0 * kBondR + kBondGap;  // m

inline BondParams bond_params() {
  BondParams p;
  p.normal_stiffness = 1.0e10;  // N/m^3 (SPEC M3 range 1e10-4e10)
  p.shear_stiffness = 0.75e10;  // N/m^3
  p.normal_strength = 1.0e12;   // Pa: unbreakable unless a test sets it
  p.shear_strength = 1.0e12;    // Pa
  p.radius = 0.8 * kBondR;      // m
  return p;
}

// Soft spheres, no rolling law, gravity off: contact forces only where spheres overlap (not
// between bonded neighbours, which keep a gap).
inline Model bond_model(double restitution, double dt) {
  ModelSpec spec = one_material(1.0e6, 0.3, kBondRho, restitution, 0.5, 0.0, dt);
  spec.rolling = RollingModel::kNone;
  return Model(spec);
}

// Test-only viscous drag c m v (and c I w) on every sphere, added to its force (a hook's
// after_forces): quasi-static loading of the bonded beams.
inline void viscous_drag(State& s, double c) {
  for (std::size_t i = 0; i < s.n; ++i) {
    s.fx[i] -= c * s.mass[i] * s.vx[i];
    s.fy[i] -= c * s.mass[i] * s.vy[i];
    s.fz[i] -= c * s.mass[i] * s.vz[i];
    s.tx[i] -= c * s.inertia[i] * s.wx[i];
    s.ty[i] -= c * s.inertia[i] * s.wy[i];
    s.tz[i] -= c * s.inertia[i] * s.wz[i];
  }
}

}  // namespace tilth::dem::test
