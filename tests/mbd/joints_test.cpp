// Passive joint springs and dampers, joint limits, a prismatic drive, and the numerical
// failure channel, each against closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.h"
#include "couple/simulation.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

using testing::TempDir;

// A wheel of polar inertia `iyy` on a hinge about y (gravity off: its centre is on the axis).
std::string flywheel_urdf(double iyy, const std::string& joint_extra = "",
                          const std::string& type = "continuous") {
  return fmt::format(R"(<robot name="fly">
  <link name="base"><inertial><mass value="5"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="disc"><inertial><mass value="2"/><inertia ixx="0.01" iyy="{}" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="hinge" type="{}"><parent link="base"/><child link="disc"/><axis xyz="0 1 0"/>{}</joint>
</robot>)",
                     iyy, type, joint_extra);
}

std::string scene(const std::string& machine_extra, const std::string& end = "2 s",
                  const std::string& dt = "0.5 ms") {
  return fmt::format(R"(
gravity: [0, 0, 0]
time: {{end: {}, mbd_dt: {}}}
machine:
  urdf: m.urdf
{}
output: {{log_every: {}}}
)",
                     end, dt, machine_extra, dt);
}

// Half periods from the zero crossings of the joint speed.
std::vector<double> speed_reversals(couple::Simulation& sim, double until) {
  std::vector<double> turns;
  double prev = 0.0, prev_t = 0.0;
  sim.on_row = [&](const std::vector<double>& row) {
    double t = row[0], w = row[2];
    if (prev != 0.0 && (w > 0) != (prev > 0))
      turns.push_back(prev_t + (t - prev_t) * prev / (prev - w));
    prev = w;
    prev_t = t;
  };
  sim.advance(until);
  return turns;
}

TEST(PassiveJoint, TorsionSpringGivesHarmonicPeriod) {
  TempDir dir;
  const double iyy = 0.05, k = 20.0;
  dir.write("m.urdf", flywheel_urdf(iyy));
  std::string path =
      dir.write("s.yaml", scene("  joints: {hinge: {stiffness: 20 N*m/rad, rest: 30 deg}}"));
  model::Model m = testing::compile_scene(path);
  couple::Simulation sim(m, "");
  std::vector<double> turns = speed_reversals(sim, 2.0);
  ASSERT_GE(turns.size(), 3u);
  const double period = 2 * std::numbers::pi * std::sqrt(iyy / k);
  double measured = turns[2] - turns[0];
  fmt::print("torsion spring: period {:.5f} s simulated, {:.5f} s closed form\n", measured, period);
  EXPECT_NEAR(measured, period, 0.002 * period);
}

TEST(PassiveJoint, ViscousDamperDecaysSpeedExponentially) {
  TempDir dir;
  const double iyy = 0.05, c = 0.1;
  dir.write("m.urdf", flywheel_urdf(iyy));
  std::string path = dir.write(
      "s.yaml",
      scene("  joints: {hinge: {damping: 0.1 N*m*s/rad}}\n  drives: {}\n", "1 s", "0.1 ms"));
  model::Model m = testing::compile_scene(path);
  // Spin it up: the passive joint starts at rest, so give it speed through a drive-free start.
  ASSERT_EQ(m.qdot0.size(), 1u);
  m.qdot0[0] = 10.0;
  couple::Simulation sim(m, "");
  sim.advance(1.0);
  const double expected = 10.0 * std::exp(-c / iyy * 1.0);
  fmt::print("damper: speed {:.5f} rad/s after 1 s, closed form {:.5f}\n",
             sim.machine().joint_velocity(0), expected);
  EXPECT_NEAR(sim.machine().joint_velocity(0), expected, 0.005 * expected);
}

TEST(JointLimit, ArmStopsAtItsLimit) {
  TempDir dir;
  dir.write("m.urdf", R"(<robot name="arm">
  <link name="base"><inertial><mass value="5"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="arm"><inertial><origin xyz="0.5 0 0"/><mass value="2"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="hinge" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/>
    <limit lower="-0.3" upper="0.6" effort="100" velocity="10"/></joint>
</robot>)");
  // Gravity on: the arm along +x falls, turning positively about +y, onto its upper limit.
  std::string path = dir.write("s.yaml", R"(
time: {end: 2 s, mbd_dt: 1 ms}
machine: {urdf: m.urdf, position: [0, 0, 2]}
output: {log_every: 1 ms}
)");
  model::Model m = testing::compile_scene(path);
  couple::Simulation sim(m, "");
  double max_angle = -1.0;
  sim.on_row = [&](const std::vector<double>& row) { max_angle = std::max(max_angle, row[1]); };
  sim.advance(2.0);
  fmt::print("joint limit: largest angle {:.4f} rad (limit 0.6), final {:.4f}\n", max_angle,
             sim.machine().joint_position(0));
  EXPECT_LT(max_angle, 0.6 + 0.02);
  EXPECT_NEAR(sim.machine().joint_position(0), 0.6, 5e-3);
}

TEST(PrismaticDrive, LiftAtConstantSpeedCarriesTheWeight) {
  TempDir dir;
  dir.write("m.urdf", R"(<robot name="lift">
  <link name="base"><inertial><mass value="5"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="load"><inertial><mass value="7"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="lift" type="prismatic"><parent link="base"/><child link="load"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1000" velocity="1"/></joint>
</robot>)");
  std::string path = dir.write("s.yaml", R"(
time: {end: 1 s, mbd_dt: 1 ms}
machine:
  urdf: m.urdf
  position: [0, 0, 2]
  drives: {lift: {speed: 0.2 m/s, max_force: 500 N}}
output: {log_every: 10 ms}
)");
  model::Model m = testing::compile_scene(path);
  couple::Simulation sim(m, "");
  ASSERT_EQ(sim.columns()[3], "lift.force");
  sim.advance(1.0);
  EXPECT_NEAR(sim.machine().drive_effort(0), 7 * 9.81, 1e-3 * 7 * 9.81);
  EXPECT_NEAR(sim.machine().joint_position(0), 0.2, 1e-3);
  EXPECT_NEAR(sim.machine().hitch_vertical(), 12 * 9.81, 1e-3 * 12 * 9.81);
}

TEST(NumericalFailure, SpringTooStiffForTheStepIsRefusedWithTheNumbers) {
  TempDir dir;
  dir.write("m.urdf", flywheel_urdf(1e-4));
  // omega dt = sqrt(k / I) dt = 1e4 * 1e-3 = 10: far beyond the explicit spring's limit of 2.
  std::string path = dir.write(
      "s.yaml", scene("  joints: {hinge: {stiffness: 1e4 N*m/rad, rest: 10 deg}}", "5 s", "1 ms"));
  try {
    testing::compile_scene(path);
    FAIL() << "the scene should have been refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, path);
    EXPECT_EQ(e.where().line, 6);
    EXPECT_NE(e.message().find("omega dt = 10.00"), std::string::npos) << e.what();
  }
  // At a step 50 times shorter the same spring is accepted.
  EXPECT_NO_THROW(testing::compile_scene(path, {{"time.mbd_dt", "0.02 ms"}}));
}

TEST(NumericalFailure, UnstableSpringStopsWithDiagnosisNotNaN) {
  TempDir dir;
  dir.write("m.urdf", flywheel_urdf(1e-4));
  std::string path = dir.write(
      "s.yaml", scene("  joints: {hinge: {stiffness: 1 N*m/rad, rest: 10 deg}}", "5 s", "1 ms"));
  model::Model m = testing::compile_scene(path);
  // Past the start-up check on purpose: the run itself must stop, not log garbage.
  m.passive[0].stiffness = 1e4;
  couple::Simulation sim(m, "");
  try {
    sim.advance(5.0);
    FAIL() << "the run should have stopped";
  } catch (const NumericalError& e) {
    EXPECT_LT(e.time(), 5.0);
    EXPECT_NE(std::string(e.what()).find("hinge"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mbd_dt"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tilth
