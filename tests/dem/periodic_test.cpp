// A bed periodic in y (dem/periodic.h): the neighbour list holds the nearest-image pairs;
// particles, contacts, bonds and mesh contacts behave across the seam as they do away from
// it (the same run unwrapped, or shifted off the seam, to round-off).
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "dem/bonds/bonds.h"
#include "dem/clumps/clump_motion.h"
#include "dem/clumps/clump_template.h"
#include "dem/mesh/mesh_walls.h"
#include "dem/model.h"
#include "dem/neighbour/neighbour.h"
#include "dem/random.h"
#include "dem/state.h"
#include "dem/step.h"
#include "test_scene.h"

namespace tilth::dem {
namespace {

// A model whose domain repeats along y over [0, period).
ModelSpec periodic_spec(double period, double dt) {
  ModelSpec spec = test::one_material(1.0e6, 0.38, 2300, 0.5, 0.44, 0.12, dt);
  spec.domain = {Vec3(-1, 0, -1), Vec3(1, period, 1)};
  spec.periodic_y = true;
  return spec;
}

TEST(DemPeriodic, NeighbourListHoldsExactlyTheNearestImagePairs) {
  ModelSpec spec = periodic_spec(0.2, 1e-5);
  spec.skin = 0.002;
  const Model m(spec);
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    State s;
    SplitMix rng{21};
    for (int k = 0; k < 6000; ++k)
      s.add_sphere(Vec3(0.3 * rng.unit(), 0.2 * rng.unit(), 0.15 * rng.unit()),
                   0.004 + 0.008 * rng.unit(), 2300, 0);
    rebuild_neighbours(m, s);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> brute, listed;
    std::size_t across = 0;
    for (std::size_t i = 0; i < s.n; ++i)
      for (std::size_t j = i + 1; j < s.n; ++j) {
        const double dy = s.y[j] - s.y[i];
        const double dyi = dy - 0.2 * std::nearbyint(dy / 0.2);
        const double dx = s.x[j] - s.x[i], dz = s.z[j] - s.z[i];
        const double cut = s.radius[i] + s.radius[j] + s.nl.skin;
        if (dx * dx + dyi * dyi + dz * dz < cut * cut) {
          brute.emplace_back(std::min(s.id[i], s.id[j]), std::max(s.id[i], s.id[j]));
          across += dyi != dy;
        }
      }
    for (std::size_t i = 0; i < s.n; ++i)
      for (std::uint32_t p = s.nl.row_start[i]; p < s.nl.row_start[i + 1]; ++p) {
        const std::uint32_t a = s.id[i], b = s.id[s.nl.nbr[p]];
        listed.emplace_back(std::min(a, b), std::max(a, b));
      }
    std::sort(brute.begin(), brute.end());
    std::sort(listed.begin(), listed.end());
    ASSERT_GT(across, 500u);  // many pairs reach across the seam
    EXPECT_TRUE(listed == brute) << threads << " threads: " << listed.size() << " listed, "
                                 << brute.size() << " within the cut-off";
    EXPECT_EQ(std::adjacent_find(listed.begin(), listed.end()), listed.end()) << "a pair twice";
  }
}

// Two spheres drifting at 2 m/s along y collide obliquely (their line of centres 30 deg off
// x, with a relative spin) while crossing the seam at y = 0.1, rebuilt every 0.125 ms: the
// wrap falls inside the contact, and one sphere is wrapped before the other. Returns the
// first sphere's (y, vx, vy, vz, wx, wz) and the pair's momentum after `steps`, y unwrapped.
struct PairRun {
  std::vector<double> a;
  Vec3 momentum;
};

PairRun oblique_pair(bool periodic, int steps) {
  ModelSpec spec = periodic ? periodic_spec(0.1, 1e-5)
                            : test::one_material(1.0e6, 0.38, 2300, 0.5, 0.44, 0.12, 1e-5);
  spec.skin = 0.0005;
  const Model m(spec);
  State s;
  // 0.09 mm apart along a line 30 deg off x: they meet after 0.5 ms and touch for about
  // 4.6 ms (Hertz); the second starts past the seam, the first crosses it at 3 ms.
  const double r = 0.01, y0 = 0.1 - 0.006;
  s.add_sphere(Vec3(-0.0087, y0, 0), r, 2300, 0, Vec3(0.1, 2.0, 0), Vec3(0, 0, 30));
  s.add_sphere(Vec3(0.0087, y0 + 0.01005, 0), r, 2300, 0, Vec3(-0.1, 2.0, 0.05));
  advance(m, s, static_cast<std::uint64_t>(steps));
  PairRun out;
  for (std::size_t i = 0; i < s.n; ++i) {
    if (s.id[i] != 0) continue;
    double y = s.y[i];
    if (periodic && y < 0.05) y += 0.1;  // unwrap
    out.a = {y, s.vx[i], s.vy[i], s.vz[i], s.wx[i], s.wz[i]};
  }
  out.momentum = Vec3::Zero();
  for (std::size_t i = 0; i < s.n; ++i) out.momentum += s.mass[i] * Vec3(s.vx[i], s.vy[i], s.vz[i]);
  return out;
}

TEST(DemPeriodic, APairCollidingAcrossTheSeamKeepsItsMomentumAndItsContactHistory) {
  omp_set_num_threads(1);
  // Over 8 ms: the whole contact, and the crossing inside it.
  const PairRun open = oblique_pair(false, 800);
  const PairRun wrapped = oblique_pair(true, 800);
  ASSERT_EQ(open.a.size(), 6u);
  ASSERT_EQ(wrapped.a.size(), 6u);
  // They did collide: the first sphere's x velocity changed.
  EXPECT_GT(std::abs(open.a[1] - 0.1), 0.05);
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(wrapped.a[k], open.a[k], 1e-10 * (1.0 + std::abs(open.a[k]))) << "component " << k;
  EXPECT_NEAR((wrapped.momentum - open.momentum).norm(), 0.0, 1e-15);
  // Had the seam dropped the tangential spring, the spins would differ at the 1e-3 level:
  // the open run's spin changed by far more than the tolerance above.
  EXPECT_GT(std::abs(open.a[5] - 30.0), 1.0);
}

// A bar of 12 bonded 1 mm spheres along y, struck: the run with the bar across the seam
// (its middle on y = 0) against the same bar in the period's middle.
std::vector<double> struck_bar(double centre_y, std::size_t& bonds_made, std::size_t& broken) {
  ModelSpec spec = periodic_spec(0.05, 2e-7);
  spec.rolling = RollingModel::kNone;
  const Model m(spec);
  State s;
  const int n = 12;
  for (int k = 0; k < n; ++k) {
    double y = centre_y + (k - 0.5 * (n - 1)) * test::kBondL;
    if (y < 0.0) y += 0.05;
    // Struck off-centre (sphere 3 across, sphere 8 up and along): the waves bend, stretch
    // and twist the bond across the seam (a blow symmetric about it would only carry it).
    const Vec3 v = k == 3 ? Vec3(0.5, 0, 0) : k == 8 ? Vec3(0, 0.1, 0.3) : Vec3::Zero();
    s.add_sphere(Vec3(0, y, 0), test::kBondR, test::kBondRho, 0, v);
  }
  rebuild_neighbours(m, s);  // the period known to the state before bonding
  Bonds bonds;
  bonds_made = form_bonds(
      s, bonds, test::bond_params(), [](std::size_t) { return true; }, 0.5 * test::kBondR);
  advance_bonded(m, s, bonds, 3000);
  broken = bonds.broken;
  // Each sphere's x and its y from the bar's first sphere (the image across the seam).
  std::vector<double> out(2 * n);
  double y_first = 0.0;
  for (std::size_t i = 0; i < s.n; ++i)
    if (s.id[i] == 0) y_first = s.y[i];
  for (std::size_t i = 0; i < s.n; ++i) {
    out[2 * s.id[i]] = s.x[i];
    out[2 * s.id[i] + 1] = m.periodic().dy(s.y[i] - y_first);
  }
  return out;
}

TEST(DemPeriodic, ABondedBarAcrossTheSeamBehavesAsOneUncut) {
  std::size_t made_seam = 0, made_mid = 0, broken_seam = 0, broken_mid = 0;
  const std::vector<double> seam = struck_bar(0.0, made_seam, broken_seam);
  const std::vector<double> mid = struck_bar(0.025, made_mid, broken_mid);
  EXPECT_EQ(made_seam, 11u);  // the bond across the seam is made too
  EXPECT_EQ(made_mid, 11u);
  EXPECT_EQ(broken_seam, 0u);
  EXPECT_EQ(broken_mid, 0u);
  double bent = 0.0;
  for (std::size_t k = 0; k < seam.size(); ++k) {
    EXPECT_NEAR(seam[k], mid[k], 1e-12) << "sphere " << k / 2 << (k % 2 ? " y" : " x");
    if (k % 2 == 0) bent = std::max(bent, std::abs(mid[k] - mid[0]));
  }
  EXPECT_GT(bent, 1e-5);  // the bar did bend (the comparison is not of a bar at rest)
}

// A 5-sphere rod (100 mm) tumbling along y at 1.5 m/s into a resting sphere; in the
// periodic run (period 0.3 m) the rod's centre crosses the seam at y = 0.3 before the hit
// during the hit (about 11 to 14 ms), the sphere sitting past it. Returns the rod's centre (y
// unwrapped), velocity and spin, and the sphere's velocity, after `steps`.
std::vector<double> rod_hits_sphere(bool periodic) {
  ModelSpec spec = periodic ? periodic_spec(0.3, 1e-5)
                            : test::one_material(1.0e6, 0.38, 2300, 0.5, 0.44, 0.12, 1e-5);
  spec.skin = 0.001;
  spec.templates.push_back(make_line_template("rod", 5, 0.01, 0.1, 2300, 0));
  const Model m(spec);
  State s;
  add_clump(m, s, 0, Vec3(0, 0.3 - 0.02, 0), Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ())),
            Vec3(0, 1.5, 0), Vec3(0, 0, 4.0));
  s.add_sphere(Vec3(0.005, 0.3 + 0.0285, 0), 0.01, 2300, 0);
  advance(m, s, 6000);
  const Clumps& cl = s.clumps;
  std::vector<double> out;
  const double y = periodic && cl.x[0].y() < 0.15 ? cl.x[0].y() + 0.3 : cl.x[0].y();
  const Vec3 w = cl.omega(0);
  out = {cl.x[0].x(), y, cl.x[0].z(), cl.v[0].x(), cl.v[0].y(), w.z()};
  for (std::size_t i = 0; i < s.n; ++i)
    if (!s.is_member(i)) out.insert(out.end(), {s.vx[i], s.vy[i]});
  return out;
}

TEST(DemPeriodic, AClumpMovesAndHitsAcrossTheSeamAsInAnOpenDomain) {
  const std::vector<double> open = rod_hits_sphere(false);
  const std::vector<double> wrapped = rod_hits_sphere(true);
  ASSERT_EQ(open.size(), 8u);
  ASSERT_EQ(wrapped.size(), 8u);
  // The hit happened: the sphere was set moving.
  EXPECT_GT(std::hypot(open[6], open[7]), 0.1);
  for (std::size_t k = 0; k < open.size(); ++k)
    EXPECT_NEAR(wrapped[k], open[k], 1e-9 * (1.0 + std::abs(open[k]))) << "component " << k;
}

// Square [-a, a]^2 at z = 0 about (0, yc) as 2 triangles, normal +z.
std::shared_ptr<const TriangleMesh> square(double a, double yc) {
  const std::vector<double> v{-a, yc - a, 0, a, yc - a, 0, a, yc + a, 0, -a, yc + a, 0};
  const std::vector<std::uint32_t> t{0, 1, 2, 0, 2, 3};
  return std::make_shared<const TriangleMesh>(v, t);
}

TEST(DemPeriodic, AMeshMeetsEachParticleOnceThroughItsNearestImage) {
  ModelSpec spec = periodic_spec(0.1, 2e-5);
  spec.gravity = Vec3(0, 0, -9.81);
  const Model m(spec);
  // A plate over the period and 20 mm past both seams (its neighbours' copies), and a
  // small one about y = 0.095: a sphere on the seam rests on the first once, not twice; a
  // sphere at y = 0.002 rests on the small one through its image at 0.102.
  for (const auto& [plate, y] :
       {std::pair{square(0.07, 0.05), 0.0}, {square(0.01, 0.095), 0.002}}) {
    State s;
    s.add_sphere(Vec3(0, y, 0.0101), 0.01, 2300, 0);
    MeshWalls walls;
    walls.add(plate, 0);
    advance(m, s, 20000, &walls);
    EXPECT_EQ(walls.bodies[0].contacts, 1u) << "plate about y " << y;
    EXPECT_NEAR(walls.bodies[0].wrench.force.z() / -(s.mass[0] * 9.81), 1.0, 1e-3);
    EXPECT_GT(s.z[0], 0.0099);  // resting on it, not fallen through
  }
}

TEST(DemPeriodic, RefusesAPlaneFacingYAndAPeriodUnderThreeCells) {
  ModelSpec walled = periodic_spec(0.1, 1e-5);
  walled.planes.push_back({"wall_y_lo", Vec3::Zero(), Vec3::UnitY(), 0});
  EXPECT_THROW(Model{walled}, InputError);
  ModelSpec floor = periodic_spec(0.1, 1e-5);
  floor.planes.push_back({"floor", Vec3::Zero(), Vec3::UnitZ(), 0});
  EXPECT_NO_THROW(Model{floor});
  // 20 mm spheres in a 50 mm period: under three 40 mm cells.
  const Model narrow(periodic_spec(0.05, 1e-5));
  State s;
  s.add_sphere(Vec3(0, 0.01, 0), 0.02, 2300, 0);
  EXPECT_THROW(rebuild_neighbours(narrow, s), InputError);
}

}  // namespace
}  // namespace tilth::dem
