// Angle of repose of the M1 soil parameters from a heap, by the lifted-cylinder method
// (dem/bed/repose.h): a square tube filled with spheres is lifted slowly off the floor, the
// spheres flow out and come to rest, and the slope of the heap's flank is fitted.
#include <omp.h>

#include <cstdio>

#include <gtest/gtest.h>

#include "dem/bed/repose.h"

namespace tilth::dem {
namespace {

// The M1 soil in the 122 mm tube filled to 0.3 m, on a steel floor with the M1 soil-steel
// pair (on a floor of the soil's own smooth plane the lowest layer rolls away and the heap
// flattens: 15 degrees measured). Spheres of 5 mm, half the M1 radius, to get enough of them
// in a small heap; the step 0.2 T_R (0.8026 ms for R = 5 mm).
HeapSpec m1_soil_heap(RollingModel rolling) {
  HeapSpec h;
  h.model.rolling = rolling;
  h.model.materials.push_back({"soil", 2300, 1.0e6, 0.38});
  h.model.pairs.push_back({0, 0, {0.37, 0.44, 0.12}});
  h.model.dt = 0.2 * 0.8026e-3;
  h.model.domain = {Vec3(-0.5, -0.5, -0.01), Vec3(0.5, 0.5, 0.5)};
  h.model.materials.push_back({"steel", 7861, 7.9e10, 0.30});
  h.model.pairs.push_back({0, 1, {0.25, 0.81, 0.22}});
  h.model.pairs.push_back({1, 1, {0.5, 0.5, 0.0}});
  h.model.planes.push_back({"floor", Vec3::Zero(), Vec3::UnitZ(), 1});
  return h;
}

double heap_angle(RollingModel rolling) {
  // One thread: on a shared, loaded machine spinning OpenMP barriers make two slower.
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const HeapResult r = measure_repose(m1_soil_heap(rolling));
  omp_set_num_threads(threads);
  std::printf(
      "heap of %zu spheres after %llu steps: radius %.3f m, angle of repose %.1f deg; "
      "kinetic energy left %.3g J per sphere (%.0f %% of it spin)\n",
      r.spheres, static_cast<unsigned long long>(r.steps), r.heap_radius, r.angle_deg,
      r.kinetic_energy / static_cast<double>(r.spheres), 100.0 * r.spin_share);
  EXPECT_GE(r.spheres, 2500u);
  EXPECT_GE(r.flank_rings, 4);
  // EDEM's own-spin law chatters at rest (the torque of each contact flips with the sign of
  // a tiny spin): its heap keeps a few nJ per sphere of spin; the relative law settles.
  EXPECT_LT(r.kinetic_energy / static_cast<double>(r.spheres),
            (rolling == RollingModel::kEdem ? 10.0 : 1.0) * 1e-9);
  return r.angle_deg;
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
