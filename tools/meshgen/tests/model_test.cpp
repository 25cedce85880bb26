// The committed URDF files against the four-bar they describe: zero pose assembled,
// loop closed at every crank angle with the URDF's own joint frames, mount angle, the
// closed-form travel of C, tossing direction, determinism of the generator.
#include <gtest/gtest.h>

#include <urdf_parser/urdf_parser.h>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "m1_model.h"
#include "urdf_pose.h"

namespace tilth::meshgen {
namespace {

constexpr double kPi = std::numbers::pi;
const std::string kDir = std::string(TILTH_SOURCE_DIR) + "/models/m1_tossing/";

// World pose of a joint's child link at joint angle q, given the parent's world pose.
Iso3 child_pose(const urdf::ModelInterface& m, const std::string& joint, const Iso3& parent,
                double q) {
  const auto j = m.getJoint(joint);
  EXPECT_TRUE(j) << joint;
  const Vec3 axis(j->axis.x, j->axis.y, j->axis.z);
  return parent * to_iso(j->parent_to_joint_origin_transform) * Eigen::AngleAxisd(q, axis);
}

struct Chains {
  Vec3 c_from_coupler, c_from_rocker, e;
};

// C through frame->crank->coupler and through frame->rocker, and tip E, in the frame link.
Chains chains(const urdf::ModelInterface& m, double q_crank, double q_pin, double q_rocker) {
  const Iso3 crank = child_pose(m, "crank", Iso3::Identity(), q_crank);
  const Iso3 coupler = child_pose(m, "coupler_pin", crank, q_pin);
  const Iso3 rocker = child_pose(m, "rocker", Iso3::Identity(), q_rocker);
  return {coupler * Vec3(0.314, 0, 0), rocker * Vec3(0.314, 0, 0), coupler * Vec3(0.597, 0, 0)};
}

urdf::ModelInterfaceSharedPtr load(const std::string& file) {
  auto m = urdf::parseURDFFile(kDir + file);
  EXPECT_TRUE(m) << file;
  return m;
}

TEST(M1Urdf, ZeroConfigurationClosesTheLoop) {
  for (const std::string f : {"m1_unit.urdf", "m1_unit_ad_vertical.urdf"}) {
    const auto m = load(f);
    ASSERT_TRUE(m);
    const Chains c = chains(*m, 0, 0, 0);
    EXPECT_LT((c.c_from_coupler - c.c_from_rocker).norm(), 1e-9) << f;
    EXPECT_EQ(m->getRoot()->name, "frame");
    EXPECT_EQ(m->getJoint("crank")->type, urdf::Joint::CONTINUOUS);
    EXPECT_EQ(m->getJoint("coupler_pin")->type, urdf::Joint::CONTINUOUS);
    EXPECT_EQ(m->getJoint("rocker")->parent_link_name, "frame");
    // Zero crank angle: A->B along A->D (SPEC's theta = 0), |AB| = a.
    const Iso3 crank = child_pose(*m, "crank", Iso3::Identity(), 0.0);
    const Vec3 b = crank * Vec3(0.121, 0, 0);
    const Vec3 d = to_iso(m->getJoint("rocker")->parent_to_joint_origin_transform).translation();
    EXPECT_NEAR(d.norm(), 0.422, 1e-12) << f;
    EXPECT_NEAR(b.normalized().dot(d.normalized()), 1.0, 1e-12) << f;
  }
}

// At every crank angle the solver's coupler and rocker angles, applied to the URDF's
// joints, keep C on both links within 1e-9 m; E follows the solver's tip.
TEST(M1Urdf, LoopClosedOverTheCycleWithUrdfFrames) {
  const auto m = load("m1_unit.urdf");
  ASSERT_TRUE(m);
  const double psi = solve_mount_angle(FourBar{}, -25.0 * kPi / 180, 0.0);
  FourBar fb;
  fb.psi = psi;
  const FourBarPose p0 = pose(fb, 0.0);
  double worst = 0.0;
  for (int i = 0; i < 360; ++i) {
    const double t = 2 * kPi * i / 360;
    const FourBarPose p = pose(fb, t);
    const Chains c =
        chains(*m, t, (p.coupler - p.crank) - (p0.coupler - p0.crank), p.rocker - p0.rocker);
    worst = std::max(worst, (c.c_from_coupler - c.c_from_rocker).norm());
    EXPECT_NEAR(c.e.x(), p.e.x, 1e-9);
    EXPECT_NEAR(c.e.z(), p.e.z, 1e-9);
  }
  EXPECT_LT(worst, 1e-9);
}

// SPEC: "at its top position E is at the height of hinge D"; psi near the lead's -19..-20.
TEST(M1Kinematics, MountAngleBringsTopOfTipToHingeD) {
  FourBar fb;
  fb.psi = solve_mount_angle(fb, -25.0 * kPi / 180, 0.0);
  EXPECT_NEAR(fb.psi * 180 / kPi, -19.2147, 0.0005);
  EXPECT_NEAR(max_tip_height(fb, nullptr), pose(fb, 0).d.z, 1e-9);
  // Dense independent sampling never goes above D.
  for (int i = 0; i < 20000; ++i)
    EXPECT_LE(tip_height(fb, 2 * kPi * i / 20000), pose(fb, 0).d.z + 1e-12);
  // The chosen branch takes E below A and D.
  EXPECT_LT(min_tip_height(fb, nullptr), pose(fb, 0).d.z - 0.25);
}

// Frame bar vertical: at the collinear positions |AC| = b + a and b - a, and with D at
// (0, -d) the height of C is z = -(r^2 + d^2 - c^2) / (2 d); the travel is
// ((a+b)^2 - (b-a)^2) / (2 d) = 2 a b / d = 180.07 mm for 121/314/314/422.
TEST(M1Kinematics, VerticalFrameTravelOfCMatchesClosedForm) {
  FourBar fb;
  fb.psi = 0.0;
  const CycleReport r = analyse_cycle(fb, 0.15, 3600, 0.83, 18.85);
  const double closed = 2 * fb.a * fb.b / fb.d;
  EXPECT_NEAR(closed * 1000, 180.07, 0.005);
  EXPECT_NEAR(r.c_z_overlapped - r.c_z_extended, closed, 1e-7);
  const double d = fb.d, c = fb.c, r1 = fb.a + fb.b;
  EXPECT_NEAR(r.c_z_extended, -(r1 * r1 + d * d - c * c) / (2 * d), 1e-7);
}

// Positive crank speed moves E backwards (-x) all the time it is in its lowest 150 mm
// (tossing), with the reference mount angle.
TEST(M1Kinematics, TipMovesBackwardsInTheSoil) {
  FourBar fb;
  fb.psi = solve_mount_angle(fb, -25.0 * kPi / 180, 0.0);
  const CycleReport r = analyse_cycle(fb, 0.15, 7200, 0.83, 18.85);
  EXPECT_LT(r.e_vx_in_band_max, 0.0);
  EXPECT_NEAR((r.e_z_max - r.e_z_min) * 1000, 262.8, 0.05);
  // Standard pressure angle (90 deg - transmission angle) within SPEC's 35 deg allowance.
  EXPECT_LT(r.pressure_std_max * 180 / kPi, 35.0);
}

// SPEC's pressure-angle formula at theta = 0: l = d - a, alpha = |acos(l / (2c)) - 0|
// (b = c, and the A-D-B triangle is flat).
TEST(M1Kinematics, SpecPressureAngleAtThetaZero) {
  FourBar fb;
  EXPECT_NEAR(spec_pressure_angle(fb, 0.0), std::acos((fb.d - fb.a) / (2 * fb.c)), 1e-7);
}

TEST(M1Generator, DeterministicAndEqualToCommittedFiles) {
  const auto first = generate_all();
  const auto second = generate_all();
  EXPECT_EQ(first.size(), 7u);
  for (const auto& [rel, bytes] : first) {
    EXPECT_EQ(bytes, second.at(rel)) << rel;
    std::ifstream f(std::string(TILTH_SOURCE_DIR) + "/" + rel, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    EXPECT_TRUE(ss.str() == bytes) << rel << " differs from the generator: run tilth_meshgen";
  }
}

}  // namespace
}  // namespace tilth::meshgen
