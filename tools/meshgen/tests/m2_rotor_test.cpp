// The M2 device's generated geometry: SPEC M2's blade formulas (the general spiral rule
// against its two published spirals), the band layout, and the sizes measured on the
// meshes themselves (tip radii, the end sliding angle, the shovel's arc and its clearance).
#include <gtest/gtest.h>

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "m2_rotor.h"

namespace tilth::meshgen {
namespace {

constexpr double kDeg = kPi / 180.0;

TEST(M2Spiral, TheGeneralRuleGivesSpecsDeepBladeSpiralFromTheTillageDepth) {
  // SPEC M2: R 245 mm, S 25.4 mm, b 150 mm (the tillage depth), tau_n 55 deg ->
  // rho = 221.8 + 171.6 theta. SPEC prints one decimal: agreement to its rounding.
  EXPECT_NEAR(spiral_start_radius(245.0, 25.4, 150.0), 221.8, 0.05);
  EXPECT_NEAR(spiral_coefficient(245.0, 55.0), 171.6, 0.05);
}

TEST(M2Spiral, TheGeneralRuleGivesSpecsShallowBladeSpiralAtTheDepthItImplies) {
  // SPEC M2: R 210, S 50.8, rho = 166.4 + 147.1 theta; SPEC names no depth for it. The rule
  // gives 166.4 (to SPEC's rounding) only for b between 114.0 and 114.6 mm.
  EXPECT_NEAR(spiral_start_radius(210.0, 50.8, 114.3), 166.4, 0.05);
  EXPECT_GT(std::abs(spiral_start_radius(210.0, 50.8, 110.0) - 166.4), 0.5);
  EXPECT_GT(std::abs(spiral_start_radius(210.0, 50.8, 120.0) - 166.4), 0.5);
  // 210 / tan 55 deg = 147.04: SPEC's 147.1 is 0.04 % away (its tan 55 deg rounded).
  EXPECT_NEAR(spiral_coefficient(210.0, 55.0), 147.1, 0.1);
  // The same soil surface below the axis as the deep blade's: R - b = 95 mm.
  EXPECT_NEAR(210.0 - 114.3, 245.0 - 150.0, 1.0);
}

TEST(M2Spiral, TheRuleRefusesADepthBeyondTheTipCircle) {
  EXPECT_THROW(spiral_start_radius(245.0, 25.4, 0.0), std::invalid_argument);
  EXPECT_THROW(spiral_start_radius(245.0, 25.4, 500.0), std::invalid_argument);
}

TEST(M2Spiral, TheSineExponentialEdgeWithKMinusOneIsAStraightLine) {
  // r sin(tau_a - theta) = r_a sin(tau_a): a line at r_a sin(tau_a) from the pole.
  const double d = 120.0 * std::sin(40.0 * kDeg);
  for (double th : {0.0, 0.1, 0.2, 0.3}) {
    const double r = sine_exponential_radius(120.0, 40.0, -1.0, th);
    EXPECT_NEAR(r * std::sin(40.0 * kDeg - th), d, 1e-9) << th;
  }
  EXPECT_NEAR(sine_exponential_radius(120.0, 40.0, -1.0, 0.0), 120.0, 1e-12);
  // Another k is curved: its distance to the pole's line changes.
  const double r1 = sine_exponential_radius(120.0, 40.0, 2.0, 0.3);
  EXPECT_GT(std::abs(r1 * std::sin(40.0 * kDeg - 0.3) - d), 1.0);
}

// The mesh's vertices in a slab of y (mm).
template <class F>
void each_vertex_in(const TriMesh& m, double y0, double y1, F f) {
  for (const Vec3& v : m.vertices)
    if (v.y() >= y0 && v.y() <= y1) f(v);
}

TEST(M2Rotor, EachBladeReachesItsSpecTipRadiusOnTheMesh) {
  const M2Machine m = build_m2_machine(M2Extent::strip);
  // The strip's planes: deep blades at 78.5 and 171.5 mm, shallow 178.5 / 321.5, straight 250.
  const std::map<std::string, double> tip{{"deep", 245.0}, {"shallow", 210.0}, {"straight", 310.0}};
  for (const BladePlace& b : m.blades) {
    double r = 0.0;
    each_vertex_in(m.rotor.mesh, b.y - 3.0, b.y + 3.0,
                   [&](const Vec3& v) { r = std::max(r, std::hypot(v.x(), v.z())); });
    EXPECT_NEAR(r, tip.at(b.kind), 1e-6) << b.kind << " at y " << b.y;
  }
}

TEST(M2Rotor, TheMeshsSideEdgesLieOnSpecsSpiralsAndMeetTheTipAt55Degrees) {
  // SPEC M2's spirals as printed (straight blade: 130 mm to 310 mm with 55 deg at its end).
  struct Spiral {
    double rho_a, c;
  };
  const std::map<std::string, Spiral> spec{{"deep", {221.8, 171.6}},
                                           {"shallow", {166.4, 147.1}},
                                           {"straight", {130.0, 310.0 / std::tan(55.0 * kDeg)}}};
  const M2Machine m = build_m2_machine(M2Extent::strip);
  for (const BladePlace& b : m.blades) {
    const BladeShape& shape = std::string(b.kind) == "deep"      ? deep_blade()
                              : std::string(b.kind) == "shallow" ? shallow_blade()
                                                                 : straight_blade();
    const Spiral sp = spec.at(b.kind);
    const double lag_end = (shape.rho_b - shape.rho_a) / shape.c;
    int on_spiral = 0;
    // The edge's corners: the vertices half the ground edge off the plate's mid-plane.
    each_vertex_in(m.rotor.mesh, b.y - 0.5 * shape.edge - 1e-9, b.y + 0.5 * shape.edge + 1e-9,
                   [&](const Vec3& v) {
                     const double r = std::hypot(v.x(), v.z());
                     double lag = b.phase_deg * kDeg - std::atan2(v.x(), -v.z());
                     lag = std::remainder(lag, 2 * kPi);
                     if (r <= shape.rho_a + 1e-9 || lag < -1e-9 || lag > lag_end + 1e-9) return;
                     // SPEC prints one decimal: 0.1 mm covers its rounding over the edge.
                     EXPECT_NEAR(r, sp.rho_a + sp.c * lag, 0.1) << b.kind << " r " << r;
                     ++on_spiral;
                   });
    EXPECT_GE(on_spiral, 2 * 3) << b.kind << " at " << b.y;  // both faces, 3 stations at least
  }
  // Where the spiral ends: tan(tau) = rho / c, SPEC's end sliding angle.
  for (const BladeShape& b : {deep_blade(), shallow_blade(), straight_blade()})
    EXPECT_NEAR(std::atan(b.rho_b / b.c) / kDeg, 55.0, 1e-9);
  // Inside rho_a the edge runs radially out from the tube.
  EXPECT_EQ(blade_edge_lag(deep_blade(), 150.0), 0.0);
  EXPECT_GT(blade_edge_lag(deep_blade(), 230.0), 0.0);
}

TEST(M2Rotor, WholeWidthHasSpecsBandsBladesAndMirroredHalves) {
  const M2Machine m = build_m2_machine(M2Extent::whole);
  // 8 seedbed bands (100 mm) and 9 stubble bands (150 mm): 2150 mm of rotor.
  EXPECT_NEAR(m.y_hi - m.y_lo, 8 * 100.0 + 9 * 150.0, 1e-9);
  std::map<std::string, int> count;
  for (const BladePlace& b : m.blades) ++count[b.kind];
  EXPECT_EQ(count["deep"], 32);      // 4 per seedbed band
  EXPECT_EQ(count["shallow"], 18);   // 2 per stubble band
  EXPECT_EQ(count["straight"], 18);  // 2 per stubble band
  EXPECT_EQ(m.shovel_y.size(), 8u);
  // Every blade off the centre band has its mirror image (y, bend -> -y, -bend) turned 5 deg.
  for (const BladePlace& b : m.blades) {
    if (std::abs(b.y) < 75.0 || b.y < 0.0) continue;
    const auto mirror = std::find_if(m.blades.begin(), m.blades.end(), [&](const BladePlace& o) {
      return std::string(o.kind) == b.kind && std::abs(o.y + b.y) < 1e-9 && o.bend == -b.bend &&
             std::abs(o.phase_deg - b.phase_deg - 5.0) < 1e-9;
    });
    EXPECT_NE(mirror, m.blades.end()) << b.kind << " at " << b.y;
  }
  // A seedbed band: two zones of two deep blades, 180 deg apart within a zone, the zones
  // 90 deg apart, left-hand blades (bending +y) in one and right-hand in the other.
  std::vector<BladePlace> band;
  for (const BladePlace& b : m.blades)
    if (b.y > 75.0 && b.y < 175.0) band.push_back(b);
  ASSERT_EQ(band.size(), 4u);
  std::sort(band.begin(), band.end(),
            [](const BladePlace& a, const BladePlace& b) { return a.phase_deg < b.phase_deg; });
  EXPECT_EQ(band[0].bend, band[2].bend);
  EXPECT_EQ(band[1].bend, band[3].bend);
  EXPECT_EQ(band[0].bend, -band[1].bend);
  EXPECT_NEAR(band[2].phase_deg - band[0].phase_deg, 180.0, 1e-9);
  EXPECT_NEAR(band[1].phase_deg - band[0].phase_deg, 90.0, 1e-9);
}

TEST(M2Rotor, TheStripIsTheWholeRotorsPieceAndTilesWithItsPeriod) {
  const M2Machine whole = build_m2_machine(M2Extent::whole);
  const M2Machine strip = build_m2_machine(M2Extent::strip);
  EXPECT_NEAR(strip.y_hi - strip.y_lo, 250.0, 1e-9);
  std::vector<BladePlace> inside;
  for (const BladePlace& b : whole.blades)
    if (b.y > strip.y_lo && b.y < strip.y_hi) inside.push_back(b);
  ASSERT_EQ(inside.size(), strip.blades.size());
  // The next 250 mm of the left half repeats the strip (the period a periodic bed assumes).
  for (const BladePlace& b : strip.blades) {
    const bool repeats =
        std::any_of(whole.blades.begin(), whole.blades.end(), [&](const BladePlace& o) {
          return std::string(o.kind) == b.kind && std::abs(o.y - b.y - 250.0) < 1e-9 &&
                 o.bend == b.bend && std::abs(o.phase_deg - b.phase_deg) < 1e-9;
        });
    EXPECT_TRUE(repeats) << b.kind << " at " << b.y;
  }
}

TEST(M2Rotor, TheStripsPartsRunPastItsSeamsWithTheirNeighboursBlades) {
  // A periodic bed meets a part through each particle's image nearest the part's middle
  // (dem/periodic.h): the strip's parts must be centred on the strip and hold every blade
  // of the periodic rotor within a particle's reach (25 mm: M2's 6 mm straw spheres and
  // their skin, doubled) of the seams, whole.
  const M2Machine strip = build_m2_machine(M2Extent::strip);
  const double period = strip.y_hi - strip.y_lo, mid = 0.5 * (strip.y_lo + strip.y_hi);
  for (const LinkPart* p : {&strip.rotor, &strip.frame}) {
    double lo = 1e9, hi = -1e9;
    for (const Vec3& v : p->mesh.vertices) {
      lo = std::min(lo, v.y());
      hi = std::max(hi, v.y());
    }
    EXPECT_NEAR(0.5 * (lo + hi), mid, 1e-9) << p->name;
    EXPECT_GE(hi - lo, period + 2 * 25.0) << p->name;
  }
  std::vector<BladePlace> have = strip.blades;
  have.insert(have.end(), strip.copies.begin(), strip.copies.end());
  int needed = 0;
  for (const BladePlace& b : strip.blades)
    for (double shift : {-period, period}) {
      const double y = b.y + shift;
      const double w = std::string(b.kind) == "straight" ? 3.5
                       : std::string(b.kind) == "deep"   ? 45.0
                                                         : 65.0;
      const double y0 = std::min(y - 3.5, y + b.bend * w), y1 = std::max(y + 3.5, y + b.bend * w);
      if (y1 < strip.y_lo - 25.0 || y0 > strip.y_hi + 25.0) continue;
      ++needed;
      const bool found = std::any_of(have.begin(), have.end(), [&](const BladePlace& o) {
        return std::string(o.kind) == b.kind && std::abs(o.y - y) < 1e-9 && o.bend == b.bend &&
               std::abs(o.phase_deg - b.phase_deg) < 1e-9;
      });
      EXPECT_TRUE(found) << b.kind << " copy at " << y;
    }
  EXPECT_EQ(needed, 3);  // the two deep left-hand blades past 325 mm, a shallow one below 75
  // The link's mass is the strip's own, not its margins'.
  const M2Machine whole = build_m2_machine(M2Extent::whole);
  EXPECT_LT(strip.rotor.mp.mass, 0.13 * whole.rotor.mp.mass);
  EXPECT_GT(strip.rotor.mp.mass, 0.10 * whole.rotor.mp.mass);
}

TEST(M2Shovel, ItsFrontArcIsConcentricAndTenMillimetresClearOfTheDeepBlades) {
  const M2Machine m = build_m2_machine(M2Extent::strip);
  ASSERT_EQ(m.shovel_y.size(), 1u);
  const double y = m.shovel_y[0];
  // The ridge (the rhombus' front corner, at the shovel's mid-plane) above the edge.
  double r_min = 1e9;
  int on_arc = 0;
  each_vertex_in(m.frame.mesh, y - 1e-9, y + 1e-9, [&](const Vec3& v) {
    const double r = std::hypot(v.x(), v.z());
    r_min = std::min(r_min, r);
    if (std::abs(r - 255.0) < 1e-6) ++on_arc;
  });
  EXPECT_NEAR(r_min, 255.0, 1e-6);
  EXPECT_GE(on_arc, 10);
  // The deep blades' tips pass 10 mm inside it (SPEC: the blades scrape the face clean).
  double deep_tip = 0.0;
  each_vertex_in(m.rotor.mesh, y - 50.0, y + 50.0,
                 [&](const Vec3& v) { deep_tip = std::max(deep_tip, std::hypot(v.x(), v.z())); });
  EXPECT_NEAR(r_min - deep_tip, 10.0, 1e-6);
}

TEST(M2Machine, EveryPartIsAClosedMeshOfPositiveMassAndTheUrdfHasTheUpCutRotor) {
  for (M2Extent e : {M2Extent::whole, M2Extent::strip}) {
    const M2Machine m = build_m2_machine(e);
    for (const LinkPart* p : {&m.frame, &m.rotor}) {
      std::string why;
      EXPECT_TRUE(shells_closed(p->mesh, &why)) << p->name << ": " << why;
      EXPECT_GT(p->mp.mass, 0.0) << p->name;
    }
    // The rotor balances on its axis within its blades' asymmetry (a few grams at 0.2 m).
    EXPECT_LT(std::hypot(m.rotor.mp.com.x(), m.rotor.mp.com.z()), 2e-3);
  }
  for (const char* stem : {"m2_rotor", "m2_strip"}) {
    const auto u =
        urdf::parseURDFFile(std::string(TILTH_SOURCE_DIR) + "/models/m2_rotor/" + stem + ".urdf");
    ASSERT_TRUE(u) << stem;
    const auto j = u->getJoint("rotor");
    ASSERT_TRUE(j) << stem;
    EXPECT_EQ(j->type, urdf::Joint::CONTINUOUS);
    EXPECT_EQ(j->axis.y, -1.0);
    EXPECT_EQ(u->getRoot()->name, "frame");
  }
}

}  // namespace
}  // namespace tilth::meshgen
