// The committed M1 machine URDF against its layout: six units of the reference unit, 225 mm
// apart, in three symmetric pairs phased 120 deg apart, every loop closed at the zero pose,
// each tip where the four-bar puts it at its phase, closed meshes.
#include <gtest/gtest.h>

#include <urdf_parser/urdf_parser.h>
#include <cmath>
#include <numbers>
#include <string>

#include "m1_machine.h"
#include "urdf_pose.h"

namespace tilth::meshgen {
namespace {

const std::string kUrdf = std::string(TILTH_SOURCE_DIR) + "/models/m1_machine/m1_machine.urdf";

// Pose of a joint's child at joint angle 0, from its parent's pose.
Iso3 child(const urdf::ModelInterface& m, const std::string& joint, const Iso3& parent) {
  const auto j = m.getJoint(joint);
  EXPECT_TRUE(j) << joint;
  return j ? parent * to_iso(j->parent_to_joint_origin_transform) : parent;
}

TEST(M1Machine, SixUnitsAcrossTheWidthInThreeSymmetricPairs) {
  const M1Machine m = build_m1_machine();
  ASSERT_EQ(m.unit_y.size(), 6u);
  // SPEC M1: 1350 mm working width = 6 units x 225 mm.
  EXPECT_NEAR(m.unit_y.back() - m.unit_y.front() + m.lay.unit_pitch, 1350.0, 1e-9);
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_NEAR(m.unit_y[k], -m.unit_y[5 - k], 1e-9) << "unit " << k + 1;
    EXPECT_EQ(m.pair[k], m.pair[5 - k]) << "unit " << k + 1;
  }
  EXPECT_EQ(m.pair[2], 1);  // next to the gearbox
  EXPECT_EQ(m.pair[1], 2);
  EXPECT_EQ(m.pair[0], 3);
  // Pair k lags pair 1 by (k - 1) x 120 deg.
  for (std::size_t k = 0; k < 6; ++k)
    EXPECT_NEAR(m.phase[k], -2.0 * std::numbers::pi / 3.0 * (m.pair[k] - 1), 1e-12);
}

TEST(M1Machine, EveryLoopClosesAndEveryTipIsWhereTheFourBarPutsItAtItsPhase) {
  const M1Machine gen = build_m1_machine();
  const auto m = urdf::parseURDFFile(kUrdf);
  ASSERT_TRUE(m);
  for (std::size_t k = 0; k < 6; ++k) {
    const std::string n = std::to_string(k + 1);
    const Iso3 crank = child(*m, "crank_" + n, Iso3::Identity());
    const Iso3 coupler = child(*m, "coupler_pin_" + n, crank);
    const Iso3 rocker = child(*m, "rocker_" + n, Iso3::Identity());
    const Vec3 c_a = coupler * Vec3(gen.unit.fb.b, 0, 0);
    const Vec3 c_b = rocker * Vec3(gen.unit.fb.c, 0, 0);
    EXPECT_LT((c_a - c_b).norm(), 1e-9) << "unit " << n;
    // The tip E in the frame against the planar four-bar at the unit's phase.
    const FourBarPose q = pose(gen.unit.fb, gen.phase[k]);
    const Vec3 e = coupler * Vec3(gen.unit.fb.be, 0, 0);
    EXPECT_NEAR(e.x(), q.e.x, 1e-9) << "unit " << n;
    EXPECT_NEAR(e.z(), q.e.z, 1e-9) << "unit " << n;
    EXPECT_NEAR(e.y(), gen.unit_y[k] * 1e-3, 1e-12) << "unit " << n;
    // The crank axis is the frame's y axis for every unit (one crankshaft).
    EXPECT_NEAR(crank.translation().x(), 0.0, 1e-12) << "unit " << n;
    EXPECT_NEAR(crank.translation().z(), 0.0, 1e-12) << "unit " << n;
  }
}

TEST(M1Machine, EveryPartIsAClosedMeshOfPositiveMass) {
  const M1Machine m = build_m1_machine();
  std::vector<const LinkPart*> parts{&m.frame,  &m.grid,         &m.arm,
                                     &m.roller, &m.unit.coupler, &m.unit.rocker};
  for (const LinkPart& c : m.cranks) parts.push_back(&c);
  for (const LinkPart* p : parts) {
    std::string why;
    EXPECT_TRUE(shells_closed(p->mesh, &why)) << p->name << ": " << why;
    EXPECT_GT(p->mp.mass, 0.0) << p->name;
  }
  // The grid's gaps let soil spheres (20 mm) through and stop straw (100 mm long).
  EXPECT_GE(m.lay.grid_pitch - 2.0 * m.lay.grid_bar_r, 2.0 * 20.0);
  EXPECT_LT(m.lay.grid_pitch - 2.0 * m.lay.grid_bar_r, 100.0);
  EXPECT_EQ(m.grid_bars, 24);
}

}  // namespace
}  // namespace tilth::meshgen
