// The rig models (docs/models/rigs.md): closed outward parts, mass properties against closed
// forms (boxes exact, cylinders exact for the polygon and within the stated faceting error
// of the circle), the committed URDFs parsed with urdfdom (names, masses, frames, limits),
// the committed STL extents that scene authors rely on, and determinism.
#include <gtest/gtest.h>

#include <urdf_parser/urdf_parser.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "test_rigs.h"
#include "urdf_pose.h"

namespace tilth::meshgen {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRho = 7861.0;
const std::string kRoot = std::string(TILTH_SOURCE_DIR) + "/";

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Every triangle's normal points away from its shell's vertex centroid (all shells here
// are convex prisms), or towards it for a cavity shell (sign -1).
void expect_outward(const TriMesh& m, const std::vector<int>& sign, const std::string& what) {
  for (int s = 0; s < m.shells; ++s) {
    Vec3 c = Vec3::Zero();
    int n = 0;
    for (size_t t = 0; t < m.triangles.size(); ++t)
      if (m.shell_of_triangle[t] == s)
        for (int k = 0; k < 3; ++k, ++n) c += m.vertices[m.triangles[t][k]];
    c /= n;
    int bad = 0;
    for (size_t t = 0; t < m.triangles.size(); ++t) {
      if (m.shell_of_triangle[t] != s) continue;
      const auto& tr = m.triangles[t];
      const Vec3 &a = m.vertices[tr[0]], &b = m.vertices[tr[1]], &d = m.vertices[tr[2]];
      const Vec3 nrm = (b - a).cross(d - a);
      const double side = nrm.dot((a + b + d) / 3.0 - c);
      if (!(side * sign[s] > 0)) ++bad;
    }
    EXPECT_EQ(bad, 0) << what << " shell " << s;
  }
}

struct Part {
  const char* file;
  const LinkPart* part;
  std::vector<int> signs;
};

std::vector<Part> parts(const Rigs& r) {
  return {{"tine_frame.stl", &r.tine_frame, {1}},
          {"tine.stl", &r.tine, {1}},
          {"tine_50mm.stl", &r.tine_50mm, {1}},
          {"press_frame.stl", &r.press_frame, {1, 1, 1}},
          {"press_arm.stl", &r.arm, {1, 1, 1}},
          {"press_roller.stl", &r.roller, {1, -1}},
          {"block.stl", &r.block, {1}},
          {"wheel_axle.stl", &r.axle, {1, 1}},
          {"wheel.stl", &r.wheel, {1}}};
}

// Closed, outward, moderate size, and the committed STL (float32) gives the same mass.
TEST(RigParts, ClosedOutwardAndCommittedStlMatches) {
  const Rigs r = build_rigs();
  for (const Part& p : parts(r)) {
    const TriMesh& m = p.part->mesh;
    std::string why;
    EXPECT_TRUE(shells_closed(m, &why)) << p.file << ": " << why;
    ASSERT_EQ(static_cast<size_t>(m.shells), p.signs.size()) << p.file;
    expect_outward(m, p.signs, p.file);
    EXPECT_LE(m.triangles.size(), 3000u) << p.file;
    EXPECT_GT(p.part->mp.mass, 1.0) << p.file;
    const TriMesh back = read_stl(slurp(kRoot + "meshes/rigs/" + p.file));
    EXPECT_TRUE(edges_balanced(back, &why)) << p.file << ": " << why;
    EXPECT_EQ(back.triangles.size(), m.triangles.size()) << p.file;
    EXPECT_NEAR(mass_properties(back, kRho, 0.001).mass / p.part->mp.mass, 1.0, 1e-6) << p.file;
  }
}

void expect_box(const MassProps& mp, double a, double b, double c, const Vec3& com,
                const std::string& what) {
  const double m = kRho * a * b * c;
  EXPECT_NEAR(mp.mass / m, 1.0, 1e-12) << what;
  EXPECT_NEAR((mp.com - com).norm(), 0.0, 1e-12) << what;
  const Vec3 diag(m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(mp.inertia(i, j), i == j ? diag[i] : 0.0, 1e-12 * m) << what << i << j;
}

// Boxes: m = rho a b c, Ixx = m (b^2 + c^2) / 12 etc. (a along x, b along y, c along z).
TEST(RigMassProps, BoxesMatchClosedForm) {
  const Rigs r = build_rigs();
  expect_box(r.tine.mp, 0.010, 0.100, 0.400, {0, 0, 0.200}, "tine");
  expect_box(r.tine_50mm.mp, 0.010, 0.050, 0.400, {0, 0, 0.200}, "tine_50mm");
  expect_box(r.tine_frame.mp, 0.060, 0.300, 0.060, {0, 0, 0.430}, "tine_frame");
  expect_box(r.block.mp, 0.200, 0.200, 0.100, {0, 0, 0.050}, "block");
  EXPECT_NEAR(r.tine.mp.mass, 3.14440, 1e-5);
  EXPECT_NEAR(r.block.mp.mass, 31.4440, 1e-4);
  // Axle: two 40 x 60 x 40 mm stubs centred at y = +/-90 mm (parallel axes for Ixx, Izz).
  const double m1 = kRho * 0.04 * 0.06 * 0.04, d = 0.090;
  const MassProps& ax = r.axle.mp;
  EXPECT_NEAR(ax.mass, 2 * m1, 1e-12);
  EXPECT_NEAR(ax.com.norm(), 0.0, 1e-14);
  EXPECT_NEAR(ax.inertia(0, 0), 2 * (m1 * (0.06 * 0.06 + 0.04 * 0.04) / 12 + m1 * d * d), 1e-13);
  EXPECT_NEAR(ax.inertia(1, 1), 2 * m1 * (0.04 * 0.04 + 0.04 * 0.04) / 12, 1e-13);
  EXPECT_NEAR(ax.inertia(2, 2), ax.inertia(0, 0), 1e-13);
  // Press frame: bar 60 x 500 x 60 mm at z = 70 mm plus two lugs 60 x 15 x 70 mm at z = 5 mm.
  const double vb = 0.06 * 0.5 * 0.06, vl = 0.06 * 0.015 * 0.07;
  EXPECT_NEAR(r.press_frame.mp.mass, kRho * (vb + 2 * vl), 1e-11);
  EXPECT_NEAR(r.press_frame.mp.com.z(), (vb * 0.070 + 2 * vl * 0.005) / (vb + 2 * vl), 1e-13);
}

// N-gon prism along y (circumradius r, length h), about its centre:
// A = (N/2) r^2 sin(2 pi/N), J = (N r^4/12) sin(2 pi/N) (2 + cos(2 pi/N)),
// Iyy = rho h J, Ixx = Izz = rho (h J/2 + A h^3/12).
struct Prism {
  double v, iyy, ixx;
};
Prism ngon_prism(int n, double r, double h) {
  const double x = 2 * kPi / n;
  const double a = 0.5 * n * r * r * std::sin(x);
  const double j = n * std::pow(r, 4) / 12 * std::sin(x) * (2 + std::cos(x));
  return {a * h, kRho * h * j, kRho * (h * j / 2 + a * h * h * h / 12)};
}
Prism circle_prism(double r, double h) {
  const double m = kRho * kPi * r * r * h;
  return {kPi * r * r * h, m * r * r / 2, m * (3 * r * r + h * h) / 12};
}

// Wheel (96-gon r 200 mm, 100 mm): exact for the polygon; against the true cylinder the
// faceting error is 1 - sin(x)/x = 0.0714 % for the volume and 0.143 % for Iyy (x = 2 pi/96).
TEST(RigMassProps, WheelIsTheCylinderWithinFaceting) {
  const Rigs r = build_rigs();
  const MassProps& mp = r.wheel.mp;
  const Prism p = ngon_prism(96, 0.2, 0.1), c = circle_prism(0.2, 0.1);
  EXPECT_NEAR(mp.volume / p.v, 1.0, 1e-12);
  EXPECT_NEAR(mp.inertia(1, 1) / p.iyy, 1.0, 1e-10);
  EXPECT_NEAR(mp.inertia(0, 0) / p.ixx, 1.0, 1e-10);
  EXPECT_NEAR(mp.inertia(2, 2) / p.ixx, 1.0, 1e-10);
  EXPECT_NEAR(mp.com.norm(), 0.0, 1e-14);
  EXPECT_NEAR(mp.volume / c.v - 1.0, -0.000714, 0.000002);
  EXPECT_NEAR(mp.inertia(1, 1) / c.iyy - 1.0, -0.001427, 0.000003);
  EXPECT_NEAR(mp.inertia(0, 0) / c.ixx, 1.0, 0.0015);
  EXPECT_NEAR(mp.mass, 98.714, 0.001);
}

// Roller: 96-gon tube r 150 mm x 400 mm minus the cavity r 130 mm x 360 mm (20 mm wall and
// end plates). Exact as the difference of the two polygon prisms; within 0.15 % of the
// ideal hollow cylinder.
TEST(RigMassProps, RollerIsAHollowCylinder) {
  const Rigs r = build_rigs();
  const MassProps& mp = r.roller.mp;
  const Prism o = ngon_prism(96, 0.15, 0.4), i = ngon_prism(96, 0.13, 0.36);
  const Prism co = circle_prism(0.15, 0.4), ci = circle_prism(0.13, 0.36);
  EXPECT_NEAR(mp.volume / (o.v - i.v), 1.0, 1e-12);
  EXPECT_NEAR(mp.inertia(1, 1) / (o.iyy - i.iyy), 1.0, 1e-10);
  EXPECT_NEAR(mp.inertia(0, 0) / (o.ixx - i.ixx), 1.0, 1e-10);
  EXPECT_NEAR(mp.inertia(2, 2) / (o.ixx - i.ixx), 1.0, 1e-10);
  EXPECT_NEAR(mp.com.norm(), 0.0, 1e-14);
  EXPECT_NEAR(mp.volume / (co.v - ci.v), 1.0, 0.0008);
  EXPECT_NEAR(mp.inertia(1, 1) / (co.iyy - ci.iyy), 1.0, 0.0015);
  EXPECT_NEAR(mp.inertia(0, 0) / (co.ixx - ci.ixx), 1.0, 0.0015);
  EXPECT_NEAR(mp.mass, 71.962, 0.001);
}

// Arm: two stadium plates P->R (500 mm, half-width 25 mm, 15 mm thick; area 2 r L plus a
// 64-gon of radius r) and the 64-gon pivot tube r 25 mm x 410 mm at P.
TEST(RigMassProps, ArmIsPlatesPlusTube) {
  const Rigs r = build_rigs();
  const double x = 2 * kPi / 64, rr = 0.025, l = 0.5;
  const double plate = (2 * rr * l + 32 * rr * rr * std::sin(x)) * 0.015;
  const double tube = 32 * rr * rr * std::sin(x) * 0.410;
  const MassProps& mp = r.arm.mp;
  EXPECT_NEAR(mp.volume / (2 * plate + tube), 1.0, 1e-12);
  // Plates are symmetric about the midpoint of P-R; the tube is centred at P.
  const double w = 2 * plate / (2 * plate + tube);
  EXPECT_NEAR(mp.com.x(), w * r.roller_x / 2, 1e-12);
  EXPECT_NEAR(mp.com.z(), w * r.roller_z / 2, 1e-12);
  EXPECT_NEAR(mp.com.y(), 0.0, 1e-14);
}

Iso3 child_pose(const urdf::ModelInterface& m, const std::string& joint, double q) {
  const auto j = m.getJoint(joint);
  EXPECT_TRUE(j) << joint;
  if (!j) return Iso3::Identity();
  const Vec3 axis(j->axis.x, j->axis.y, j->axis.z);
  Iso3 t = to_iso(j->parent_to_joint_origin_transform);
  if (j->type != urdf::Joint::FIXED) t = t * Eigen::AngleAxisd(q, axis);
  return t;
}

// Every link: inertial equal to its mesh's, both visual and collision on the rig mesh with
// scale 0.001 and a path relative to the URDF folder that exists.
void expect_links(const urdf::ModelInterface& m, const std::string& urdf,
                  const std::map<std::string, const LinkPart*>& expect) {
  std::vector<urdf::LinkSharedPtr> links;
  m.getLinks(links);
  EXPECT_EQ(links.size(), expect.size()) << urdf;
  for (const auto& l : links) {
    ASSERT_TRUE(expect.count(l->name)) << urdf << " " << l->name;
    const LinkPart& part = *expect.at(l->name);
    ASSERT_TRUE(l->inertial) << l->name;
    EXPECT_GT(l->inertial->mass, 0.0) << l->name;
    EXPECT_NEAR(l->inertial->mass / part.mp.mass, 1.0, 1e-11) << l->name;
    const Vec3 com(l->inertial->origin.position.x, l->inertial->origin.position.y,
                   l->inertial->origin.position.z);
    EXPECT_NEAR((com - part.mp.com).norm(), 0.0, 1e-11) << l->name;
    EXPECT_NEAR(l->inertial->ixx, part.mp.inertia(0, 0), 1e-11) << l->name;
    EXPECT_NEAR(l->inertial->iyy, part.mp.inertia(1, 1), 1e-11) << l->name;
    EXPECT_NEAR(l->inertial->ixz, part.mp.inertia(0, 2), 1e-11) << l->name;
    ASSERT_EQ(l->visual_array.size(), 1u) << l->name;
    ASSERT_EQ(l->collision_array.size(), 1u) << l->name;
    for (const urdf::GeometrySharedPtr& g :
         {l->visual_array[0]->geometry, l->collision_array[0]->geometry}) {
      ASSERT_TRUE(g && g->type == urdf::Geometry::MESH) << l->name;
      const auto* mesh = static_cast<const urdf::Mesh*>(g.get());
      EXPECT_EQ(mesh->filename.rfind("../../meshes/rigs/", 0), 0u) << mesh->filename;
      EXPECT_TRUE(std::filesystem::exists(kRoot + "models/rigs/" + mesh->filename))
          << mesh->filename;
      EXPECT_EQ(mesh->scale.x, 0.001);
      EXPECT_EQ(mesh->scale.y, 0.001);
      EXPECT_EQ(mesh->scale.z, 0.001);
    }
  }
}

urdf::ModelInterfaceSharedPtr load(const std::string& file) {
  auto m = urdf::parseURDFFile(kRoot + "models/rigs/" + file);
  EXPECT_TRUE(m) << file;
  return m;
}

TEST(RigUrdf, TinesBlockAndWheelParse) {
  const Rigs r = build_rigs();
  for (const auto& [file, tine] :
       {std::pair{"tine.urdf", &r.tine}, std::pair{"tine_50mm.urdf", &r.tine_50mm}}) {
    const auto m = load(file);
    ASSERT_TRUE(m);
    EXPECT_EQ(m->getRoot()->name, "frame");
    expect_links(*m, file, {{"frame", &r.tine_frame}, {"tine", tine}});
    const auto j = m->getJoint("tine_mount");
    ASSERT_TRUE(j);
    EXPECT_EQ(j->type, urdf::Joint::FIXED);
    EXPECT_EQ(j->child_link_name, "tine");
    EXPECT_NEAR((child_pose(*m, "tine_mount", 0).matrix() - Iso3::Identity().matrix()).norm(), 0,
                1e-15);
  }
  const auto b = load("block.urdf");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->getRoot()->name, "block");
  expect_links(*b, "block.urdf", {{"block", &r.block}});
  const auto w = load("wheel.urdf");
  ASSERT_TRUE(w);
  EXPECT_EQ(w->getRoot()->name, "axle");
  expect_links(*w, "wheel.urdf", {{"axle", &r.axle}, {"wheel", &r.wheel}});
  const auto wj = w->getJoint("wheel");
  ASSERT_TRUE(wj);
  EXPECT_EQ(wj->type, urdf::Joint::CONTINUOUS);
  EXPECT_EQ(Vec3(wj->axis.x, wj->axis.y, wj->axis.z), Vec3::UnitY());
  EXPECT_NEAR(child_pose(*w, "wheel", 0).translation().norm(), 0.0, 1e-15);
  // Rolling forward: with omega = +1 rad/s about the joint axis, the bottom point
  // (0, 0, -R) moves at omega x r = -R along x, so v = +omega R gives zero slip.
  const Vec3 slip = Vec3::UnitY().cross(Vec3(0, 0, -0.2));
  EXPECT_NEAR(slip.x(), -0.2, 1e-15);
}

// Press roller: names, limits, and the roller bottom through the URDF's own frames:
// z_bottom(q) = -L sin(30 deg - q) - r with L = 0.5 m, r = 0.15 m (q > 0 lifts).
TEST(RigUrdf, PressRollerFramesAndStops) {
  const Rigs r = build_rigs();
  const auto m = load("press_roller.urdf");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->getRoot()->name, "frame");
  expect_links(*m, "press_roller.urdf",
               {{"frame", &r.press_frame}, {"arm", &r.arm}, {"roller", &r.roller}});
  const auto pivot = m->getJoint("arm_pivot");
  const auto roll = m->getJoint("roller");
  ASSERT_TRUE(pivot && roll);
  EXPECT_EQ(pivot->type, urdf::Joint::REVOLUTE);
  EXPECT_EQ(pivot->parent_link_name, "frame");
  EXPECT_EQ(pivot->child_link_name, "arm");
  EXPECT_EQ(roll->type, urdf::Joint::CONTINUOUS);
  EXPECT_EQ(roll->parent_link_name, "arm");
  EXPECT_EQ(roll->child_link_name, "roller");
  EXPECT_EQ(Vec3(pivot->axis.x, pivot->axis.y, pivot->axis.z), Vec3::UnitY());
  EXPECT_EQ(Vec3(roll->axis.x, roll->axis.y, roll->axis.z), Vec3::UnitY());
  ASSERT_TRUE(pivot->limits);
  EXPECT_NEAR(pivot->limits->lower, -20.0 * kPi / 180, 1e-11);
  EXPECT_NEAR(pivot->limits->upper, 15.0 * kPi / 180, 1e-11);
  EXPECT_NEAR(child_pose(*m, "arm_pivot", 0).translation().norm(), 0.0, 1e-15);
  for (double q : {0.0, pivot->limits->lower, pivot->limits->upper}) {
    const Vec3 axis = child_pose(*m, "arm_pivot", q) * child_pose(*m, "roller", 0).translation();
    const double expect = -0.5 * std::sin(30.0 * kPi / 180 - q) - 0.15;
    EXPECT_NEAR(axis.z() - 0.15, expect, 1e-11) << q;
    EXPECT_NEAR(axis.norm(), 0.5, 1e-11);
    EXPECT_NEAR(axis.x(), -0.5 * std::cos(30.0 * kPi / 180 - q), 1e-11);  // trailing
  }
  EXPECT_NEAR(r.roller_z - 0.15, -0.400, 1e-12);
}

double min_coord(const TriMesh& m, int k) {
  double v = 1e300;
  for (const Vec3& p : m.vertices) v = std::min(v, p[k]);
  return v;
}
double max_coord(const TriMesh& m, int k) {
  double v = -1e300;
  for (const Vec3& p : m.vertices) v = std::max(v, p[k]);
  return v;
}

// The committed STL files (mm, as the simulator reads them) have the extents the docs give.
TEST(RigStl, ExtentsScenesRelyOn) {
  auto read = [](const char* f) { return read_stl(slurp(kRoot + "meshes/rigs/" + f)); };
  const TriMesh tine = read("tine.stl"), narrow = read("tine_50mm.stl"), block = read("block.stl");
  const TriMesh wheel = read("wheel.stl"), roller = read("press_roller.stl");
  EXPECT_EQ(min_coord(tine, 2), 0.0);
  EXPECT_EQ(max_coord(tine, 2), 400.0);
  EXPECT_EQ(max_coord(tine, 1) - min_coord(tine, 1), 100.0);
  EXPECT_EQ(max_coord(tine, 0) - min_coord(tine, 0), 10.0);
  EXPECT_EQ(max_coord(narrow, 1) - min_coord(narrow, 1), 50.0);
  EXPECT_EQ(min_coord(narrow, 2), 0.0);
  EXPECT_EQ(min_coord(block, 2), 0.0);
  EXPECT_EQ(max_coord(block, 2), 100.0);
  EXPECT_EQ(max_coord(block, 0) - min_coord(block, 0), 200.0);
  EXPECT_NEAR(min_coord(wheel, 2), -200.0, 1e-4);
  EXPECT_NEAR(max_coord(wheel, 1) - min_coord(wheel, 1), 100.0, 1e-4);
  EXPECT_NEAR(min_coord(roller, 2), -150.0, 1e-4);
  EXPECT_NEAR(max_coord(roller, 1) - min_coord(roller, 1), 400.0, 1e-4);
}

TEST(RigGenerator, TheTineRowHasThreeTines200MillimetresApart) {
  // The walled reference of the periodic strip (docs/physics.md, "Periodic beds").
  const auto m = urdf::parseURDFFile(kRoot + "models/rigs/tine_row_200mm.urdf");
  ASSERT_TRUE(m);
  for (int k = 1; k <= 3; ++k) {
    const auto j = m->getJoint("tine_" + std::to_string(k) + "_mount");
    ASSERT_TRUE(j) << k;
    EXPECT_EQ(j->type, urdf::Joint::FIXED);
    EXPECT_NEAR(j->parent_to_joint_origin_transform.position.y, 0.2 * (k - 2), 1e-12);
    EXPECT_EQ(j->parent_to_joint_origin_transform.position.z, 0.0);
    EXPECT_TRUE(m->getLink("tine_" + std::to_string(k)));
  }
}

TEST(RigGenerator, DeterministicAndEqualToCommittedFiles) {
  const auto first = generate_rigs();
  const auto second = generate_rigs();
  EXPECT_EQ(first.size(), 15u);
  for (const auto& [rel, bytes] : first) {
    EXPECT_EQ(bytes, second.at(rel)) << rel;
    EXPECT_TRUE(slurp(kRoot + rel) == bytes) << rel << " differs from the generator";
  }
}

}  // namespace
}  // namespace tilth::meshgen
