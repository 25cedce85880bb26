// The M4 device's generated geometry: closed parts and SPEC M4's sizes measured on the
// meshes themselves (screw, clearance, disc, its height), not on the layout's numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "m4_side_throw.h"

namespace tilth::meshgen {
namespace {

// The largest distance of a mesh's vertices from the y axis (mm).
double max_radius_y(const TriMesh& m) {
  double r = 0.0;
  for (const Vec3& v : m.vertices) r = std::max(r, std::hypot(v.x(), v.z()));
  return r;
}

TEST(M4Machine, EveryPartIsAClosedMeshOfPositiveMass) {
  const M4Machine m = build_m4_machine();
  for (const LinkPart* p : {&m.frame, &m.screw, &m.wheel, &m.blade}) {
    std::string why;
    EXPECT_TRUE(shells_closed(p->mesh, &why)) << p->name << ": " << why;
    EXPECT_GT(p->mp.mass, 0.0) << p->name;
  }
}

TEST(M4Machine, ScrewTroughAndWheelHaveSpecSizes) {
  const M4Machine m = build_m4_machine();
  // SPEC M4: 310 mm flights; 16 mm to the trough (the U's inner surface, below the axis).
  EXPECT_NEAR(max_radius_y(m.screw.mesh), 155.0, 1e-9);
  double trough_inner = std::numeric_limits<double>::infinity();
  for (const Vec3& v : m.frame.mesh.vertices)
    if (v.z() < -1.0 && v.y() < m.outlet_y0 && std::abs(v.x()) < 171.5)
      trough_inner = std::min(trough_inner, std::hypot(v.x(), v.z()));
  EXPECT_NEAR(trough_inner - 155.0, 16.0, 1e-6);
  // SPEC M4: a 280 mm disc whose top is 250 mm above the ground with the axis 650 mm up.
  double disc_r = 0.0, top = -1e9;
  for (const Vec3& v : m.wheel.mesh.vertices) {
    disc_r = std::max(disc_r, std::hypot(v.x(), v.y()));
    if (std::hypot(v.x(), v.y()) > 100.0) top = std::max(top, v.z());
  }
  EXPECT_NEAR(disc_r, 140.0, 1e-9);
  EXPECT_NEAR(top, 0.0, 1e-9);
  EXPECT_NEAR(m.lay.axis_height + 1e3 * m.wheel_origin.z(), 250.0, 1e-9);
  // The blade reaches the disc's rim and the wheel's axis sits under the outlet.
  double blade_tip = 0.0;
  for (const Vec3& v : m.blade.mesh.vertices) blade_tip = std::max(blade_tip, v.x());
  EXPECT_NEAR(blade_tip, 140.0, 1e-9);
  EXPECT_GT(1e3 * m.wheel_origin.y(), m.outlet_y0);
  EXPECT_LT(1e3 * m.wheel_origin.y(), m.outlet_y1);
}

}  // namespace
}  // namespace tilth::meshgen
