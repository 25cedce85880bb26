// A bed periodic along y (SPEC M2's strip): the domain's y range [lo, lo + len) repeats, a
// particle leaving one side enters at the other, and every pair, bond and mesh contact
// takes the nearest image (the minimum-image convention, Allen & Tildesley, "Computer
// Simulation of Liquids", 2nd ed. 2017, sec. 1.6.2). Valid while every interaction reaches
// less than len / 2: the neighbour grid asks for three cells across (neighbour.cpp).
#pragma once

#include <cmath>
#include <limits>

namespace tilth::dem {

struct Periodic {
  bool on = false;
  double lo = 0.0;                                        // m, the period's start
  double len = 0.0;                                       // m, the period
  double inv = 0.0;                                       // 1/m, 1 / len (0 when off)
  double half = std::numeric_limits<double>::infinity();  // m, len / 2 (infinite when off)

  // A difference of two y coordinates as its nearest image (unchanged when off).
  double dy(double d) const { return on ? d - len * std::nearbyint(d * inv) : d; }
  // The same for |d| < 1.5 len (coordinates kept in the range, members a little past it),
  // without rounding: two compares, so the pair kernels stay branch-free; exactly d when
  // off (len 0, half infinite).
  double dy_near(double d) const {
    return d - len * (static_cast<double>(d > half) - static_cast<double>(d < -half));
  }
  // How many periods to subtract from y to bring it into [lo, lo + len).
  double periods(double y) const { return on ? std::floor((y - lo) * inv) : 0.0; }
  // y brought into [lo, lo + len) (unchanged when off).
  double wrap(double y) const { return y - len * periods(y); }
};

}  // namespace tilth::dem
