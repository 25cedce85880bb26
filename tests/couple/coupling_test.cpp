// Machine meets soil: the exchange of forces between Bullet links and the DEM bed, against
// conservation laws and closed-form loads.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "couple/bed_source.h"
#include "couple/simulation.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

using testing::TempDir;

// A small bed of the M1 soil in a steel bin, with one rig from models/rigs.
std::string scene(const std::string& rig, const std::string& machine_extra,
                  const std::string& extra) {
  return fmt::format(R"(
{extra}
bed:
  dt: 2.5e-4 s
{m1}  bin: {{size: [0.4 m, 0.4 m, 0.3 m], material: steel}}
  fill: {{material: soil, radius: 10 mm, height: 0.15 m, settle: {{max_time: 0.6 s}}}}
machine:
  urdf: {urdf}
{machine}
output: {{log_every: 5 ms}}
)",
                     fmt::arg("m1", testing::kM1SoilAndSteel), fmt::arg("extra", extra),
                     fmt::arg("urdf", testing::source_dir() + "/models/rigs/" + rig),
                     fmt::arg("machine", machine_extra));
}

std::unique_ptr<couple::Simulation> start(const model::Model& m) {
  couple::BedReport report;
  return std::make_unique<couple::Simulation>(m, "", couple::prepare_bed(*m.bed, report));
}

TEST(Coupling, BlockRestingOnTheBedCarriesItsWeight) {
  TempDir dir;
  std::string path = dir.write("s.yaml", scene("block.urdf", R"(  position: [0.2 m, 0.2 m, 0.5 m]
  contacts: {block: {material: steel}}
  hitch: {speed: 0 m/s, vertical: float, down_force: 0 N})",
                                               "time: {end: 1.2 s, coupling: 1}"));
  // Prepare the bed first to know its surface, then start the block 5 mm above it.
  model::Model probe = testing::compile_scene(path);
  couple::BedReport report;
  auto bed = couple::prepare_bed(*probe.bed, report);
  double top = 0.0;
  for (std::size_t i = 0; i < bed->n; ++i) top = std::max(top, bed->z[i] + bed->radius[i]);
  model::Model m =
      testing::compile_scene(path, {{"machine.position.2", fmt::format("{} m", top + 0.005)}});
  couple::Simulation sim(m, "", std::move(bed));
  couple::SignalStats fz;
  sim.advance(0.8);
  sim.on_row = [&](const std::vector<double>&) { fz.add(sim.walls()->last_wrench(0).force.z()); };
  sim.advance(1.2);
  const double weight = m.machine.total_mass() * 9.81;
  fmt::print(
      "block: soil carries {:.3f} N on average over 0.4 s; weight {:.3f} N; sank {:.1f} mm\n",
      fz.mean(), weight, (top + 0.005 - sim.machine().hitch_height()) * 1e3);
  EXPECT_NEAR(fz.mean(), weight, 0.01 * weight);
  EXPECT_EQ(sim.bed().removed, 0u);
}

TEST(Coupling, ToolStartingInsideTheBedIsRefused) {
  TempDir dir;
  std::string path = dir.write("s.yaml", scene("block.urdf", R"(  position: [0.2 m, 0.2 m, 0.02 m]
  contacts: {block: {material: steel}}
  hitch: {speed: 0 m/s, vertical: held})",
                                               "time: {end: 0.1 s}"));
  model::Model m = testing::compile_scene(path, {{"bed.fill.settle.max_time", "0 s"}});
  try {
    start(m);
    FAIL() << "a block inside the bed must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("starts inside the bed"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().line, 15);  // machine.position
  }
}

// Gravity off and the particles in mid-air: the only external forces on the bed are the
// wall's, so the bed's momentum must change by minus the impulse the wall received; and
// Bullet must receive exactly that impulse, whatever the coupling interval.
TEST(Coupling, ImpulseBetweenBedAndLinksBalancesForEveryCouplingInterval) {
  for (int k : {1, 4}) {
    TempDir dir;
    std::string path = dir.write(
        "s.yaml", scene("block.urdf", R"(  position: [0.18 m, 0.5 m, 0.33 m]
  contacts: {block: {material: steel}}
  hitch: {speed: 1 m/s, vertical: held})",
                        fmt::format("gravity: [0, 0, 0]\ntime: {{end: 0.2 s, coupling: {}}}", k)));
    // A cloud in the middle of a large bin: nothing but the block touches it.
    model::Model m = testing::compile_scene(
        path, {{"bed.fill.settle.max_time", "0 s"},
               {"bed.bin.size", "[1 m, 1 m, 1 m]"},
               {"bed.fill.height", "~"},
               {"bed.fill.region", "{lo: [0.3, 0.3, 0.3], hi: [0.7, 0.7, 0.45]}"}});
    auto sim = start(m);
    Vec3 p0 = sim->bed().momentum();
    Vec3 to_links = Vec3::Zero();
    const double mbd_dt = m.scene.time.mbd_dt;
    long bullet_steps = 0;
    while (sim->time() < 0.2 - 1e-9) {
      sim->advance(sim->time() + m.base_dt());
      if (sim->steps() % k == 0) {
        to_links += sim->walls()->last_wrench(0).force * mbd_dt;
        ++bullet_steps;
      }
    }
    Vec3 dp = sim->bed().momentum() - p0;
    Vec3 wall = sim->walls()->impulse();
    fmt::print(
        "k = {}: bed momentum change {:.6g} {:.6g} {:.6g} N s, wall impulse {:.6g} {:.6g} {:.6g} N "
        "s, "
        "{} Bullet steps\n",
        k, dp.x(), dp.y(), dp.z(), wall.x(), wall.y(), wall.z(), bullet_steps);
    ASSERT_GT(wall.norm(), 0.1) << "the block must have pushed the particles";
    // Velocity Verlet gives the bed dt (F_0 / 2 + F_1 + ... + F_N / 2); the wall sums
    // dt (F_1 + ... + F_N) with F_0 = 0 (nothing touches at the start): they differ by the
    // half of the last step's force, and by nothing else.
    Vec3 last_half = 0.5 * m.base_dt() * sim->walls()->step_force(0);
    EXPECT_LT((dp + wall - last_half).norm(), 1e-9 * wall.norm());
    EXPECT_LT((to_links - wall).norm(), 1e-9 * wall.norm());
    EXPECT_EQ(sim->bed().removed, 0u);
  }
}

// A sled (the block floating under a down-force) dragged over the bed: its vertical motion
// answers the soil, so the coupling interval k matters in principle. For small k the mean
// draft and the load the soil carries must not depend on it.
TEST(Coupling, SledDraftDoesNotDependOnTheCouplingIntervalWhenItIsSmall) {
  TempDir dir;
  std::string path = dir.write("s.yaml", scene("block.urdf", R"(  position: [0.12 m, 0.2 m, 0.5 m]
  contacts: {block: {material: steel}}
  hitch: {speed: 0.5 m/s, vertical: float, down_force: 100 N})",
                                               "time: {end: 0.6 s, coupling: 1}"));
  model::Model probe = testing::compile_scene(path, {{"bed.bin.size", "[0.7 m, 0.4 m, 0.3 m]"}});
  couple::BedReport report;
  auto settled = couple::prepare_bed(*probe.bed, report);
  double top = 0.0;
  for (std::size_t i = 0; i < settled->n; ++i)
    top = std::max(top, settled->z[i] + settled->radius[i]);
  std::vector<double> draft, load;
  for (int k : {1, 2, 4}) {
    model::Model m =
        testing::compile_scene(path, {{"bed.bin.size", "[0.7 m, 0.4 m, 0.3 m]"},
                                      {"time.coupling", std::to_string(k)},
                                      {"machine.position.2", fmt::format("{} m", top + 0.003)}});
    couple::Simulation sim(m, "", std::make_unique<dem::State>(*settled));
    sim.advance(0.25);
    couple::SignalStats d, fz;
    sim.on_row = [&](const std::vector<double>&) {
      d.add(sim.machine().hitch_draft());
      fz.add(sim.walls()->last_wrench(0).force.z());
    };
    sim.advance(0.6);
    draft.push_back(d.mean());
    load.push_back(fz.mean());
    fmt::print(
        "sled, k = {}: mean draft {:.2f} N, soil load {:.2f} N (weight + down-force {:.2f} N)\n", k,
        d.mean(), fz.mean(), m.machine.total_mass() * 9.81 + 100.0);
  }
  for (std::size_t i = 1; i < draft.size(); ++i) {
    EXPECT_NEAR(draft[i], draft[0], 0.05 * draft[0]);
    EXPECT_NEAR(load[i], load[0], 0.01 * load[0]);
  }
  EXPECT_GT(draft[0], 50.0);
}

}  // namespace
}  // namespace tilth
