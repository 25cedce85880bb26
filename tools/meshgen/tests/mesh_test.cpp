// Mass properties of generated solids against closed forms; closed, outward meshes;
// binary STL round trip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "m1_model.h"
#include "mesh.h"

namespace tilth::meshgen {
namespace {

constexpr double kPi = std::numbers::pi;

// Box 0.2 x 0.1 x 0.05 m (x, y, z) centred at (0.3, -0.1, 0.2): m = rho V,
// Ixx = m (b^2 + c^2) / 12 etc. about the centre, products zero.
TEST(MeshMassProps, AxisAlignedBoxMatchesClosedForm) {
  TriMesh m;
  add_prism_y(m, oriented_rect({0.3, 0.2}, {1, 0}, 0.1, 0.025), -0.15, -0.05);
  const MassProps mp = mass_properties(m, 7861.0, 1.0);
  const double a = 0.2, b = 0.1, c = 0.05, mass = 7861.0 * a * b * c;
  EXPECT_NEAR(mp.volume, a * b * c, 1e-15);
  EXPECT_NEAR(mp.mass, mass, 1e-11);
  EXPECT_NEAR(mp.com.x(), 0.3, 1e-14);
  EXPECT_NEAR(mp.com.y(), -0.1, 1e-14);
  EXPECT_NEAR(mp.com.z(), 0.2, 1e-14);
  EXPECT_NEAR(mp.inertia(0, 0), mass * (b * b + c * c) / 12, 1e-12);
  EXPECT_NEAR(mp.inertia(1, 1), mass * (a * a + c * c) / 12, 1e-12);
  EXPECT_NEAR(mp.inertia(2, 2), mass * (a * a + b * b) / 12, 1e-12);
  EXPECT_NEAR(mp.inertia(0, 1), 0.0, 1e-12);
  EXPECT_NEAR(mp.inertia(0, 2), 0.0, 1e-12);
  EXPECT_NEAR(mp.inertia(1, 2), 0.0, 1e-12);
  std::string why;
  EXPECT_TRUE(shells_closed(m, &why)) << why;
}

// The same box turned by 30 deg in the x-z plane: I = R diag(Ixx, Iyy, Izz) R^T, which
// checks the products of inertia and their sign convention (ixz = -int x z dm).
TEST(MeshMassProps, RotatedBoxHasTheRotatedTensor) {
  const double ang = 30.0 * kPi / 180.0;
  TriMesh m;
  add_prism_y(m, oriented_rect({0, 0}, {std::cos(ang), std::sin(ang)}, 0.1, 0.025), -0.05, 0.05);
  const MassProps mp = mass_properties(m, 1000.0, 1.0);
  const double a = 0.2, b = 0.1, c = 0.05, mass = 1000.0 * a * b * c;
  const Mat3 body =
      Vec3(mass * (b * b + c * c) / 12, mass * (a * a + c * c) / 12, mass * (a * a + b * b) / 12)
          .asDiagonal();
  // In-plane angle ang about -y is a rotation by -ang about +y.
  const Mat3 r = Eigen::AngleAxisd(-ang, Vec3::UnitY()).toRotationMatrix();
  const Mat3 expect = r * body * r.transpose();
  EXPECT_GT(std::abs(expect(0, 2)), 1e-4);  // a real off-diagonal term to compare
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(mp.inertia(i, j), expect(i, j), 1e-13) << i << j;
}

// Cylinder r = 40 mm, h = 30 mm along y as a 64-gon prism. Exact for the 64-gon:
// area A = (N/2) r^2 sin(2 pi/N), polar moment J = (N r^4/12) sin(2 pi/N)(2 + cos(2 pi/N)),
// Iyy = rho h J, Ixx = Izz = rho (h J/2 + A h^3/12). Against the true cylinder the
// faceting error is 1 - sin(x)/x = 0.161 % for the volume (x = 2 pi/64) and 0.321 % for Iyy.
TEST(MeshMassProps, CylinderMatchesPolygonExactlyAndCircleWithinFaceting) {
  const int n = 64;
  const double r = 40.0, h = 30.0, rho = 7861.0, s = 0.001;
  TriMesh m;
  add_prism_y(m, regular_polygon({10.0, -20.0}, r, n), 5.0, 5.0 + h);
  const MassProps mp = mass_properties(m, rho, s);
  const double x = 2 * kPi / n, rm = r * s, hm = h * s;
  const double area = 0.5 * n * rm * rm * std::sin(x);
  const double polar = n * std::pow(rm, 4) / 12 * std::sin(x) * (2 + std::cos(x));
  EXPECT_NEAR(mp.volume / (area * hm), 1.0, 1e-12);
  EXPECT_NEAR(mp.inertia(1, 1) / (rho * hm * polar), 1.0, 1e-10);
  EXPECT_NEAR(mp.inertia(0, 0) / (rho * (hm * polar / 2 + area * hm * hm * hm / 12)), 1.0, 1e-10);
  EXPECT_NEAR(mp.com.x(), 0.010, 1e-14);
  EXPECT_NEAR(mp.com.y(), 0.020, 1e-14);
  EXPECT_NEAR(mp.com.z(), -0.020, 1e-14);
  const double vcyl = kPi * rm * rm * hm, mcyl = rho * vcyl;
  EXPECT_NEAR(mp.volume / vcyl - 1.0, -0.00161, 0.00002);
  EXPECT_NEAR(mp.inertia(1, 1) / (mcyl * rm * rm / 2) - 1.0, -0.00321, 0.00002);
  EXPECT_NEAR(mp.inertia(0, 0) / (mcyl * (3 * rm * rm + hm * hm) / 12), 1.0, 0.004);
  std::string why;
  EXPECT_TRUE(shells_closed(m, &why)) << why;
}

// SPEC M4's conveyor flight: 155 mm outer radius on a 45 mm shaft radius, 310 mm pitch,
// 6 mm thick, two turns, 72 chords per turn. Pappus for a screw motion (the axial advance
// lies in the section's plane and sweeps no volume): V = 2 pi r_c A per turn, A the section,
// i.e. pi (R^2 - r^2) t per turn, and the mass lies at the radii of an annulus, so
// Iyy = m (R^2 + r^2) / 2; for whole turns the centre of mass is on the axis. The chords
// take 1 - sin(x)/x = 0.127 % of the volume (x = 2 pi / 72), as for a polygon (measured:
// the same to 1e-12, with the faces' diagonals parallel; opposite ones gave +13 %).
TEST(MeshMassProps, HelicalFlightMatchesPappusAndTheAnnulus) {
  const double R = 155.0, r = 45.0, t = 6.0, pitch = 310.0, turns = 2.0, rho = 7861.0, s = 0.001;
  for (const double phase : {0.0, kPi}) {
    TriMesh m;
    add_helical_flight(m, r, R, t, pitch, turns, phase, -100.0, 72);
    std::string why;
    EXPECT_TRUE(shells_closed(m, &why)) << why;
    const MassProps mp = mass_properties(m, rho, s);
    const double Rm = R * s, rm = r * s;
    const double exact = kPi * (Rm * Rm - rm * rm) * t * s * turns;
    const double x = 2 * kPi / 72;
    std::printf("flight (phase %.3f): volume %.6g m^3, Pappus %.6g (%.4f %%; chords %.4f %%)\n",
                phase, mp.volume, exact, 100 * (mp.volume / exact - 1),
                -100 * (1 - std::sin(x) / x));
    EXPECT_NEAR(mp.volume / exact - 1.0, -(1 - std::sin(x) / x), 2e-4);
    EXPECT_NEAR(mp.inertia(1, 1) / (mp.mass * (Rm * Rm + rm * rm) / 2) - 1.0, 0.0, 2e-3);
    EXPECT_NEAR(mp.com.x(), 0.0, 1e-3 * Rm);
    EXPECT_NEAR(mp.com.z(), 0.0, 1e-3 * Rm);
    // Axially in the middle, but for the chords: both faces' triangles lean with the pitch
    // (measured 0.39 mm off the middle of 620 mm).
    EXPECT_NEAR(mp.com.y(), (-100.0 + 0.5 * pitch * turns) * s, 0.5e-3);
    double y_lo = 1e9, y_hi = -1e9;
    for (const Vec3& p : m.vertices) {
      y_lo = std::min(y_lo, p.y());
      y_hi = std::max(y_hi, p.y());
    }
    EXPECT_NEAR(y_lo, -100.0 - t / 2, 1e-9);
    EXPECT_NEAR(y_hi, -100.0 + pitch * turns + t / 2, 1e-9);
  }
}

// A mesh with one face reversed is not closed-and-oriented, and its "volume" is wrong.
TEST(MeshChecks, ReversedFaceIsDetected) {
  TriMesh m;
  add_prism_y(m, oriented_rect({0, 0}, {1, 0}, 1, 1), 0, 1);
  std::swap(m.triangles[0][1], m.triangles[0][2]);
  EXPECT_FALSE(shells_closed(m, nullptr));
  EXPECT_FALSE(edges_balanced(m, nullptr));
}

// Every generated part: closed oriented shells, and the STL read back (float32) gives
// the same volume and mass within float rounding; sizes stay under 200 kB.
TEST(MeshChecks, GeneratedPartsAreClosedAndRoundTrip) {
  for (double psi : {0.0, -0.3}) {
    const M1Unit u = build_unit(psi);
    for (const LinkPart* l : {&u.frame, &u.crank, &u.coupler, &u.rocker}) {
      std::string why;
      EXPECT_TRUE(shells_closed(l->mesh, &why)) << l->name << ": " << why;
      const std::string bytes = stl_bytes(l->mesh, "test");
      EXPECT_EQ(bytes.size(), 84 + 50 * l->mesh.triangles.size());
      EXPECT_LT(bytes.size(), 200u * 1024u) << l->name;
      const TriMesh back = read_stl(bytes);
      EXPECT_TRUE(edges_balanced(back, &why)) << l->name << ": " << why;
      const MassProps mb = mass_properties(back, kSteelDensity, 0.001);
      EXPECT_NEAR(mb.mass / l->mp.mass, 1.0, 1e-6) << l->name;
      EXPECT_GT(l->mp.mass, 0.5) << l->name;
    }
  }
}

// Coupler: shank (stadium 417 mm x 44 mm x 20 mm with a half-disc at B) plus the head
// plate 180 x 160 x 8 mm; the mesh mass equals the sum of the (faceted) shapes.
TEST(MeshChecks, CouplerMassIsShankPlusHead) {
  const M1Unit u = build_unit(0.0);
  const int half = 32;
  // Half 64-gon of radius r: (half/2) r^2 sin(pi/half)... as (N/4) r^2 sin(2 pi/N), N = 64.
  const double r = 22.0, x = 2 * kPi / (2 * half);
  const double half_disc = 0.25 * (2 * half) * r * r * std::sin(x);
  const double shank = (417.0 * 44.0 + half_disc) * 20.0;  // mm^3
  const double head = 180.0 * 160.0 * 8.0;                 // mm^3
  EXPECT_NEAR(u.coupler.mp.volume * 1e9, shank + head, 1e-3);
}

}  // namespace
}  // namespace tilth::meshgen
