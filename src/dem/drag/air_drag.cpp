#include "dem/drag/air_drag.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.h"
#include "dem/clumps/clump_template.h"
#include "dem/model.h"
#include "dem/state.h"

namespace tilth::dem {

DragShape drag_shape(const ClumpTemplate& t) {
  DragShape d;
  d.radius = *std::max_element(t.radius.begin(), t.radius.end());
  if (t.offset.size() < 2) return d;
  // The line through the two members farthest apart; every other centre must lie on it.
  std::size_t a = 0, b = 1;
  for (std::size_t i = 0; i < t.offset.size(); ++i)
    for (std::size_t j = i + 1; j < t.offset.size(); ++j)
      if ((t.offset[i] - t.offset[j]).squaredNorm() > (t.offset[a] - t.offset[b]).squaredNorm()) {
        a = i;
        b = j;
      }
  d.span = (t.offset[b] - t.offset[a]).norm();
  if (!(d.span > 0.0)) return d;
  d.axis = (t.offset[b] - t.offset[a]) / d.span;
  for (const Vec3& o : t.offset)
    if ((o - t.offset[a]).cross(d.axis).norm() > 1e-9 * d.span)
      throw InputError({}, fmt::format("clump template '{}': drag needs its member spheres in "
                                       "one line (a straw or stalk), and they are not",
                                       t.name));
  return d;
}

double capsule_area(double r, double l, const Vec3& along, const Vec3& v) {
  const double speed = v.norm();
  if (!(speed > 0.0)) return std::numbers::pi * r * r;
  const double sin_theta = along.cross(v).norm() / speed;
  return 2.0 * r * l * sin_theta + std::numbers::pi * r * r;
}

namespace {

// m/s^2, drag acceleration of a body of mass m with drag factor k = C rho S / 2 at velocity v.
inline Vec3 drag_acceleration(double k, double m, const Vec3& v) { return -(k / m) * v.norm() * v; }

// The velocity change of `kick` seconds of drag taken at the kick's midpoint velocity, that
// estimated with `others` (the kick's other accelerations); accel(v) is the drag's.
template <class Accel>
Vec3 midpoint_drag(const Accel& accel, const Vec3& v, const Vec3& others, double kick) {
  const Vec3 mid = v + 0.5 * kick * (others + accel(v));
  return kick * accel(mid);
}

}  // namespace

void drag_kick(const Model& model, State& s, double kick) {
  const DragSpec& d = *model.spec().drag;
  const Vec3 g = model.gravity();
  const double half_rho = 0.5 * d.air_density;
  const auto n = static_cast<std::ptrdiff_t>(s.n);
  // Why a threshold: a handful of spheres in flight costs less than waking the threads.
#pragma omp parallel for schedule(static) if (n >= 4096)
  for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    const double c = d.coefficient[static_cast<std::size_t>(s.material[i])];
    if (c == 0.0 || s.is_member(i)) continue;
    const double k = c * half_rho * std::numbers::pi * s.radius[i] * s.radius[i];
    const double m = s.mass[i];
    const Vec3 dv = midpoint_drag([&](const Vec3& v) { return drag_acceleration(k, m, v); },
                                  Vec3(s.vx[i], s.vy[i], s.vz[i]),
                                  Vec3(s.fx[i], s.fy[i], s.fz[i]) / m + g, kick);
    s.vx[i] += dv.x();
    s.vy[i] += dv.y();
    s.vz[i] += dv.z();
  }
  Clumps& cl = s.clumps;
  for (std::size_t c = 0; c < cl.size(); ++c) {
    const ClumpTemplate& t = model.templates()[cl.templ[c]];
    const double cd = d.coefficient[static_cast<std::size_t>(t.material)];
    if (cd == 0.0) continue;
    const DragShape& shape = model.drag_shapes()[cl.templ[c]];
    const Vec3 along = cl.q[c] * shape.axis;
    auto accel = [&](const Vec3& v) {
      const double k = cd * half_rho * capsule_area(shape.radius, shape.span, along, v);
      return drag_acceleration(k, cl.mass[c], v);
    };
    cl.v[c] += midpoint_drag(accel, cl.v[c], cl.f[c] / cl.mass[c] + g, kick);
  }
}

}  // namespace tilth::dem
