// dem::StateArrays: raw pointers into a State's particle arrays, for the hot loops of the
// step (step.cpp) and of the bond pass (bonds.cpp).
#pragma once

#include <cstdint>

#include "dem/state.h"

namespace tilth::dem {

// Raw restrict pointers into the state for the hot loops: through State& the compiler would
// reload every array's address after each store (possible aliasing) and not vectorise.
struct StateArrays {
  double *x, *y, *z, *vx, *vy, *vz, *wx, *wy, *wz;  // m, m/s, rad/s (n)
  double *fx, *fy, *fz, *tx, *ty, *tz;              // N, N m (n)
  const double *rad, *mass, *inertia;               // m, kg, kg m^2 (n)
  const std::uint16_t* mat;                         // (n)
  const std::uint32_t* id;                          // (n)
  explicit StateArrays(State& s)
      : x(s.x.data()),
        y(s.y.data()),
        z(s.z.data()),
        vx(s.vx.data()),
        vy(s.vy.data()),
        vz(s.vz.data()),
        wx(s.wx.data()),
        wy(s.wy.data()),
        wz(s.wz.data()),
        fx(s.fx.data()),
        fy(s.fy.data()),
        fz(s.fz.data()),
        tx(s.tx.data()),
        ty(s.ty.data()),
        tz(s.tz.data()),
        rad(s.radius.data()),
        mass(s.mass.data()),
        inertia(s.inertia.data()),
        mat(s.material.data()),
        id(s.id.data()) {}
};

}  // namespace tilth::dem
