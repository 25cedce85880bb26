// The Bullet machine against closed-form mechanics: a compound pendulum's period, a motor
// holding an arm, the hitch's vertical and draft forces, a wheel rolling without slip, and
// Bullet's link poses against tilth's own forward kinematics.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "couple/simulation.h"
#include "model/kinematics.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

using testing::TempDir;

constexpr double kG = 9.81;

// Arm of mass m with its centre of mass L from the hinge, a small solid sphere of radius r.
std::string pendulum_urdf(double m, double L, double r) {
  double ic = 0.4 * m * r * r;
  return fmt::format(R"(<robot name="pendulum">
  <link name="base"><inertial><mass value="5"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="arm"><inertial><origin xyz="{L} 0 0"/><mass value="{m}"/>
    <inertia ixx="{ic}" iyy="{ic}" izz="{ic}" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="hinge" type="continuous"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/></joint>
</robot>)",
                     fmt::arg("L", L), fmt::arg("m", m), fmt::arg("ic", ic));
}

std::string scene_text(const std::string& machine, const std::string& extra = "") {
  return fmt::format(R"(
time: {{end: 3 s, mbd_dt: 0.5 ms, solver_iterations: 50}}
machine:
{}
output: {{log_every: 0.5 ms}}
{}
)",
                     machine, extra);
}

// Complete elliptic integral of the first kind by the arithmetic-geometric mean.
double elliptic_k(double k) {
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 30; ++i) {
    double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return std::numbers::pi / (2.0 * a);
}

TEST(Pendulum, PeriodFromHorizontalMatchesEllipticIntegral) {
  TempDir dir;
  const double m = 2.0, L = 0.5, r = 0.05;
  dir.write("p.urdf", pendulum_urdf(m, L, r));
  std::string path = dir.write("s.yaml", scene_text("  urdf: p.urdf\n  position: [0, 0, 2]"));
  model::Model model = testing::compile_scene(path);
  couple::Simulation sim(model, "");
  // Zero crossings of the arm's speed: t = 0 (released), T/2 (far side), T (back).
  std::vector<double> turns;
  double prev = 0.0, prev_t = 0.0;
  sim.on_row = [&](const std::vector<double>& row) {
    double t = row[0], w = row[2];
    if (t > 0.01 && prev != 0.0 && (w > 0) != (prev > 0))
      turns.push_back(prev_t + (t - prev_t) * prev / (prev - w));
    prev = w;
    prev_t = t;
  };
  sim.advance(2.5);
  ASSERT_GE(turns.size(), 2u);
  const double i_pivot = 0.4 * m * r * r + m * L * L;
  // Released at 90 deg from the bottom: T = 4 sqrt(I / (m g L)) K(sin 45 deg).
  const double period =
      4.0 * std::sqrt(i_pivot / (m * kG * L)) * elliptic_k(std::sin(std::numbers::pi / 4));
  fmt::print("pendulum: period {:.5f} s simulated, {:.5f} s closed form\n", turns[1], period);
  EXPECT_NEAR(turns[1], period, 0.005 * period) << "half period at " << turns[0];
  EXPECT_NEAR(turns[0], period / 2, 0.005 * period);
}

TEST(Pendulum, MotorHoldingTheArmCarriesTheGravityTorqueAndTheHitchTheWeight) {
  TempDir dir;
  const double m = 3.0, L = 0.4;
  dir.write("p.urdf", pendulum_urdf(m, L, 0.05));
  std::string path = dir.write(
      "s.yaml",
      scene_text(
          "  urdf: p.urdf\n  position: [0, 0, 2]\n  drives: {hold: {joint: hinge, speed: 0 rpm}}"));
  model::Model model = testing::compile_scene(path, {{"time.end", "0.5 s"}});
  couple::Simulation sim(model, "");
  sim.advance(0.5);
  // Gravity's torque about +y on an arm along +x is +m g L; the motor must supply -m g L.
  EXPECT_NEAR(sim.machine().drive_effort(0), -m * kG * L, 1e-3 * m * kG * L);
  EXPECT_NEAR(sim.machine().hitch_vertical(), (5.0 + m) * kG, 1e-3 * (5.0 + m) * kG);
  EXPECT_NEAR(sim.machine().joint_position(0), 0.0, 1e-4);
}

TEST(Hitch, SlidingSledDraftIsCoulombFrictionOfWeightPlusDownForce) {
  TempDir dir;
  dir.write("sled.urdf", R"(<robot name="sled">
  <link name="sled"><inertial><mass value="10"/><inertia ixx="0.05" iyy="0.05" izz="0.05" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
</robot>)");
  std::string path = dir.write("s.yaml", scene_text(R"(  urdf: sled.urdf
  position: [0, 0, 0.05]
  hitch: {speed: 0.5 m/s, vertical: float, down_force: 50 N})",
                                                    "ground: {height: 0 m, friction: 0.4}"));
  model::Model model = testing::compile_scene(path, {{"time.end", "2 s"}});
  couple::Simulation sim(model, "");
  sim.advance(0.5);
  couple::SignalStats draft;
  sim.on_row = [&](const std::vector<double>&) { draft.add(sim.machine().hitch_draft()); };
  sim.advance(2.0);
  const double expected = 0.4 * (10 * kG + 50.0);
  fmt::print("sled: mean draft {:.4f} N, Coulomb {:.4f} N\n", draft.mean(), expected);
  EXPECT_NEAR(draft.mean(), expected, 0.01 * expected);
  EXPECT_DOUBLE_EQ(sim.machine().hitch_vertical(), -50.0);
  EXPECT_NEAR(sim.machine().hitch_speed(), 0.5, 1e-6);
}

TEST(Wheel, PassiveWheelPulledOnGroundRollsWithoutSlip) {
  TempDir dir;
  const double R = 0.3, m = 20.0, h = 0.1;
  double iyy = 0.5 * m * R * R, ixx = m * (3 * R * R + h * h) / 12.0;
  dir.write("wheel.urdf", fmt::format(R"(<robot name="cart">
  <link name="axle"><inertial><mass value="10"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="wheel"><inertial><mass value="{m}"/><inertia ixx="{ixx}" iyy="{iyy}" izz="{ixx}" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="{R}" length="{h}"/></geometry></collision></link>
  <joint name="wheel" type="continuous"><parent link="axle"/><child link="wheel"/><axis xyz="0 1 0"/></joint>
</robot>)",
                                      fmt::arg("m", m), fmt::arg("ixx", ixx), fmt::arg("iyy", iyy),
                                      fmt::arg("R", R), fmt::arg("h", h)));
  std::string path = dir.write("s.yaml", scene_text(R"(  urdf: wheel.urdf
  position: [0, 0, 0.3]
  hitch: {speed: 1 m/s, vertical: float, down_force: 0 N})",
                                                    "ground: {friction: 0.8}"));
  model::Model model = testing::compile_scene(path);
  couple::Simulation sim(model, "");
  sim.advance(3.0);
  const double v = sim.machine().hitch_speed();
  EXPECT_NEAR(v, 1.0, 1e-6);
  // Rolling along +x about a +y axle: omega = v / R.
  fmt::print("wheel: omega {:.5f} rad/s, v/R {:.5f} rad/s\n", sim.machine().joint_velocity(0),
             v / R);
  EXPECT_NEAR(sim.machine().joint_velocity(0), v / R, 0.01 * v / R);
  // The axle stays at the wheel's radius: the wheel carries the cart.
  EXPECT_NEAR(sim.machine().hitch_height(), R, 2e-3);
}

TEST(Kinematics, BulletLinkPosesMatchForwardKinematicsOfTheUrdf) {
  TempDir dir;
  // Joint frames rotated and inertias with products of inertia exercise the principal frames.
  dir.write("chain.urdf", R"(<robot name="chain">
  <link name="a"><inertial><origin xyz="0.01 0.02 0.03" rpy="0.1 0.2 0.3"/><mass value="4"/>
    <inertia ixx="0.2" iyy="0.3" izz="0.4" ixy="0.01" ixz="0.02" iyz="0.03"/></inertial></link>
  <link name="b"><inertial><origin xyz="0.2 0.05 -0.02" rpy="0.4 -0.2 0.1"/><mass value="2"/>
    <inertia ixx="0.02" iyy="0.05" izz="0.04" ixy="0.003" ixz="-0.002" iyz="0.001"/></inertial></link>
  <link name="c"><inertial><origin xyz="0.1 0 0.05"/><mass value="1"/>
    <inertia ixx="0.01" iyy="0.02" izz="0.015" ixy="0.001" ixz="0" iyz="0.002"/></inertial></link>
  <link name="d"><inertial><origin xyz="0 0.1 0"/><mass value="0.5"/>
    <inertia ixx="0.003" iyy="0.002" izz="0.004" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/><origin xyz="0.1 0.2 0" rpy="0.3 0.1 -0.2"/><axis xyz="0 0.6 0.8"/></joint>
  <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><origin xyz="0.3 0 0.1" rpy="0 0.5 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j3" type="prismatic"><parent link="c"/><child link="d"/><origin xyz="0.2 0 0" rpy="0 0 0.7"/><axis xyz="0 1 0"/><limit lower="-0.5" upper="0.5" effort="1" velocity="1"/></joint>
</robot>)");
  std::string path = dir.write("s.yaml", scene_text(R"(  urdf: chain.urdf
  position: [0.5, -0.2, 1.5]
  rpy: [0.2, -0.1, 0.4]
  hitch: {speed: 0.3 m/s})"));
  model::Model model = testing::compile_scene(path);
  couple::Simulation sim(model, "");
  sim.advance(0.4);
  const mbd::Multibody& mb = sim.machine();
  std::vector<double> q(model.machine.joints.size());
  for (std::size_t j = 0; j < q.size(); ++j) q[j] = mb.joint_position(static_cast<int>(j));
  EXPECT_GT(std::abs(q[0]) + std::abs(q[1]) + std::abs(q[2]), 0.05)
      << "the chain should have moved";
  Iso3 root = mb.link_state(model.machine.root).pose;
  EXPECT_NEAR(root.translation().x(), 0.5 + 0.3 * 0.4, 1e-6);
  std::vector<Iso3> expected = model::link_poses(model.machine, root, q);
  for (std::size_t l = 0; l < expected.size(); ++l) {
    Iso3 got = mb.link_state(static_cast<int>(l)).pose;
    EXPECT_LT((got.translation() - expected[l].translation()).norm(), 1e-9)
        << model.machine.links[l].name;
    EXPECT_LT((got.linear() - expected[l].linear()).norm(), 1e-9) << model.machine.links[l].name;
  }
}

}  // namespace
}  // namespace tilth
