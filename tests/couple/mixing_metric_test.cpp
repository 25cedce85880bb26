// The mixing index of a run (scene metrics.mixing_index): rain on the first 80 mm of a
// 300 mm soil bed wets the left sampling space's top layer and leaves the right one (from
// 150 mm) dry; the counts, indices, CSV and pictures agree with a direct count of the bed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "couple/bed_source.h"
#include "couple/mixing_metric.h"
#include "couple/mixing_views.h"
#include "couple/simulation.h"
#include "dem/liquid/liquid.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

using testing::TempDir;

std::string rain_scene() {
  return std::string(R"(tilth: 1
time: {end: 0.45 s}
)") + testing::m1_wet_bed_head() +
         R"(  bin: {size: [0.3 m, 0.3 m, 0.3 m], material: steel}
  fill: {material: soil, radius: 10 mm, height: 0.1 m, settle: {max_time: 0.3 s}}
  liquid: {material: liquid}
  sources:
    rain:
      material: liquid
      radius: 5 mm
      region: {lo: [0.01 m, 0.02 m, 0.2 m], hi: [0.09 m, 0.28 m, 0.26 m]}
      rate: 400 Hz
      duration: 0.2 s
      velocity: [0, 0, -1 m/s]
metrics:
  mixing_index:
    length: 150 mm
    width: 300 mm
    depth: 40 mm
    cells_along: 3
    cells_across: 3
    materials: [soil]
    spaces:
      left: {x: 0.075 m, y: 0.15 m}
      right: {x: 0.225 m, y: 0.15 m}
output: {log_every: 10 ms}
)";
}

TEST(MixingMetric, RainOnOneHalfWetsItsSpaceAndLeavesTheOtherDry) {
  TempDir dir;
  const model::Model m = testing::compile_scene(dir.write("rain.yaml", rain_scene()));
  couple::BedReport report;
  couple::Simulation sim(m, "", couple::prepare_bed(*m.bed, report));
  sim.advance(0.45);
  const dem::State& bed = sim.bed();
  const couple::MixingResult r = couple::mixing_index_of(m, bed, sim.surface0());
  ASSERT_EQ(r.spaces.size(), 2u);
  EXPECT_DOUBLE_EQ(r.top, sim.surface0());

  // A direct count: soil centres in each space's layer, wet above the initial content.
  const double initial = m.bed->dem->spec().liquid->initial_content;
  double dry[2] = {0, 0}, wet[2] = {0, 0};
  for (std::size_t i = 0; i < bed.n; ++i) {
    if (m.bed->dem->materials()[bed.material[i]].name != "soil") continue;
    if (bed.z[i] < r.top - 0.04 || bed.y[i] < 0.0 || bed.y[i] >= 0.3) continue;
    const int k = bed.x[i] < 0.15 ? 0 : bed.x[i] < 0.3 ? 1 : -1;
    if (k < 0 || bed.x[i] < 0.0) continue;
    (bed.liquid[i] / bed.mass[i] > initial * (1 + 1e-9) ? wet[k] : dry[k]) += 1;
  }
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(r.spaces[k].index.dry, dry[k]) << k;
    EXPECT_EQ(r.spaces[k].index.wet, wet[k]) << k;
  }
  std::printf("left: %g wet, %g dry, I = %.4f; right: %g wet, %g dry, I = %.4f\n", wet[0], dry[0],
              r.spaces[0].index.index, wet[1], dry[1], r.spaces[1].index.index);
  // The rain fell on the left: its layer has wet soil, the right's has none (a few droplets
  // may bounce over; they are not soil). All dry gives exactly 0.
  EXPECT_GT(wet[0], 5.0);
  EXPECT_GT(dry[0], 0.0);
  EXPECT_EQ(wet[1], 0.0);
  EXPECT_EQ(r.spaces[1].index.index, 0.0);
  EXPECT_GT(r.spaces[0].index.index, 0.0);
  EXPECT_LT(r.spaces[0].index.index, 1.0);
  EXPECT_NEAR(r.spread.mean, 0.5 * r.spaces[0].index.index, 1e-15);
  // The surface index counts the particles seen from above only (of this thin layer, most
  // are); the right's surface stays all dry.
  std::printf("left surface: %g wet, %g dry, I = %.4f\n", r.spaces[0].surface.wet,
              r.spaces[0].surface.dry, r.spaces[0].surface.index);
  EXPECT_GT(r.spaces[0].surface.wet, 0.0);
  EXPECT_LE(r.spaces[0].surface.wet, wet[0]);
  EXPECT_LE(r.spaces[0].surface.dry, dry[0]);
  EXPECT_EQ(r.spaces[1].surface.wet, 0.0);
  EXPECT_EQ(r.spaces[1].surface.index, 0.0);

  // The outputs: metrics in summary form, one CSV row per sub-cell, a picture per space.
  post::Json metrics = post::Json::object();
  couple::add_mixing_metrics(r, metrics);
  const std::string json = metrics.dump();
  EXPECT_NE(json.find("\"mixing_index_spaces\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"mixing_index_cv\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"mixing_index_surface\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"mixing_index_surface_spaces\""), std::string::npos) << json;
  const std::string csv = (dir.path() / "cells.csv").string();
  couple::write_mixing_cells(r, csv);
  std::ifstream in(csv);
  std::string line;
  int rows = 0;
  double csv_wet = 0;
  std::getline(in, line);
  EXPECT_EQ(line, "space,ix,iy,x_lo_m,x_hi_m,y_lo_m,y_hi_m,dry,wet,index");
  while (std::getline(in, line)) {
    ++rows;
    std::vector<std::string> f;
    std::size_t a = 0, b;
    while ((b = line.find(',', a)) != std::string::npos)
      f.push_back(line.substr(a, b - a)), a = b + 1;
    f.push_back(line.substr(a));
    ASSERT_EQ(f.size(), 10u) << line;
    csv_wet += std::stod(f[8]);
  }
  EXPECT_EQ(rows, 18);
  EXPECT_EQ(csv_wet, wet[0] + wet[1]);
  couple::write_mixing_views(r, bed, (dir.path() / "views").string());
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "views" / "left.png"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "views" / "right.png"));
}

// The wet threshold: a soil particle at the initial content (up to round-off) is dry, one
// that took any liquid beyond round-off is wet; the liquid itself is never counted.
TEST(MixingMetric, WetMeansAboveTheInitialContentBeyondRoundOff) {
  TempDir dir;
  const model::Model m = testing::compile_scene(dir.write("rain.yaml", rain_scene()));
  dem::State s;
  const int soil = 0, liquid = 1;
  ASSERT_EQ(m.bed->dem->materials()[soil].name, "soil");
  ASSERT_EQ(m.bed->dem->materials()[liquid].name, "liquid");
  for (int k = 0; k < 4; ++k)
    s.add_sphere(Vec3(0.05 * (k + 1), 0.1, 0.05), 0.01, 2300, k == 3 ? liquid : soil);
  dem::init_liquid(*m.bed->dem, s);
  const double c0 = m.bed->dem->spec().liquid->initial_content;
  s.liquid[1] = c0 * s.mass[1] * (1 + 1e-12);  // round-off above: still dry
  s.liquid[2] = c0 * s.mass[2] * (1 + 1e-6);   // a trace more: wet
  const auto t = couple::particle_types(m, s);
  EXPECT_EQ(t[0], metrics::ParticleType::kDry);
  EXPECT_EQ(t[1], metrics::ParticleType::kDry);
  EXPECT_EQ(t[2], metrics::ParticleType::kWet);
  EXPECT_EQ(t[3], metrics::ParticleType::kIgnored);
}

}  // namespace
}  // namespace tilth
