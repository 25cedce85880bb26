// Small helpers shared by the DEM tests: M1 soil-like materials and one-material models.
#pragma once

#include "dem/model.h"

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

}  // namespace tilth::dem::test
