// Particle sources in scenes: a stream of droplets raining on a soil bed (bed.sources with
// bed.liquid) keeps the liquid account of the log exact, and a nozzle whose valve follows a
// crank-angle window (machine.nozzles) sprays rate x open time.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <fmt/format.h>

#include "core/error.h"
#include "couple/bed_source.h"
#include "couple/simulation.h"
#include "dem/bed/factory.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

using testing::TempDir;

// SPEC M1 soil and liquid agent in a small steel bin.
std::string wet_bed() {
  return testing::m1_wet_bed_head() +
         R"(  bin: {size: [0.3 m, 0.3 m, 0.3 m], material: steel}
  fill: {material: soil, radius: 10 mm, height: 0.1 m, settle: {max_time: 0.3 s}}
  liquid: {material: liquid}
)";
}

std::size_t column(const std::vector<std::string>& cols, const std::string& name) {
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (cols[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(Sources, RainFromAStreamSoaksInAndTheLiquidAccountBalances) {
  TempDir dir;
  std::string path = dir.write(
      "rain.yaml", std::string("tilth: 1\ntime: {end: 0.6 s}\n") + wet_bed() + R"(  sources:
    rain:
      material: liquid
      radius: 5 mm
      region: {lo: [0.02 m, 0.02 m, 0.2 m], hi: [0.28 m, 0.28 m, 0.26 m]}
      rate: 400 Hz
      duration: 0.2 s
      velocity: [0, 0, -1 m/s]
output: {log_every: 10 ms}
)");
  model::Model m = testing::compile_scene(path);
  couple::BedReport report;
  couple::Simulation sim(m, "", couple::prepare_bed(*m.bed, report));
  std::vector<double> last;
  double absorbed_before = -1.0;
  sim.on_row = [&](const std::vector<double>& row) {
    last = row;
    if (absorbed_before < 0.0) absorbed_before = row[column(sim.columns(), "bed.liquid_absorbed")];
  };
  sim.advance(0.6);
  const auto& c = sim.columns();
  const double made = last[column(c, "source.rain.made")];
  const double mass = last[column(c, "source.rain.mass")];
  const double in_flight = last[column(c, "bed.liquid_in_flight")];
  const double absorbed = last[column(c, "bed.liquid_absorbed")];
  const double removed = last[column(c, "bed.liquid_removed")];
  const double spent = last[column(c, "bed.droplets_spent")];
  fmt::print(
      "rain: {} droplets ({:.6g} kg), {} spent; in flight {:.6g} kg, absorbed {:.6g} kg, "
      "removed {:.3g} kg\n",
      made, mass, spent, in_flight, absorbed, removed);
  EXPECT_EQ(made, 80.0);  // 400 Hz x 0.2 s
  EXPECT_EQ(absorbed_before, 0.0);
  EXPECT_GT(spent, 40.0);  // most of the rain soaked in within 0.4 s
  EXPECT_NEAR(in_flight + absorbed + removed, mass, 1e-12 * mass);
}

// The wet bed under the wheel rig held 0.6 m up and turning at 180 r/min for 0.5 s, logged
// every DEM step; `machine_tail` adds the machine's nozzles (and valves).
std::string spinning_wheel_scene(const std::string& machine_tail) {
  return fmt::format(R"(tilth: 1
time: {{end: 0.5 s}}
{bed}
machine:
  urdf: {urdf}
  position: [0.15 m, 0.15 m, 0.6 m]
  hitch: {{speed: 0 m/s, vertical: held}}
  drives: {{wheel: {{joint: wheel, speed: 180 rpm}}}}
{tail}output: {{log_every: 2.5e-4 s}}
)",
                     fmt::arg("bed", wet_bed()), fmt::arg("tail", machine_tail),
                     fmt::arg("urdf", testing::source_dir() + "/models/rigs/wheel.urdf"));
}

// The valve is open while the driven wheel's angle is in [0, 120) deg of each turn; the
// nozzle sprays 0.03 kg/s then (SPEC M1). Logged every DEM step, the window seen in the log gives
// the mass owed; what was sprayed must match it within one droplet.
TEST(Sources, NozzleSpraysRateTimesTheTimeItsCrankWindowIsOpen) {
  TempDir dir;
  std::string path = dir.write("spray.yaml", spinning_wheel_scene(R"(  nozzles:
    spray:
      link: axle
      material: liquid
      position: [0, 0, -0.25 m]
      direction: [0, 0, -1]
      pattern: cone
      angle: 30 deg
      mass_rate: 0.03 kg/s
      radius: 5 mm
      speed: 3 m/s
      window: {joint: wheel, from: 0 deg, to: 120 deg}
)"));
  model::Model m = testing::compile_scene(path, {{"bed.fill.settle.max_time", "0.05 s"}});
  couple::BedReport report;
  couple::Simulation sim(m, "", couple::prepare_bed(*m.bed, report));
  const auto& c = sim.columns();
  double owed = 0.0, prev_t = -1.0, prev_angle = 0.0;
  std::vector<double> last;
  sim.on_row = [&](const std::vector<double>& row) {
    // The valve state of a step is the one at its start (the previous row's angle).
    if (prev_t >= 0.0 && dem::angle_window_open(prev_angle, 0.0, 120.0 * std::numbers::pi / 180))
      owed += 0.03 * (row[0] - prev_t);
    prev_t = row[0];
    prev_angle = row[column(c, "wheel.angle")];
    last = row;
  };
  sim.advance(0.5);
  const double mass = last[column(c, "source.spray.mass")];
  const double drop = 1000.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(0.005, 3);
  fmt::print(
      "spray: {} droplets, {:.6g} kg sprayed, {:.6g} kg owed by the window (one droplet "
      "{:.3g} kg); wheel at {:.1f} deg\n",
      last[column(c, "source.spray.made")], mass, owed, drop,
      last[column(c, "wheel.angle")] * 180 / std::numbers::pi);
  EXPECT_GT(owed, 0.03 * 0.15);  // about a third of 0.5 s open
  EXPECT_LT(owed, 0.03 * 0.30);
  EXPECT_LE(mass, owed + 1e-12);
  EXPECT_GT(mass, owed - drop);
}

// SPEC M1's bottom valves: three nozzles behind the three valves of a 2000-count encoder on
// the wheel (windows 0-667-1334-2000 counts); each sprays its rate while the encoder's count,
// read at the step's start, is in its window, and since the windows tile the turn the three
// together spray as one nozzle always open.
TEST(Sources, ValvesOfAnEncoderSetSprayInTurnAsOneNozzleAlwaysOpen) {
  TempDir dir;
  std::string nozzles;
  for (int v = 1; v <= 3; ++v)
    nozzles += fmt::format(
        "    spray_{0}: {{link: axle, material: liquid, position: [{1} m, 0, -0.25 m], "
        "pattern: cone, angle: 30 deg, mass_rate: 0.03 kg/s, radius: 5 mm, speed: 3 m/s, "
        "valve: valve_{0}, seed: {0}}}\n",
        v, 0.05 * (v - 2));
  std::string path = dir.write("valves.yaml", spinning_wheel_scene(R"(  valves:
    bottom:
      encoder: {joint: wheel, counts: 2000}
      windows:
        valve_1: {from: 0, to: 667}
        valve_2: {from: 667, to: 1334}
        valve_3: {from: 1334, to: 2000}
  nozzles:
)" + nozzles));
  model::Model m = testing::compile_scene(path, {{"bed.fill.settle.max_time", "0.05 s"}});
  couple::BedReport report;
  couple::Simulation sim(m, "", couple::prepare_bed(*m.bed, report));
  const auto& c = sim.columns();
  const std::array<int, 4> edges{0, 667, 1334, 2000};
  std::array<double, 3> owed{};
  double prev_t = -1.0, prev_angle = 0.0;
  std::vector<double> last;
  sim.on_row = [&](const std::vector<double>& row) {
    if (prev_t >= 0.0) {
      const int count = dem::encoder_count(prev_angle, 2000);
      for (std::size_t v = 0; v < 3; ++v)
        if (count >= edges[v] && count < edges[v + 1]) owed[v] += 0.03 * (row[0] - prev_t);
    }
    prev_t = row[0];
    prev_angle = row[column(c, "wheel.angle")];
    last = row;
  };
  sim.advance(0.5);
  const double drop = 1000.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(0.005, 3);
  double total = 0.0;
  for (std::size_t v = 0; v < 3; ++v) {
    const double mass = last[column(c, fmt::format("source.spray_{}.mass", v + 1))];
    total += mass;
    fmt::print("valve_{}: {:.6g} kg sprayed, {:.6g} kg owed by its window\n", v + 1, mass, owed[v]);
    // 1.5 turns: valve 1 opens twice, valve 2 one and a half times, valve 3 once (1/9 s).
    EXPECT_GT(owed[v], 0.03 * 0.1);
    EXPECT_LE(mass, owed[v] + 1e-12);
    EXPECT_GT(mass, owed[v] - drop);
  }
  EXPECT_NEAR(owed[0] + owed[1] + owed[2], 0.03 * 0.5, 1e-9);
  EXPECT_GT(total, 0.03 * 0.5 - 3.0 * drop);
}

// A chaff sphere (5 mm, 100 kg/m^3) made at rest about 2.8 m up by a stream falls through
// still air (bed.drag, C_a 0.47): between any two moments of its fall the distance it falls
// is the drag law's (v_t^2 / 2g) ln((1 - v1^2 / v_t^2) / (1 - v2^2 / v_t^2)),
// v_t = sqrt(2 m g / (C_a rho_air pi r^2)), whenever and wherever the stream made it; not
// the vacuum's (v2^2 - v1^2) / 2g.
TEST(Sources, ChaffFromAStreamFallsThroughStillAirOnTheDragLaw) {
  TempDir dir;
  std::string path = dir.write("chaff.yaml", R"(tilth: 1
time: {end: 0.6 s}
bed:
  dt: 5e-5 s
  materials:
    soil: {density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}
    chaff: {density: 100 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.3}
    steel: {density: 7861 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
    soil-steel: {restitution: 0.25, friction: 0.81, rolling_friction: 0.22}
    chaff-soil: {restitution: 0.3, friction: 0.5}
    chaff-steel: {restitution: 0.3, friction: 0.5}
    chaff-chaff: {restitution: 0.3, friction: 0.5}
  bin: {size: [0.3 m, 0.3 m, 3 m], material: steel}
  fill: {material: soil, radius: 10 mm, height: 0.05 m, settle: {max_time: 0.05 s}}
  drag: {air_density: 1.205 kg/m^3, materials: {chaff: {coefficient: 0.47}}}
  sources:
    chaff:
      material: chaff
      radius: 5 mm
      region: {lo: [0.14 m, 0.14 m, 2.8 m], hi: [0.16 m, 0.16 m, 2.82 m]}
      rate: 10 Hz
      duration: 0.1 s
)");
  model::Model m = testing::compile_scene(path);
  const dem::ModelSpec& spec = m.bed->dem->spec();
  ASSERT_TRUE(spec.drag.has_value());
  EXPECT_EQ(spec.drag->coefficient, (std::vector<double>{0.0, 0.47, 0.0}));
  couple::BedReport report;
  couple::Simulation sim(m, "", couple::prepare_bed(*m.bed, report));
  // The chaff sphere's height and falling speed at t (made within the first 0.1 s).
  auto chaff_at = [&](double t) {
    sim.advance(t);
    const dem::State& s = sim.bed();
    std::array<double, 3> zv{0.0, 0.0, 0.0};  // z, -v_z, how many
    for (std::size_t i = 0; i < s.n; ++i)
      if (s.material[i] == 1) zv = {s.z[i], -s.vz[i], zv[2] + 1.0};
    return zv;
  };
  const auto a = chaff_at(0.3), b = chaff_at(0.6);
  ASSERT_EQ(a[2], 1.0);
  ASSERT_EQ(b[2], 1.0);
  const double g = 9.81, r = 0.005, mass = 100.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double vt = std::sqrt(2.0 * mass * g / (0.47 * 1.205 * std::numbers::pi * r * r));
  const double fell = a[0] - b[0];
  const double law = vt * vt / (2.0 * g) *
                     std::log((1.0 - a[1] * a[1] / (vt * vt)) / (1.0 - b[1] * b[1] / (vt * vt)));
  std::printf("chaff: %.5f -> %.5f m/s while falling %.5f m; the drag law: %.5f m, vacuum %.5f m\n",
              a[1], b[1], fell, law, (b[1] * b[1] - a[1] * a[1]) / (2.0 * g));
  EXPECT_GT(fell, 0.5);
  EXPECT_NEAR(fell / law, 1.0, 1e-4);
}

// A stream carried by the block rig (bed.sources.NAME.link), pulled at 2 m/s 2.9 m above a
// bin: its region moves with the block, so every sphere it made in 0.4 s lies in the x-range
// of the region where the block is now (each moves on at the block's 2 m/s, made there with
// it; none has landed), not spread over the 0.8 m travelled; each has vx = 2 m/s, the
// block's, and its own -5 m/s down. Why 5 m/s at 100 Hz: a sphere leaves the 40 mm region
// before the next is made, so none is made below one that would catch it up.
// The block rig pulled at 2 m/s from x0, 2.9 m above a 1.2 m bin, carrying a stream of 5 mm
// spheres (100 Hz, 5 m/s down) that starts at `start`.
std::string carried_scene(const TempDir& dir, double x0, double start) {
  return dir.write(
      "carried.yaml",
      fmt::format(R"(tilth: 1
time: {{end: 0.4 s}}
{bed}  sources:
    carried:
      link: block
      material: liquid
      radius: 5 mm
      region: {{lo: [-0.02 m, -0.05 m, 0.1 m], hi: [0.02 m, 0.05 m, 0.14 m]}}
      velocity: [0, 0, -5 m/s]
      rate: 100 Hz
      start: {start} s
machine:
  urdf: {urdf}
  position: [{x0} m, 0.5 m, 2.9 m]
  hitch: {{speed: 2 m/s, vertical: held}}
)",
                  fmt::arg("bed", testing::m1_wet_bed_head() +
                                      R"(  bin: {size: [1.2 m, 1.0 m, 3.2 m], material: steel}
  fill: {material: soil, radius: 10 mm, height: 0.03 m, settle: {max_time: 0.05 s}}
)"),
                  fmt::arg("urdf", testing::source_dir() + "/models/rigs/block.urdf"),
                  fmt::arg("x0", x0), fmt::arg("start", start)));
}

TEST(Sources, StreamCarriedByALinkMakesItsParticlesWhereTheLinkIsWithItsVelocity) {
  TempDir dir;
  const std::string path = carried_scene(dir, 0.1, 0.0);
  model::Model m = testing::compile_scene(path);
  ASSERT_EQ(m.stream_links.size(), 1u);
  EXPECT_EQ(m.machine.links[static_cast<std::size_t>(m.stream_links[0])].name, "block");
  couple::BedReport report;
  couple::Simulation sim(m, "", couple::prepare_bed(*m.bed, report));
  sim.advance(0.4);
  const dem::State& s = sim.bed();
  const int liquid = m.bed->dem->material_index("liquid");
  const double x_now = 0.1 + 2.0 * sim.time();  // the block's origin
  int made = 0;
  double lo = 1e9, hi = -1e9;
  for (std::size_t i = 0; i < s.n; ++i) {
    if (s.material[i] != liquid) continue;
    ++made;
    lo = std::min(lo, s.x[i] - x_now);
    hi = std::max(hi, s.x[i] - x_now);
    EXPECT_NEAR(s.vx[i], 2.0, 1e-9);
    EXPECT_NEAR(s.vy[i], 0.0, 1e-9);
    EXPECT_LT(s.vz[i], -5.0);  // -5 m/s and falling
  }
  std::printf(
      "carried stream: %d spheres, x from %.4f to %.4f m about the block (region "
      "-0.02 .. 0.02 m, the centres within 15 mm)\n",
      made, lo, hi);
  EXPECT_GE(made, 39);  // 100 Hz x 0.4 s
  EXPECT_GE(lo, -0.015 - 1e-6);
  EXPECT_LE(hi, 0.015 + 1e-6);
}

// A carried stream is checked inside the bed's domain when it starts, not when the run does:
// from x = -0.2 m the block's region is outside the bin at t = 0 (refused if the stream
// starts then) and inside from 0.1 s; started at 0.2 s it makes its 20 spheres there.
TEST(Sources, CarriedStreamThatStartsLaterMayRideInFromOutsideTheBed) {
  TempDir dir;
  {
    model::Model m = testing::compile_scene(carried_scene(dir, -0.2, 0.0));
    couple::BedReport report;
    couple::Simulation sim(m, "", couple::prepare_bed(*m.bed, report));
    try {
      sim.advance(0.01);
      ADD_FAILURE() << "a stream starting outside the bed was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("(t = 0 s), not inside the bed's domain"),
                std::string::npos)
          << e.what();
    }
  }
  model::Model m = testing::compile_scene(carried_scene(dir, -0.2, 0.2));
  couple::BedReport report;
  couple::Simulation sim(m, "", couple::prepare_bed(*m.bed, report));
  sim.advance(0.4);
  const dem::State& s = sim.bed();
  const int liquid = m.bed->dem->material_index("liquid");
  int made = 0;
  for (std::size_t i = 0; i < s.n; ++i)
    if (s.material[i] == liquid) {
      ++made;
      EXPECT_GT(s.x[i], 0.0);  // made inside the bin, over it
    }
  EXPECT_GE(made, 19);  // 100 Hz x 0.2 s
  EXPECT_LE(made, 21);
}

// `--set machine.nozzles.NAME=~` leaves that nozzle out (how a strip of the M1 machine
// drops the nozzles of the units it does not hold); the same entry written empty in the
// scene file is still refused, at its place.
TEST(Sources, NozzleEmptiedByTheCommandLineIsLeftOutButOneWrittenEmptyIsRefused) {
  TempDir dir;
  const std::string nozzle =
      "link: axle, material: liquid, position: [0, 0, -0.25 m], mass_rate: 0.03 kg/s, "
      "speed: 3 m/s";
  std::string two =
      dir.write("two.yaml", spinning_wheel_scene(fmt::format(
                                "  nozzles:\n    left: {{{0}}}\n    right: {{{0}}}\n", nozzle)));
  EXPECT_EQ(testing::compile_scene(two).nozzles.size(), 2u);
  model::Model one = testing::compile_scene(two, {{"machine.nozzles.left", "~"}});
  ASSERT_EQ(one.nozzles.size(), 1u);
  EXPECT_EQ(one.nozzles[0].name, "right");

  std::string empty = dir.write(
      "empty.yaml",
      spinning_wheel_scene(fmt::format("  nozzles:\n    left: ~\n    right: {{{0}}}\n", nozzle)));
  try {
    testing::compile_scene(empty);
    ADD_FAILURE() << "a nozzle written empty was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("machine.nozzles.left: required section is missing"),
              std::string::npos)
        << e.what();
  }
}

// A nozzle on the axle whose orifice the wheel (a contact link) covers stops the run with a
// located InputError naming the nozzle and the part, inside it (50 mm from its side faces)
// or closer than a droplet radius to it; 50 mm below the wheel it sprays.
TEST(Sources, NozzleInThePathOfAContactLinkIsRefused) {
  struct Case {
    double z;           // m, orifice below the axle (the wheel's bottom is at -0.2 m)
    const char* words;  // in the message; "" for no error
  };
  for (const Case& c :
       {Case{-0.1, "is inside (by 50.0 mm) link 'wheel'"},
        Case{-0.203, "is 3.0 mm, less than its droplets' radius (5.0 mm), from link 'wheel'"},
        Case{-0.25, ""}}) {
    TempDir dir;
    std::string path =
        dir.write("nozzle_in_wheel.yaml",
                  fmt::format(R"(tilth: 1
time: {{end: 0.01 s}}
{bed}
machine:
  urdf: {urdf}
  position: [0.15 m, 0.15 m, 0.6 m]
  hitch: {{speed: 0 m/s, vertical: held}}
  drives: {{wheel: {{joint: wheel, speed: 180 rpm}}}}
  contacts: {{wheel: {{material: steel}}}}
  nozzles:
    spray: {{link: axle, material: liquid, position: [0, 0, {z} m], mass_rate: 0.03 kg/s, speed: 3 m/s}}
)",
                              fmt::arg("bed", wet_bed()), fmt::arg("z", c.z),
                              fmt::arg("urdf", testing::source_dir() + "/models/rigs/wheel.urdf")));
    model::Model m = testing::compile_scene(path, {{"bed.fill.settle.max_time", "0.02 s"}});
    couple::BedReport report;
    couple::Simulation sim(m, "", couple::prepare_bed(*m.bed, report));
    std::string what;
    try {
      sim.advance(0.01);
    } catch (const InputError& e) {
      what = e.what();
    }
    std::printf("orifice at z = %.3f m: %s\n", c.z, what.empty() ? "sprays" : what.c_str());
    if (*c.words == 0) {
      EXPECT_EQ(what, "");
    } else {
      EXPECT_NE(what.find("nozzle_in_wheel.yaml:"), std::string::npos) << what;
      EXPECT_NE(what.find("nozzle 'spray' (on link 'axle'"), std::string::npos) << what;
      EXPECT_NE(what.find(c.words), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace tilth
