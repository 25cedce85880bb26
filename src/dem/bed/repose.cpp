#include "dem/bed/repose.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "dem/bed/bed.h"
#include "dem/mesh/mesh_walls.h"
#include "dem/state.h"
#include "dem/step.h"

namespace tilth::dem {

namespace {

// Open square tube |x|, |y| <= w, 0 <= z <= h, faces pointing inwards.
std::shared_ptr<const TriangleMesh> tube(double w, double h) {
  std::vector<double> v;
  std::vector<std::uint32_t> t;
  const double c[4][2] = {{-w, -w}, {w, -w}, {w, w}, {-w, w}};
  for (int k = 0; k < 4; ++k) {
    const double* a = c[k];
    const double* b = c[(k + 1) % 4];
    const auto base = static_cast<std::uint32_t>(v.size() / 3);
    v.insert(v.end(), {a[0], a[1], 0.0, b[0], b[1], 0.0, b[0], b[1], h, a[0], a[1], h});
    // Going round counter-clockwise seen from above, (b - a) x z points outwards: wind
    // the faces the other way so their normals point into the tube.
    t.insert(t.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
  }
  return std::make_shared<const TriangleMesh>(v, t);
}

}  // namespace

HeapResult measure_repose(const HeapSpec& spec) {
  // Everything counted in steps or rings scales with r (the step is a fraction of T_R,
  // proportional to r) and the times with the square root of the fill height (free fall),
  // so heaps of other sizes and spheres are the same procedure.
  const double scale = spec.radius / 0.005;
  const double height_scale = std::sqrt(spec.fill_height / 0.3);
  const Model model(spec.model);
  State s;
  LatticeFill fill;
  const double w = spec.half_width;
  fill.region = {Vec3(-(w - 0.001), -(w - 0.001), 0.0),
                 Vec3(w - 0.001, w - 0.001, spec.fill_height)};
  fill.radius = spec.radius;
  fill.radius_spread = spec.radius_spread;
  fill.density = spec.density;
  fill.seed = spec.seed;
  fill_lattice(s, fill);
  MeshWalls walls;
  walls.add(tube(w, spec.fill_height + 0.05), 0);
  // Settle in the tube, then lift it until clear, then let the heap come to rest.
  advance(model, s, static_cast<std::uint64_t>(std::lround(2000 / scale * height_scale)), &walls);
  double z_tube = 0.0;
  while (z_tube < spec.fill_height + 0.02) {
    z_tube += spec.lift_speed * model.dt();
    walls.bodies[0].wall.set_motion(Iso3(Eigen::Translation3d(0, 0, z_tube)),
                                    Vec3(0, 0, spec.lift_speed), Vec3::Zero());
    step(model, s, &walls);
  }
  const double rest = spec.rest_at_5mm * scale * scale * scale;
  const SettleResult res = settle(
      model, s, rest, static_cast<std::uint64_t>(std::lround(20000 / scale * height_scale)), 250);
  HeapResult out;
  out.spheres = s.n;
  out.steps = res.steps;
  out.kinetic_energy = res.kinetic_energy;
  out.rested = res.kinetic_energy / static_cast<double>(s.n) < rest;
  double spin = 0.0;
  for (std::size_t i = 0; i < s.n; ++i)
    spin += 0.5 * s.inertia[i] * (s.wx[i] * s.wx[i] + s.wy[i] * s.wy[i] + s.wz[i] * s.wz[i]);
  out.spin_share = res.kinetic_energy > 0 ? spin / res.kinetic_energy : 0.0;

  // Surface profile: highest sphere top in rings of width 2 r around the axis.
  const double ring = 2 * spec.radius;
  for (std::size_t i = 0; i < s.n; ++i)
    out.heap_radius = std::max(out.heap_radius, std::hypot(s.x[i], s.y[i]));
  const int nb = static_cast<int>(out.heap_radius / ring) + 1;
  std::vector<double> top(static_cast<std::size_t>(nb), 0.0);
  for (std::size_t i = 0; i < s.n; ++i) {
    const auto b = static_cast<std::size_t>(std::hypot(s.x[i], s.y[i]) / ring);
    top[b] = std::max(top[b], s.z[i] + s.radius[i]);
  }
  // Fit h = a + b rho over the flank: rings whose top is between 25 % and 75 % of the
  // heap's height (the flat top and the single-layer fringe left out).
  const double h_max = *std::max_element(top.begin(), top.end());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int k = 0;
  for (int b = 0; b < nb; ++b) {
    const double rho = (b + 0.5) * ring;
    const double h = top[static_cast<std::size_t>(b)];
    if (h < 0.25 * h_max || h > 0.75 * h_max) continue;
    sx += rho, sy += h, sxx += rho * rho, sxy += rho * h, ++k;
  }
  out.flank_rings = k;
  const double slope = k >= 2 ? (k * sxy - sx * sy) / (k * sxx - sx * sx) : 0.0;
  out.angle_deg = std::atan(-slope) * 180.0 / std::numbers::pi;
  return out;
}

}  // namespace tilth::dem
