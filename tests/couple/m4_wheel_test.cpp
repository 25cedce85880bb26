// SPEC M4's throwing wheel: one stalk on a blade of the spinning wheel leaves with the exit
// speed of SPEC's blade ODE, and the blade count is the scene's pattern, not a model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include <fmt/format.h>

#include "couple/bed_source.h"
#include "couple/simulation.h"
#include "dem/clumps/clump_motion.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

constexpr double kOmega = 400.0 * 2.0 * std::numbers::pi / 60.0;  // rad/s, SPEC M4
constexpr double kR = 0.14;                                       // m, the disc's radius
constexpr double kG = 9.81;
constexpr double kMuDisc = 0.45;  // stalk-steel, the disc
constexpr double kMuBlade = 0.5;  // stalk-rubber, the blade

// The wheel and its one blade with a floor far below; the stream never starts (the bed is
// empty until the test places its stalk).
std::string wheel_scene(int blades) {
  return fmt::format(
      R"(tilth: 1
time: {{end: 0.3 s}}
bed:
  dt: 0.2 rayleigh
  materials:
    stalk: {{density: 1350 kg/m^3, shear_modulus: 6.9e7 Pa, poisson: 0.35}}
    steel: {{density: 7850 kg/m^3, shear_modulus: 79.4e9 Pa, poisson: 0.30}}
    rubber: {{density: 1200 kg/m^3, shear_modulus: 6.9e7 Pa, poisson: 0.45}}
    soil: {{density: 1800 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.25}}
  pairs:
    stalk-stalk: {{restitution: 0.45, friction: 0.5, rolling_friction: 0.05}}
    stalk-steel: {{restitution: 0.5, friction: {mu_disc}, rolling_friction: 0.05}}
    stalk-rubber: {{restitution: 0.3, friction: {mu_blade}, rolling_friction: 0.05}}
    stalk-soil: {{restitution: 0.2, friction: 0.6, rolling_friction: 0.05}}
  bin: {{origin: [-1 m, -1 m, 0], size: [2 m, 4 m, 1.5 m], material: soil, walls: floor}}
  templates:
    stalk: {{material: stalk, spheres: 12, radius: 3.5 mm, length: 126 mm}}
  sources:
    later: {{template: stalk, place: centres, region: {{lo: [0, 0, 1 m], hi: [0.1 m, 0.1 m, 1.1 m]}},
             mass_rate: 1 kg/s, start: 100 s}}
machine:
  urdf: {urdf}
  position: [0, 0, 1.0 m]
  patterns:
    blades: {{link: blade, count: {blades}}}
  drives:
    wheel: {{joint: wheel, speed: 400 rpm, max_torque: 1000 N*m}}
  contacts:
    wheel: {{material: steel}}
    blade: {{material: rubber}}
  hitch: {{speed: 0 m/s, vertical: held}}
)",
      fmt::arg("mu_disc", kMuDisc), fmt::arg("mu_blade", kMuBlade), fmt::arg("blades", blades),
      fmt::arg("urdf", testing::source_dir() + "/models/m4_side_throw/m4_side_throw.urdf"));
}

// SPEC M4's blade ODE with the disc's and the blade's frictions apart (SPEC's single mu is
// mu_d = mu_b): r'' = r w^2 - mu_d g - 2 mu_b w r', from r0 at rest on the blade, by RK4
// with 1 us steps to r = R; returns the exit speed sqrt(r'^2 + (w R)^2).
double ode_exit_speed(double r0) {
  auto acc = [](double r, double rd) {
    return r * kOmega * kOmega - kMuDisc * kG - 2.0 * kMuBlade * kOmega * rd;
  };
  double r = r0, rd = 0.0;
  const double h = 1e-6;
  while (r < kR) {
    const double k1r = rd, k1v = acc(r, rd);
    const double k2r = rd + 0.5 * h * k1v, k2v = acc(r + 0.5 * h * k1r, rd + 0.5 * h * k1v);
    const double k3r = rd + 0.5 * h * k2v, k3v = acc(r + 0.5 * h * k2r, rd + 0.5 * h * k2v);
    const double k4r = rd + h * k3v, k4v = acc(r + h * k3r, rd + h * k3v);
    const double rn = r + h / 6.0 * (k1r + 2 * k2r + 2 * k3r + k4r);
    const double vn = rd + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (rn >= kR) {  // linear to r = R inside the last step
      const double f = (kR - r) / (rn - r);
      rd += f * (vn - rd);
      break;
    }
    r = rn;
    rd = vn;
  }
  return std::sqrt(rd * rd + kOmega * kOmega * kR * kR);
}

// SPEC M4: "a stalk on a blade: r'' = r w^2 - mu g - 2 mu w r'; leaves the wheel with
// v^2 = r'^2 + (w R)^2". One stalk (the 12-sphere clump of the scene) laid along blade 1's
// leading face on the disc, turning with it, is let go; its speed when its centre passes
// the disc's rim is the ODE's within 5 %.
TEST(M4Wheel, StalkOnABladeLeavesWithTheOdeExitSpeed) {
  testing::TempDir dir;
  const std::string path = dir.write("wheel.yaml", wheel_scene(1));
  model::Model m = testing::compile_scene(path);
  couple::BedReport report;
  couple::Simulation sim(m, "", couple::prepare_bed(*m.bed, report));
  sim.advance(0.05);  // the wheel up to speed
  const int wheel = m.machine.find_link("wheel");
  ASSERT_GE(wheel, 0);
  const mbd::LinkState ws = sim.machine().link_state(wheel);
  ASSERT_NEAR(ws.w.z(), kOmega, 1e-3 * kOmega);
  // Blade 1 lies along the wheel's +x; turning counter-clockwise, its +y face leads.
  const double r0 = 0.095, rs = 3.5e-3, half_blade = 5e-3;
  const Vec3 local(r0, half_blade + rs, rs);
  const Vec3 x = ws.pose * local;
  const Vec3 axis_x = ws.pose.linear() * Vec3::UnitX();
  // The template's long axis is its body x: turn it onto the blade's direction.
  const Quat q = Quat::FromTwoVectors(Vec3::UnitX(), axis_x);
  const Vec3 centre = ws.pose.translation();
  const Vec3 v = ws.w.cross(x - centre);
  dem::add_clump(*m.bed->dem, sim.bed(), 0, x, q, v, ws.w);
  const double ode = ode_exit_speed(r0);
  double exit_speed = std::nan(""), t_exit = 0.0, r_prev = r0, v_prev = v.norm();
  for (int k = 0; k < 400 && std::isnan(exit_speed); ++k) {
    sim.advance(sim.time() + 2e-4);
    ASSERT_EQ(sim.bed().clumps.size(), 1u);
    const Vec3 xc = sim.bed().clumps.x[0], vc = sim.bed().clumps.v[0];
    const Vec3 d = xc - centre;
    const double r = std::hypot(d.x(), d.y());
    if (r >= kR) {  // linear to r = R between the samples
      const double f = (kR - r_prev) / (r - r_prev);
      exit_speed = v_prev + f * (vc.norm() - v_prev);
      t_exit = sim.time();
    }
    r_prev = r;
    v_prev = vc.norm();
  }
  std::printf(
      "stalk on a blade at 400 r/min from r0 = %.3f m: exit speed %.4f m/s at t = %.4f s, "
      "ODE %.4f m/s (%+.2f %%)\n",
      r0, exit_speed, t_exit, ode, 100.0 * (exit_speed / ode - 1.0));
  ASSERT_FALSE(std::isnan(exit_speed)) << "the stalk never reached the rim";
  EXPECT_NEAR(exit_speed, ode, 0.05 * ode);
}

// machine.patterns: the blade count changes the machine's links (2, 3 or 4 blades from the
// one in the URDF), turned evenly about the wheel's axis, each touching the bed as rubber.
TEST(M4Wheel, BladeCountIsAScenePatternOfTheOneBlade) {
  testing::TempDir dir;
  for (int blades : {2, 3, 4}) {
    const std::string path = dir.write(fmt::format("wheel{}.yaml", blades), wheel_scene(blades));
    model::Model m = testing::compile_scene(path);
    ASSERT_EQ(m.patterns.size(), 1u);
    EXPECT_EQ(m.patterns[0].copies.size(), static_cast<std::size_t>(blades - 1));
    int rubber_links = 0;
    for (const model::CoupledLink& cl : m.coupled)
      rubber_links +=
          m.machine.links[static_cast<std::size_t>(cl.link)].name.rfind("blade", 0) == 0;
    EXPECT_EQ(rubber_links, blades);
    couple::BedReport report;
    couple::Simulation sim(m, "", couple::prepare_bed(*m.bed, report));
    sim.advance(0.01);
    // Each copy's blade centre sits k 360/n deg on from blade 1's about the wheel's axis.
    const mbd::LinkState w = sim.machine().link_state(m.machine.find_link("wheel"));
    const Vec3 first = w.pose.inverse() * sim.machine().link_state(m.patterns[0].original).com;
    for (std::size_t k = 0; k < m.patterns[0].copies.size(); ++k) {
      const Vec3 c = w.pose.inverse() * sim.machine().link_state(m.patterns[0].copies[k]).com;
      const double turn = std::atan2(c.y(), c.x()) - std::atan2(first.y(), first.x());
      const double want = 2.0 * std::numbers::pi * static_cast<double>(k + 1) / blades;
      EXPECT_NEAR(std::remainder(turn - want, 2.0 * std::numbers::pi), 0.0, 1e-6)
          << blades << " blades, copy " << k + 2;
      EXPECT_NEAR(c.z(), first.z(), 1e-9);
      EXPECT_NEAR(std::hypot(c.x(), c.y()), std::hypot(first.x(), first.y()), 1e-9);
    }
  }
}

}  // namespace
}  // namespace tilth
