// A passive wheel towed over a layer of grains: the soil alone turns it, and where nothing
// slides the rim moves with the grain surface it touches, within the creep the Mindlin
// springs allow (issue 4). The grains roll under the rim, so omega R / v itself is not 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "couple/bed_source.h"
#include "couple/simulation.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

using testing::TempDir;

// Why this bed: a deep cohesionless bed cannot carry the 983 N wheel on 100 mm of width
// (strip-footing bearing capacity q = gamma B N_gamma / 2 ~ 5 kPa against ~200 kPa under
// the wheel): it would bulldoze, and "without slip" would mean nothing. One layer of stiff
// grains (G = 1e8 Pa: Hertz overlap ~0.3 mm under ~150 N) on the steel floor cannot fail
// plastically, so the sinkage is elastic and small against R. Grain-steel pair: the M1
// soil-steel values. The log row comes every DEM step: the test samples every contact.
constexpr double kDt = 3.2e-5;  // s
std::string wheel_scene() {
  return fmt::format(R"(
time: {{end: 3.0 s, coupling: 1}}
bed:
  dt: {dt} s
  materials:
    grain: {{density: 2300 kg/m^3, shear_modulus: 1.0e8 Pa, poisson: 0.38}}
    steel: {{density: 7861 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}}
  pairs:
    grain-grain: {{restitution: 0.37, friction: 0.44, rolling_friction: 0.12}}
    grain-steel: {{restitution: 0.25, friction: 0.81, rolling_friction: 0.22}}
  bin: {{size: [0.8 m, 0.2 m, 0.1 m], material: steel}}
  fill: {{material: grain, radius: 10 mm, height: 0.025 m, settle: {{max_time: 0.1 s}}}}
machine:
  urdf: {urdf}
  position: [0.1 m, 0.1 m, 0.5 m]
  contacts: {{wheel: {{material: steel}}}}
  hitch: {{speed: 0.2 m/s, vertical: float, down_force: 0 N}}
output: {{log_every: {dt} s}}
)",
                     fmt::arg("dt", kDt),
                     fmt::arg("urdf", testing::source_dir() + "/models/rigs/wheel.urdf"));
}

// Hertz-Mindlin effective moduli of two materials (docs/physics.md, Johnson 1985 eq. 4.22;
// Mindlin 1949): E = 2 G (1 + nu).
struct Moduli {
  double e_star, g_star;
};
Moduli effective(double g1, double nu1, double g2, double nu2) {
  const double e1 = 2.0 * g1 * (1.0 + nu1), e2 = 2.0 * g2 * (1.0 + nu2);
  return {1.0 / ((1.0 - nu1 * nu1) / e1 + (1.0 - nu2 * nu2) / e2),
          1.0 / (2.0 * (2.0 - nu1) * (1.0 + nu1) / e1 + 2.0 * (2.0 - nu2) * (1.0 + nu2) / e2)};
}

// Rim-grain contacts summed over DEM steps, along travel (x), velocities at the contact
// point as the contact law takes them (docs/physics.md): grain surface u = v_i + a_i w_i x n,
// rim = the wall's velocity there, a_i = R_i - d/2.
struct RimContacts {
  double count = 0.0;
  double slip = 0.0;     // m/s, sum of the tangential (rim - grain surface) along x
  double surface = 0.0;  // m/s, sum of the grain surface's velocity along x
  double d_max = 0.0;    // m, deepest overlap
  void sample(const dem::MeshWall& wall, const dem::State& bed) {
    Vec3 lo, hi;
    wall.world_bounds(lo, hi);
    for (std::size_t i = 0; i < bed.n; ++i) {
      const Vec3 c(bed.x[i], bed.y[i], bed.z[i]);
      const double r = bed.radius[i];
      if ((c.array() < lo.array() - r).any() || (c.array() > hi.array() + r).any()) continue;
      const std::size_t nc = wall.contacts(c, r, 0.0, scratch, found);
      ASSERT_LE(nc, found.size());
      for (std::size_t k = 0; k < nc; ++k) {
        const dem::MeshContact& mc = found[k];
        if (!(mc.overlap > 0.0)) continue;
        const Vec3 n = -mc.normal;  // from the grain into the rim
        const double a = r - 0.5 * mc.overlap;
        const Vec3 cp = c + a * n;
        const Vec3 u = Vec3(bed.vx[i], bed.vy[i], bed.vz[i]) +
                       a * Vec3(bed.wx[i], bed.wy[i], bed.wz[i]).cross(n);
        Vec3 g = wall.velocity_at(cp) - u;
        g -= g.dot(n) * n;
        count += 1.0;
        slip += g.x();
        surface += u.x();
        d_max = std::max(d_max, mc.overlap);
      }
    }
  }
  dem::MeshQueryScratch scratch;
  std::vector<dem::MeshContact> found = std::vector<dem::MeshContact>(16);
};

// The rim against the grains it touches: the relation the contact law governs. Measured
// (2026-12-16): omega R / v = 0.931, but the rim moves against the grain surface it touches
// by only +4.8e-5 v (creep allowed 1.5e-4 v): the grains under it roll forward, their
// surface at 6.73 % of v, and 1 - omega R / v - 0.0673 = 0.0014 is the contact geometry.
// So the 6.9 % is the bed's motion, not slip (docs/physics-coupling.md).
TEST(Wheel, TowedWheelRollsOnTheGrainsItTouchesWithinTheCreepTheContactLawAllows) {
  TempDir dir;
  std::string path = dir.write("s.yaml", wheel_scene());
  model::Model probe = testing::compile_scene(path);
  couple::BedReport report;
  auto bed = couple::prepare_bed(*probe.bed, report);
  double top = 0.0;
  for (std::size_t i = 0; i < bed->n; ++i) top = std::max(top, bed->z[i] + bed->radius[i]);
  const double R = 0.2, v = 0.2;  // vertex radius of the 96-gon (docs/models/rigs.md)
  model::Model m =
      testing::compile_scene(path, {{"machine.position.2", fmt::format("{} m", top + R + 0.0005)}});
  const int joint = m.machine.find_joint("wheel");
  // Start the wheel 20 % too slow: the soil must bring it to rolling (a wheel the coupling
  // did not turn would keep 0.8 v / R: the joint has no friction).
  m.qdot0[static_cast<std::size_t>(joint)] = 0.8 * v / R;
  const std::size_t n0 = bed->n;
  couple::Simulation sim(m, "", std::move(bed));
  ASSERT_EQ(sim.walls()->count(), 1u);
  const double t0 = 0.75, t1 = 3.0;  // s: landed and spun up, 0.15 m in; 0.1 m before the far wall
  sim.advance(t0);
  const double th0 = sim.machine().joint_position(joint);
  const double x0 = sim.machine().hitch_position();
  const double w0 = sim.machine().joint_velocity(joint);
  RimContacts rim;
  sim.on_row = [&](const std::vector<double>&) {
    rim.sample(sim.walls()->walls().bodies[0].wall, sim.bed());
  };
  sim.advance(t1);
  const double ratio =
      R * (sim.machine().joint_position(joint) - th0) / (sim.machine().hitch_position() - x0);
  ASSERT_GT(rim.count, 0.0);
  const double slip = rim.slip / rim.count / v;        // rim against the grain surface
  const double surface = rim.surface / rim.count / v;  // grain surface against the ground
  // Contact law: a sticking Mindlin spring lets the rim creep by s = F_t / S_t during a
  // contact that lasts L = 2 sqrt(2 R d) of travel, and sheds it as F_n -> 0 when the
  // contact opens (the Coulomb cap mu F_n / S_t -> 0). A free wheel (frictionless joint)
  // needs only the traction that balances its rolling couples, at most mu_r r F_n each,
  // and changes its spin: F_t / F_n <= mu_r r / R + I |dw| / (T R W) = tau. With
  // F_n / S_t = (4/3 E* sqrt(r d^3)) / (8 G* sqrt(r d)) = E* d / (6 G*):
  // creep <= tau E* d / (6 G* L) = tau E* / (12 G*) sqrt(d / (2 R)), largest at d_max.
  auto link = [&](const char* name) -> const model::Link& {
    return m.machine.links[static_cast<std::size_t>(m.machine.find_link(name))];
  };
  const double weight = (link("wheel").mass + link("axle").mass) * 9.81;
  const double spin =
      link("wheel").inertia(1, 1) * std::fabs(sim.machine().joint_velocity(joint) - w0) / (t1 - t0);
  const Moduli mo = effective(1.0e8, 0.38, 7.9e10, 0.30);
  const double r = 0.01, mu_r = 0.22, d = rim.d_max;
  const double tau = mu_r * r / R + spin / (R * weight);
  const double creep = tau * mo.e_star / (12.0 * mo.g_star) * std::sqrt(d / (2.0 * R));
  fmt::print(
      "wheel: omega R / v = {:.5f}; over {:.0f} rim-grain contact samples: rim against grain "
      "surface {:+.3e} v (creep allowed {:.3e} v), grain surface against ground {:+.4f} v, "
      "deepest overlap {:.3f} mm, traction bound {:.4f} F_n; particles {} -> {}, removed {}\n",
      ratio, rim.count, slip, creep, surface, d * 1e3, tau, n0, sim.bed().n, sim.bed().removed);
  EXPECT_GT(ratio, 0.0) << "rolling forward is a positive joint speed";
  // Why |slip|: the traction at a contact changes sign as the grains' spins do; the bound
  // is on its size.
  EXPECT_LE(std::fabs(slip), creep);
  // The account: at a contact the rim moves at v - omega h along x (h: the contact point's
  // depth below the axle) and the grain surface at that less the slip and the x part of
  // the normal approach, g_n sin(theta) ~ v sin^2(theta), theta the contact's angle from
  // the bottom. So 1 - omega R / v = surface up to R / h - 1 (h >= R cos(pi / 96) - d, the
  // facets' flats) and sin^2(theta) <= 2 d / R: the global slip is the grains' motion.
  const double h_min = R * std::cos(std::acos(-1.0) / 96.0) - d;
  const double kinematic = R / h_min - 1.0 + 2.0 * d / R;
  fmt::print("wheel: 1 - omega R / v - surface = {:+.4f} (allowed {:.4f})\n", 1.0 - ratio - surface,
             kinematic + creep);
  EXPECT_LE(std::fabs(1.0 - ratio - surface), kinematic + creep);
  EXPECT_EQ(sim.bed().removed, 0u);
  EXPECT_EQ(sim.bed().n, n0);
}

}  // namespace
}  // namespace tilth
