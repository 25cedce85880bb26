// Angle of repose of the M1 soil parameters from a heap, by the lifted-cylinder method: a
// square tube (a moving mesh wall) filled with spheres is lifted slowly off the floor, the
// spheres flow out and come to rest, and the slope of the heap's flank is fitted.
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "dem/bed/bed.h"
#include "dem/mesh/mesh_walls.h"
#include "dem/model.h"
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

// The heap's angle of repose (deg) with the rolling law `rolling`, of spheres of radius r
// (5 mm: half the M1 radius to get enough spheres in a small heap) filling the tube of
// half-width `w` to 0.3 m. Everything that is counted in steps or rings scales with r
// (the step is 0.2 T_R, T_R proportional to r), so the heap is the same up to the spheres.
double heap_angle(RollingModel rolling, double r = 0.005, double w = 0.061,
                  std::uint64_t seed = 5) {
  const double scale = r / 0.005;
  ModelSpec spec;
  spec.rolling = rolling;
  spec.materials.push_back({"soil", 2300, 1.0e6, 0.38});
  spec.pairs.push_back({0, 0, {0.37, 0.44, 0.12}});
  spec.dt = 0.2 * 0.8026e-3 * scale;  // 0.2 T_R (0.8026 ms for R = 5 mm)
  spec.domain = {Vec3(-0.5, -0.5, -0.01), Vec3(0.5, 0.5, 0.5)};
  // The floor is steel with the M1 soil-steel pair: on a floor of the soil's own smooth
  // plane the lowest layer rolls away and the heap flattens (15 degrees measured).
  spec.materials.push_back({"steel", 7861, 7.9e10, 0.30});
  spec.pairs.push_back({0, 1, {0.25, 0.81, 0.22}});
  spec.pairs.push_back({1, 1, {0.5, 0.5, 0.0}});
  spec.planes.push_back({"floor", Vec3::Zero(), Vec3::UnitZ(), 1});
  const Model model(spec);
  State s;
  LatticeFill fill;
  fill.region = {Vec3(-(w - 0.001), -(w - 0.001), 0.0), Vec3(w - 0.001, w - 0.001, 0.3)};
  fill.radius = r;
  fill.radius_spread = 0.1;
  fill.density = 2300;
  fill.seed = seed;
  fill_lattice(s, fill);
  if (r == 0.005 && w == 0.061) {
    EXPECT_GE(s.n, 2500u);
  }
  // One thread: on a shared, loaded machine spinning OpenMP barriers make two slower.
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  MeshWalls walls;
  walls.add(tube(w, 0.35), 0);
  // Settle in the tube, then lift it at 0.1 m/s until clear, then let the heap come to rest.
  advance(model, s, static_cast<std::uint64_t>(std::lround(2000 / scale)), &walls);
  const double lift = 0.1;
  double z_tube = 0.0;
  while (z_tube < 0.32) {
    z_tube += lift * model.dt();
    walls.bodies[0].wall.set_motion(Iso3(Eigen::Translation3d(0, 0, z_tube)), Vec3(0, 0, lift),
                                    Vec3::Zero());
    step(model, s, &walls);
  }
  // The rest bound per sphere scales with its mass (r^3).
  const double rest = 1e-9 * scale * scale * scale;
  const SettleResult res =
      settle(model, s, rest, static_cast<std::uint64_t>(std::lround(20000 / scale)), 250);
  omp_set_num_threads(threads);
  double spin = 0.0;  // J, rotational part of the kinetic energy left
  for (std::size_t i = 0; i < s.n; ++i)
    spin += 0.5 * s.inertia[i] * (s.wx[i] * s.wx[i] + s.wy[i] * s.wy[i] + s.wz[i] * s.wz[i]);
  std::printf("kinetic energy left %.3g J per sphere (%.0f %% of it spin)\n",
              res.kinetic_energy / static_cast<double>(s.n), 100.0 * spin / res.kinetic_energy);
  // EDEM's own-spin law chatters at rest (the torque of each contact flips with the sign of
  // a tiny spin): its heap keeps a few nJ per sphere of spin; the relative law settles.
  EXPECT_LT(res.kinetic_energy / static_cast<double>(s.n),
            (rolling == RollingModel::kEdem ? 10.0 : 1.0) * rest);

  // Surface profile: highest sphere top in rings of width 2 r around the axis.
  const int nb = static_cast<int>(std::lround(30 / scale));
  std::vector<double> top(nb, 0.0);
  double r_heap = 0.0;
  for (std::size_t i = 0; i < s.n; ++i) {
    const double rho = std::hypot(s.x[i], s.y[i]);
    r_heap = std::max(r_heap, rho);
    const auto b = static_cast<int>(rho / (2 * r));
    if (b < nb)
      top[static_cast<std::size_t>(b)] =
          std::max(top[static_cast<std::size_t>(b)], s.z[i] + s.radius[i]);
  }
  // Fit h = a + b rho over the flank: rings whose top is between 25 % and 75 % of the
  // heap's height (the flat top and the single-layer fringe left out).
  double h_max = 0.0;
  for (double h : top) h_max = std::max(h_max, h);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int k = 0;
  for (int b = 0; b < nb; ++b) {
    const double rho = (b + 0.5) * 2 * r;
    const double h = top[static_cast<std::size_t>(b)];
    if (h < 0.25 * h_max || h > 0.75 * h_max) continue;
    sx += rho, sy += h, sxx += rho * rho, sxy += rho * h, ++k;
  }
  EXPECT_GE(k, 4);
  const double slope = (k * sxy - sx * sy) / (k * sxx - sx * sx);
  const double angle = std::atan(-slope) * 180.0 / std::numbers::pi;
  std::printf("heap of %zu spheres after %llu steps: radius %.3f m, angle of repose %.1f deg\n",
              s.n, static_cast<unsigned long long>(res.steps), r_heap, angle);
  return angle;
}

// Cohesionless frictional spheres: 15 .. 45 degrees, with the relative-spin law (LIGGGHTS
// cdt; 22.7 deg measured, docs/physics.md) and EDEM's own-spin law.
TEST(DemRepose, M1SoilHeapHasPhysicalAngle) {
  const double angle = heap_angle(RollingModel::kConstantTorque);
  EXPECT_GT(angle, 15.0);
  EXPECT_LT(angle, 45.0);
}

TEST(DemRepose, M1SoilHeapWithEdemRollingHasPhysicalAngle) {
  const double angle = heap_angle(RollingModel::kEdem);
  EXPECT_GT(angle, 15.0);
  EXPECT_LT(angle, 45.0);
}

}  // namespace
}  // namespace tilth::dem
