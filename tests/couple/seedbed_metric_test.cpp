// SPEC M2's seedbed metrics of a run (scene metrics.seedbed) on a bed tilled by hand: the
// soil of a 200 mm stretch moved along travel down to 60 mm, half the straw pieces put 125 mm
// under the surface. The start is what the simulation saw when it began; the tillage depth,
// burying rate, straw by layer and clods agree with what was done to the bed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "couple/bed_source.h"
#include "couple/seedbed_metric.h"
#include "couple/simulation.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

using testing::TempDir;

const std::string kScene = R"(tilth: 1
time: {end: 0.01 s}
)" + testing::m1_straw_bed_head() +
                           R"(  bin: {size: [0.6 m, 0.3 m, 0.4 m], material: steel}
  fill: {material: soil, radius: 10 mm, height: 0.3 m, settle: {max_time: 1.5 s}}
  strew:
    lying: {template: straw, mass_per_area: 1.5 kg/m^2, seed: 3}
metrics:
  seedbed:
    soil: soil
    straw: straw
    from: 0.05 m
    to: 0.55 m
    samples: 1
    bands: {middle: {y: 0.15 m}}
)";

constexpr double kTilled = 0.06;  // m, the depth the hand tillage moves soil to
constexpr double kX0 = 0.2, kX1 = 0.4;

TEST(SeedbedMetric, HandTilledBedGivesItsDepthBuriedStrawAndLooseClods) {
  TempDir dir;
  const model::Model m = testing::compile_scene(dir.write("s.yaml", kScene));
  couple::BedReport report;
  couple::Simulation sim(m, "", couple::prepare_bed(*m.bed, report));
  ASSERT_NE(sim.seedbed_start(), nullptr);
  dem::State& bed = sim.bed();
  const int soil = 0, straw = 1;
  ASSERT_EQ(m.bed->dem->materials()[soil].name, "soil");
  // The soil's top: its mean surface height over a grid (metrics::surface_height_at, of the
  // soil alone: the lying straw is above it; a single high sphere would mislead a maximum).
  std::vector<double> sx, sy, sz, sr, sm;
  for (std::size_t i = 0; i < bed.n; ++i)
    if (bed.material[i] == soil) {
      sx.push_back(bed.x[i]);
      sy.push_back(bed.y[i]);
      sz.push_back(bed.z[i]);
      sr.push_back(bed.radius[i]);
      sm.push_back(bed.mass[i]);
    }
  const metrics::Particles soil_only{sx, sy, sz, sr, sm};
  double top = 0.0;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j)
      top +=
          metrics::surface_height_at(soil_only, 0.05 + 0.025 * i, 0.015 + 0.03 * j, 0.02) / 200.0;

  // The square is the whole stretch (0.5 m along, the bin's 0.3 m across).
  const std::vector<metrics::Rect> squares = couple::seedbed_squares(m);
  ASSERT_EQ(squares.size(), 1u);
  EXPECT_DOUBLE_EQ(squares[0].x0, 0.05);
  EXPECT_DOUBLE_EQ(squares[0].y1 - squares[0].y0, 0.3);

  // Hand tillage: soil of kX0 .. kX1 with centres above top - kTilled moves 15 mm along
  // travel; every other straw piece (by clump id) goes 125 mm under the top, its shape kept
  // (six soil layers over it: unseen from above).
  std::size_t tilled = 0;
  double straw_total = 0.0, straw_buried = 0.0;
  for (std::size_t i = 0; i < bed.n; ++i) {
    if (bed.material[i] == soil && bed.x[i] > kX0 && bed.x[i] < kX1 && bed.z[i] > top - kTilled) {
      bed.x[i] += 0.015;
      ++tilled;
    }
    if (bed.material[i] == straw && bed.x[i] >= 0.05 && bed.x[i] < 0.55) {
      straw_total += bed.mass[i];
      if (bed.body[i] % 2 == 0) {
        bed.z[i] -= 0.125 + (bed.z[i] - top);  // to top - 125 mm
        straw_buried += bed.mass[i];
      }
    }
  }
  ASSERT_GT(tilled, 100u);
  ASSERT_GT(straw_buried, 0.2 * straw_total);

  const couple::SeedbedResult r = couple::seedbed_of(m, *sim.seedbed_start(), bed, nullptr);
  std::printf("straw %.4f kg, buried %.4f; on surface before %.4f after %.4f, Y %.3f\n",
              straw_total, straw_buried, r.straw_before[0], r.straw_after[0], r.burying_rate);
  // Lying straw is on the surface whole before; the buried pieces are under six soil
  // layers, the others still seen.
  EXPECT_NEAR(r.straw_before[0], straw_total, 1e-12);
  EXPECT_NEAR(r.straw_after[0], straw_total - straw_buried, 1e-12);
  EXPECT_NEAR(r.burying_rate, straw_buried / straw_total, 1e-12);
  // Straw by layer (below the mean soil surface after, the top give or take a few mm): the
  // buried pieces in the lower layer (100-150 mm), the rest on top.
  ASSERT_EQ(r.layers.both.size(), 4u);
  EXPECT_NEAR(r.layers.both[2], straw_buried, 1e-12);
  EXPECT_NEAR(r.layers.both[0], straw_total - straw_buried, 1e-12);
  EXPECT_EQ(r.layers.both[1], 0.0);
  EXPECT_EQ(r.layers.both[3], 0.0);
  EXPECT_FALSE(r.by_kind);

  // Tillage depth along the band: points of the tilled stretch (clear of its ends by the
  // probe) see soil moved from kTilled below the top down (the local surface and the lowest
  // moved centre each within a sphere's radius of theirs); the others none.
  ASSERT_EQ(r.bands.size(), 1u);
  int inside = 0;
  for (std::size_t k = 0; k < r.bands[0].x.size(); ++k) {
    const double x = r.bands[0].x[k], d = r.bands[0].depth.depth[k];
    if (x > kX0 + 0.03 && x < kX1 - 0.03) {
      EXPECT_NEAR(d, kTilled, 0.015) << x;
      ++inside;
    } else if (x < kX0 - 0.03 || x > kX1 + 0.03) {
      EXPECT_EQ(d, 0.0) << x;
    }
  }
  EXPECT_GE(inside, 2);
  EXPECT_GT(r.tillage_depth, 0.0);
  EXPECT_LT(r.tillage_stability, 100.0);

  // No bonds: every moved soil sphere is a clod of its own 20 mm, below the 40 mm sieve.
  EXPECT_EQ(r.clods, tilled);
  EXPECT_DOUBLE_EQ(r.fine_share, 1.0);
  EXPECT_NEAR(r.largest_clod, 0.02, 1e-12);

  // The surface heights: 3 lines of 10, before and after finite, the soil's own roughness.
  ASSERT_EQ(r.heights.size(), 30u);
  for (const auto& h : r.heights) {
    EXPECT_TRUE(std::isfinite(h.before) && std::isfinite(h.after));
    EXPECT_NEAR(h.before, top, 0.03) << h.x << " " << h.y;
  }
  EXPECT_GT(r.flatness_before, 0.0);
  EXPECT_LT(r.flatness_before, 0.02);

  post::Json metrics = post::Json::object();
  couple::add_seedbed_metrics(r, metrics);
  const std::string json = metrics.dump();
  for (const char* key : {"\"straw_burying_rate\"", "\"tillage_depth_m\"", "\"soil_fine_share\"",
                          "\"surface_flatness_m\"", "\"straw_by_layer_kg\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_EQ(json.find("fertiliser"), std::string::npos);    // no fertiliser in the scene
  EXPECT_NEAR(r.straw_in_after, r.straw_in_before, 1e-12);  // buried, not carried away
  EXPECT_TRUE(r.warnings.empty());

  // A soil sphere in flight 0.5 m over a surface point is not the surface there.
  {
    const double px = r.heights[0].x, py = r.heights[0].y;  // a surface point
    std::size_t flyer = 0;
    while (bed.material[flyer] != soil || bed.x[flyer] < 0.3) ++flyer;  // one off the lines' x
    const double x0 = bed.x[flyer], y0 = bed.y[flyer], z0 = bed.z[flyer];
    bed.x[flyer] = px, bed.y[flyer] = py, bed.z[flyer] = top + 0.5;
    bed.vz[flyer] = 5.0;
    const couple::SeedbedResult fly = couple::seedbed_of(m, *sim.seedbed_start(), bed, nullptr);
    EXPECT_DOUBLE_EQ(fly.heights[0].after, r.heights[0].after);
    bed.vz[flyer] = 0.0;  // at rest up there, it would be (a heap's top)
    const couple::SeedbedResult rest = couple::seedbed_of(m, *sim.seedbed_start(), bed, nullptr);
    EXPECT_NEAR(rest.heights[0].after, top + 0.5 + bed.radius[flyer], 1e-12);
    bed.x[flyer] = x0, bed.y[flyer] = y0, bed.z[flyer] = z0;
  }

  // Straw carried out of the squares reads as buried; the balance and a warning say so.
  for (std::size_t i = 0; i < bed.n; ++i)
    if (bed.material[i] == straw) bed.x[i] += 1.0;
  const couple::SeedbedResult gone = couple::seedbed_of(m, *sim.seedbed_start(), bed, nullptr);
  EXPECT_DOUBLE_EQ(gone.burying_rate, 1.0);
  EXPECT_EQ(gone.straw_in_after, 0.0);
  ASSERT_EQ(gone.warnings.size(), 1u);
  EXPECT_NE(gone.warnings[0].find("0 % is still in them"), std::string::npos) << gone.warnings[0];
}

// The start survives a checkpoint: a resumed run compares with the bed it began from, not
// with the bed at the resume.
TEST(SeedbedMetric, StartIsKeptThroughACheckpoint) {
  TempDir dir;
  const model::Model m = testing::compile_scene(dir.write("s.yaml", kScene));
  couple::BedReport report;
  couple::Simulation sim(m, "", couple::prepare_bed(*m.bed, report));
  const couple::SeedbedSnapshot start = *sim.seedbed_start();
  for (std::size_t i = 0; i < sim.bed().n; ++i) sim.bed().z[i] += 0.001;  // the bed moves on
  ByteWriter out;
  sim.write_state(out);
  ByteReader in(out.bytes(), "test", "the checkpoint");
  couple::Simulation again(m, "", in);
  ASSERT_NE(again.seedbed_start(), nullptr);
  EXPECT_EQ(again.seedbed_start()->z, start.z);
  EXPECT_EQ(again.seedbed_start()->piece, start.piece);
}

}  // namespace
}  // namespace tilth
