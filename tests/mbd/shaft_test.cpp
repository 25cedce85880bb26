// A drive of several joints on one shaft (machine.drives.NAME.joints): the joints keep
// their phases under unequal loads, each carries its own load's closed-form torque, and
// the logged total is their sum (SPEC M1: six cranks on one crankshaft).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.h"
#include "couple/simulation.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

using testing::TempDir;

constexpr double kG = 9.81;
constexpr double kPi = std::numbers::pi;
constexpr double kL = 0.2;                             // m, each arm's centre of mass from the axis
constexpr std::array<double, 3> kMass{3.0, 2.0, 1.0};  // kg: unequal loads
// Each arm's phase is in its joint frame (a pitch about +y), as the M1 machine's cranks.
constexpr std::array<double, 3> kPhase{0.0, 2.0 * kPi / 3.0, 4.0 * kPi / 3.0};

// Three arms of kMass on three hinges about +y at one point, keyed at kPhase.
std::string arms_urdf() {
  std::string links, joints;
  for (int k = 0; k < 3; ++k) {
    links += fmt::format(
        R"(  <link name="arm{0}"><inertial><origin xyz="{1} 0 0"/><mass value="{2}"/>
    <inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
)",
        k, kL, kMass[static_cast<std::size_t>(k)]);
    joints += fmt::format(
        R"(  <joint name="hinge{0}" type="continuous"><parent link="base"/><child link="arm{0}"/>
    <origin xyz="0 {1} 0" rpy="0 {2} 0"/><axis xyz="0 1 0"/></joint>
)",
        k, 0.1 * k, kPhase[static_cast<std::size_t>(k)]);
  }
  return R"(<robot name="shaft">
  <link name="base"><inertial><mass value="5"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
)" + links +
         joints + "</robot>\n";
}

std::string scene(const std::string& drives) {
  return fmt::format(R"(
time: {{end: 2 s, mbd_dt: 0.5 ms, solver_iterations: 50}}
machine:
  urdf: m.urdf
  position: [0, 0, 1]
  drives:
{}
output: {{log_every: 0.5 ms}}
)",
                     drives);
}

std::size_t column(const couple::Simulation& sim, const std::string& name) {
  const auto& c = sim.columns();
  const auto it = std::find(c.begin(), c.end(), name);
  EXPECT_NE(it, c.end()) << name;
  return static_cast<std::size_t>(it - c.begin());
}

TEST(Shaft, JointsKeepTheirPhasesAndEachCarriesItsOwnLoad) {
  TempDir dir;
  dir.write("m.urdf", arms_urdf());
  const std::string path = dir.write(
      "s.yaml",
      scene("    shaft: {joints: [hinge0, hinge1, hinge2], speed: 120 rpm, max_torque: 100 N*m}"));
  model::Model m = testing::compile_scene(path);
  ASSERT_EQ(m.shafts.size(), 1u);
  couple::Simulation sim(m, "");
  const double omega = 120.0 * 2.0 * kPi / 60.0;
  std::array<std::size_t, 3> angle{}, torque{};
  for (std::size_t k = 0; k < 3; ++k) {
    angle[k] = column(sim, fmt::format("hinge{}.angle", k));
    torque[k] = column(sim, fmt::format("hinge{}.torque", k));
  }
  const std::size_t total = column(sim, "shaft.torque");
  double phase_err = 0.0, torque_err = 0.0, sum_err = 0.0;
  int rows = 0;
  sim.on_row = [&](const std::vector<double>& row) {
    const double t = row[0];
    if (t < 0.1) return;  // the first steps, while the motors take up the load
    double sum = 0.0;
    for (std::size_t k = 0; k < 3; ++k) {
      phase_err = std::max(phase_err, std::abs(row[angle[k]] - omega * t));
      // Gravity's torque about +y on arm k at world angle theta is +m g L cos(theta) (the
      // arm's +x turned by theta about +y); at constant speed the drive supplies its negative.
      const double theta = kPhase[k] + row[angle[k]];
      const double expected = -kMass[k] * kG * kL * std::cos(theta);
      torque_err = std::max(torque_err, std::abs(row[torque[k]] - expected));
      sum += row[torque[k]];
    }
    sum_err = std::max(sum_err, std::abs(row[total] - sum));
    ++rows;
  };
  sim.advance(2.0);
  const double scale = kMass[0] * kG * kL;
  fmt::print(
      "shaft of 3 arms, 4 turns: phase error {:.3g} rad, torque error {:.3g} N*m "
      "({:.3g} of the largest load), total minus sum {:.3g} N*m\n",
      phase_err, torque_err, torque_err / scale, sum_err);
  ASSERT_GT(rows, 3000);
  EXPECT_LT(phase_err, 1e-4);
  EXPECT_LT(torque_err, 0.01 * scale);
  EXPECT_LT(sum_err, 1e-12 * scale);
}

TEST(Shaft, IsRefusedForAJointWithADriveOrANameOfAJoint) {
  TempDir dir;
  dir.write("m.urdf", arms_urdf());
  const std::string twice =
      dir.write("twice.yaml", scene("    shaft: {joints: [hinge0, hinge1], speed: 60 rpm}\n"
                                    "    hinge1: {speed: 60 rpm}"));
  EXPECT_THROW(
      {
        try {
          testing::compile_scene(twice);
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("joint 'hinge1' already has a drive"),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      InputError);
  const std::string named =
      dir.write("named.yaml", scene("    hinge2: {joints: [hinge0, hinge1], speed: 60 rpm}"));
  EXPECT_THROW(testing::compile_scene(named), InputError);
  const std::string one =
      dir.write("one.yaml", scene("    shaft: {joints: [hinge0], speed: 60 rpm}"));
  EXPECT_THROW(testing::compile_scene(one), InputError);
}

}  // namespace
}  // namespace tilth
