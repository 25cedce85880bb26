// The world-axis bounds of a box given in a body's frame and placed at the body's pose: the
// box around its eight turned corners (exact when the pose does not turn the axes).
#pragma once

#include <limits>

#include "core/vec.h"

namespace tilth {

inline void posed_box_bounds(const Iso3& pose, const Vec3& box_lo, const Vec3& box_hi, Vec3& lo,
                             Vec3& hi) {
  lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner((k & 1) ? box_hi.x() : box_lo.x(), (k & 2) ? box_hi.y() : box_lo.y(),
                      (k & 4) ? box_hi.z() : box_lo.z());
    const Vec3 w = pose * corner;
    lo = lo.cwiseMin(w);
    hi = hi.cwiseMax(w);
  }
}

}  // namespace tilth
