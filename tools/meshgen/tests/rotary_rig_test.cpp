// The rotary cutting rig (docs/models/rigs.md): closed parts, the blade's side edge where
// the sizes put it (rotary radius, slip angle and start angle at r_ref, the ground edge's
// thickness) measured on the mesh, and the committed URDF's joints and limits.
#include <gtest/gtest.h>

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "bending_rig.h"
#include "rotary_rig.h"

namespace tilth::meshgen {
namespace {

constexpr double kDeg = kPi / 180.0;

TEST(RotaryRig, PartsAreClosed) {
  const RotaryRig r = build_rotary_rig();
  for (const LinkPart* p : {&r.base, &r.blade, &r.carriage}) {
    std::string why;
    EXPECT_TRUE(shells_closed(p->mesh, &why)) << p->name << ": " << why;
    EXPECT_GT(p->mp.mass, 0.0) << p->name;
  }
}

TEST(RotaryRig, SideEdgeIsWhereTheSizesPutIt) {
  const RotaryRigSizes s;
  const RotaryRig r = build_rotary_rig(s);
  double r_max = 0.0;
  for (const Vec3& v : r.blade.mesh.vertices) r_max = std::max(r_max, std::hypot(v.x(), v.z()));
  EXPECT_NEAR(r_max, s.r_out, 1e-9) << "the rotary radius";
  // The edge's vertices (the thinnest corners, |y| = edge / 2, in the plate's first shell):
  // their angle against the formula, and the slip angle from neighbouring ones.
  std::vector<Vec3> edge;
  for (const Vec3& v : r.blade.mesh.vertices)
    if (std::abs(std::abs(v.y()) - 0.5 * s.edge) < 1e-12 && v.y() > 0) edge.push_back(v);
  ASSERT_EQ(static_cast<int>(edge.size()), s.stations);
  std::sort(edge.begin(), edge.end(), [](const Vec3& a, const Vec3& b) {
    return std::hypot(a.x(), a.z()) < std::hypot(b.x(), b.z());
  });
  auto angle = [](const Vec3& v) { return std::atan2(-v.x(), -v.z()); };  // ahead of the bottom
  for (const Vec3& v : edge)
    EXPECT_NEAR(angle(v), rotary_edge_angle(s, std::hypot(v.x(), v.z())), 1e-12);
  // The station at r_ref (every 2.5 mm from r_in: the 35th).
  const auto mid = static_cast<std::size_t>(
      std::lround((s.r_ref - s.r_in) / (s.r_out - s.r_in) * (s.stations - 1)));
  EXPECT_NEAR(std::hypot(edge[mid].x(), edge[mid].z()), s.r_ref, 1e-9);
  EXPECT_NEAR(angle(edge[mid]), -s.start_deg * kDeg, 1e-12) << "start angle at r_ref";
  const Vec3 d = edge[mid + 1] - edge[mid - 1];
  const Vec3 radial = Vec3(edge[mid].x(), 0, edge[mid].z()).normalized();
  const double slip = std::acos(std::abs(d.normalized().dot(radial)));
  EXPECT_NEAR(slip / kDeg, s.slip_deg, 0.05) << "slip angle at r_ref (chord of 5 mm)";
  // The plate: full thickness behind the bevel.
  double y_max = 0.0;
  for (const Vec3& v : r.blade.mesh.vertices)
    if (std::hypot(v.x(), v.z()) > s.flange_r + 1.0) y_max = std::max(y_max, v.y());
  EXPECT_NEAR(y_max, 0.5 * s.thick, 1e-12);
}

// The bending test's nose replaced by the 245 blade's side edge: its edge the lowest line
// (z = 0 of the nose frame, 0.5 mm across), ground at 36 deg included, closed.
TEST(RotaryRig, BladeEdgeNoseIsTheSideEdgesSection) {
  const BendingRigSizes s;
  const RotaryRigSizes b;
  const TriMesh m = blade_edge_nose(s, b);
  std::string why;
  EXPECT_TRUE(shells_closed(m, &why)) << why;
  double z_min = 1e9, x_lo = 1e9, x_hi = -1e9;
  for (const Vec3& v : m.vertices) z_min = std::min(z_min, v.z());
  for (const Vec3& v : m.vertices)
    if (v.z() == z_min) {
      x_lo = std::min(x_lo, v.x());
      x_hi = std::max(x_hi, v.x());
    }
  EXPECT_EQ(z_min, 0.0);
  EXPECT_DOUBLE_EQ(x_hi - x_lo, b.edge);
  // The bevel's face from the edge's corner to the plate's, measured on the vertices.
  double x_plate = 0.0;
  for (const Vec3& v : m.vertices)
    if (std::abs(v.z() - b.bevel) < 1e-12) x_plate = std::max(x_plate, v.x());
  EXPECT_DOUBLE_EQ(2.0 * x_plate, b.thick);
  const double included = 2.0 * std::atan((x_plate - x_hi) / b.bevel) / kDeg;
  EXPECT_NEAR(included, 36.0, 0.1) << "18 deg a side";
}

TEST(RotaryRig, UrdfHasTheShaftAndTheFeed) {
  std::ifstream f(std::string(TILTH_SOURCE_DIR) + "/models/rigs/rotary_cutting.urdf");
  std::stringstream ss;
  ss << f.rdbuf();
  auto model = urdf::parseURDF(ss.str());
  ASSERT_TRUE(model);
  auto shaft = model->getJoint("shaft");
  ASSERT_TRUE(shaft);
  EXPECT_EQ(shaft->type, urdf::Joint::CONTINUOUS);
  EXPECT_EQ(shaft->axis.y, 1.0);
  auto feed = model->getJoint("feed");
  ASSERT_TRUE(feed);
  EXPECT_EQ(feed->type, urdf::Joint::PRISMATIC);
  EXPECT_EQ(feed->axis.z, 1.0);
  EXPECT_DOUBLE_EQ(feed->limits->upper, RotaryRigSizes{}.feed_travel * 1e-3);
  EXPECT_DOUBLE_EQ(feed->parent_to_joint_origin_transform.position.z,
                   RotaryRigSizes{}.carriage_z * 1e-3);
}

}  // namespace
}  // namespace tilth::meshgen
