// metrics.throwing's landed stalk (couple/landing.h): a clump at rest on the floor is
// recorded where it lies and leaves the bed with its mass kept; one in the air or sliding is
// not; the metric counts the record and what lies at rest at the end.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "couple/bed_source.h"
#include "couple/simulation.h"
#include "couple/throwing_metric.h"
#include "dem/clumps/clump_motion.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

std::string landing_scene(bool remove) {
  return fmt::format(R"(tilth: 1
time: {{end: 1 s}}
bed:
  dt: 0.2 rayleigh
  materials:
    stalk: {{density: 1350 kg/m^3, shear_modulus: 6.9e7 Pa, poisson: 0.35}}
    soil: {{density: 1800 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.25}}
  pairs:
    stalk-stalk: {{restitution: 0.45, friction: 0.5, rolling_friction: 0.05}}
    stalk-soil: {{restitution: 0.2, friction: 0.6, rolling_friction: 0.05}}
  bin: {{size: [6 m, 3 m, 1 m], material: soil, walls: floor}}
  templates:
    stalk: {{material: stalk, spheres: 12, radius: 3.5 mm, length: 126 mm}}
  sources:
    later: {{template: stalk, place: centres, region: {{lo: [0, 0, 0.5 m], hi: [0.1 m, 0.1 m, 0.6 m]}},
             mass_rate: 1 kg/s, start: 100 s}}
metrics:
  throwing: {{material: stalk, origin_y: 2.5 m, direction: -y, along_from: 0.5 m, remove: {remove}}}
)",
                     fmt::arg("remove", remove ? "true" : "false"));
}

struct Placed {
  model::Model m;
  std::unique_ptr<couple::Simulation> sim;
};

// Three stalks along x: at rest on the floor at (1, 1.5), falling from 0.5 m at (2, 1.5),
// sliding at 2 m/s along x at (3, 1.5).
Placed three_stalks(testing::TempDir& dir, bool remove) {
  Placed p{testing::compile_scene(dir.write("landing.yaml", landing_scene(remove))), nullptr};
  couple::BedReport report;
  p.sim = std::make_unique<couple::Simulation>(p.m, "", couple::prepare_bed(*p.m.bed, report));
  const dem::Model& dm = *p.m.bed->dem;
  dem::State& s = p.sim->bed();
  const double r = 3.5e-3;
  dem::add_clump(dm, s, 0, Vec3(1.0, 1.5, r), Quat::Identity());
  dem::add_clump(dm, s, 0, Vec3(2.0, 1.5, 0.5), Quat::Identity());
  dem::add_clump(dm, s, 0, Vec3(3.0, 1.5, r), Quat::Identity(), Vec3(2.0, 0.0, 0.0));
  return p;
}

TEST(Landing, StalkAtRestOnTheFloorLeavesTheBedAndKeepsItsMassAndPlace) {
  testing::TempDir dir;
  Placed p = three_stalks(dir, true);
  p.sim->advance(0.05);
  const couple::Landing& landing = *p.sim->landing();
  ASSERT_EQ(landing.landed().size(), 1u);
  const couple::LandedPiece& piece = landing.landed()[0];
  const double mass = p.m.bed->dem->templates()[0].mass;
  EXPECT_NEAR(piece.x, 1.0, 1e-3);
  EXPECT_NEAR(piece.y, 1.5, 1e-3);
  EXPECT_DOUBLE_EQ(piece.mass, mass);
  EXPECT_DOUBLE_EQ(landing.landed_mass(), mass);
  // The falling and the sliding stalk are still in the bed, 24 spheres, none counted as
  // having left the domain.
  EXPECT_EQ(p.sim->bed().clumps.size(), 2u);
  EXPECT_EQ(p.sim->bed().n, 24u);
  EXPECT_EQ(p.sim->bed().removed, 0u);
  // The falling one lands (0.32 s), the sliding one stops (2 m/s at 0.6 g: 0.34 s, 0.34 m).
  p.sim->advance(0.8);
  ASSERT_EQ(landing.landed().size(), 3u);
  EXPECT_EQ(p.sim->bed().n, 0u);
  double slid = 0.0;
  for (const couple::LandedPiece& q : landing.landed())
    if (q.x > 2.5) slid = q.x - 3.0;
  EXPECT_NEAR(slid, 2.0 * 2.0 / (2.0 * 0.6 * 9.81), 0.1);
  // The metric: all three in the stretch (x from 0.5 m), 1 m behind the origin line.
  const couple::ThrowingResult r = couple::throwing_of(p.m, landing, p.sim->bed());
  EXPECT_NEAR(r.in_stretch, 3.0 * mass, 1e-12);
  EXPECT_NEAR(r.width.thrown, 3.0 * mass, 1e-12);
  EXPECT_NEAR(r.width.width, 1.025, 1e-9);  // the bin 1.000 .. 1.025 m holds them all
  EXPECT_NEAR(r.not_landed, 0.0, 1e-15);
  // Along travel, five bins of 1 m from 0.5 m: x = 1.0, 2.0 and 3.34 m fill the first three.
  // (The stretch's 5 m once went in as the bins' length, all of it into the first bin.)
  const std::vector<double> along = {mass, mass, mass, 0.0, 0.0};
  ASSERT_EQ(r.uniformity.bin_mass.size(), along.size());
  for (std::size_t k = 0; k < along.size(); ++k)
    EXPECT_NEAR(r.uniformity.bin_mass[k], along[k], 1e-12) << "bin " << k;
}

TEST(Landing, WithoutRemovalTheStalkAtRestAtTheEndIsCountedWhereItLies) {
  testing::TempDir dir;
  Placed p = three_stalks(dir, false);
  p.sim->advance(0.05);
  EXPECT_TRUE(p.sim->landing()->landed().empty());
  EXPECT_EQ(p.sim->bed().clumps.size(), 3u);
  const couple::ThrowingResult early = couple::throwing_of(p.m, *p.sim->landing(), p.sim->bed());
  const double mass = p.m.bed->dem->templates()[0].mass;
  EXPECT_NEAR(early.in_stretch, mass, 1e-12);        // the one at rest
  EXPECT_NEAR(early.not_landed, 2.0 * mass, 1e-12);  // falling and sliding
  p.sim->advance(0.8);
  const couple::ThrowingResult late = couple::throwing_of(p.m, *p.sim->landing(), p.sim->bed());
  EXPECT_NEAR(late.in_stretch, 3.0 * mass, 1e-12);
  EXPECT_NEAR(late.not_landed, 0.0, 1e-15);
}

}  // namespace
}  // namespace tilth
