// SPEC's extremes (issue 12): each either stays stable, with a stated bound on its energy
// or speeds and no NaN, or is refused with a message that says what to change. Fast cases
// here; the slow ones are in scenes/studies and docs/trade-off.md.
//   - a 2000 r/min rotor (M4's crushing rotor: its tips at 52 m/s; here the rig wheel's rim
//     at 42 m/s) cutting M1 soil: refused at SPEC M1's 2.5e-4 s (its rim sweeps a whole
//     sphere radius per step), stable at 2.5e-6 s;
//   - the soft M1 soil at 2.5e-4 s hit at 10 m/s: stable within the default overlap bound,
//     dissipative, rebounding at e = 0.37 within 15 %;
//   - the largest and smallest size in one bed: a step fine for the 10 mm spheres refused
//     for the 1 mm ones, dt auto stable;
//   - a clump at 1e5 rad/s (M1 straw: tips at 5 km/s): refused by the speed bound; at
//     1e3 rad/s it spins freely with its energy kept.
// The stiff bonds of M3 (k_n 3.04e10 N/m^3) at 5e-7 s and just above their limit are the
// bond time-step tests (tests/dem/bonds/bond_timestep_test.cpp) and the M3 scene itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "core/error.h"
#include "couple/bed_source.h"
#include "couple/simulation.h"
#include "dem/clumps/clump_motion.h"
#include "dem/clumps/clump_template.h"
#include "dem/step.h"
#include "support/scene_fixture.h"

namespace tilth {
namespace {

using testing::TempDir;

// The rig wheel (400 mm steel cylinder on a continuous joint) driven at `rpm` and pulled at
// 1 m/s into a small bed of the M1 soil, its rim 20 mm below the surface, for 60 ms.
std::string rotor_scene(const std::string& dt, double rpm) {
  return fmt::format(R"(tilth: 1
time: {{end: 0.06 s, coupling: 1}}
bed:
  dt: {dt}
{m1}  bin: {{size: [0.3 m, 0.15 m, 0.2 m], material: steel}}
  fill: {{material: soil, radius: 10 mm, height: 0.08 m, settle: {{max_time: 0.2 s}}}}
  max_overlap: 0.5
machine:
  urdf: {urdf}
  position: [-0.1 m, 0.075 m, 0.24 m]
  drives: {{wheel: {{joint: wheel, speed: {rpm} rpm, max_torque: 1e6 N*m}}}}
  contacts: {{wheel: {{material: steel}}}}
  hitch: {{speed: 1 m/s, vertical: held}}
output: {{log_every: 2.5e-4 s}}
)",
                     fmt::arg("dt", dt), fmt::arg("m1", testing::kM1SoilAndSteel),
                     fmt::arg("urdf", testing::source_dir() + "/models/rigs/wheel.urdf"),
                     fmt::arg("rpm", rpm));
}

TEST(Extremes, FastRotorIsRefusedAtTheSpecStepAndStableAtAFineOne) {
  const double rpm = 2000.0, rim = rpm * 2.0 * std::numbers::pi / 60.0 * 0.2;  // 41.9 m/s
  TempDir dir;
  // 2.5e-4 s: the rim moves 10 mm, a whole sphere radius, per step past the soil.
  {
    model::Model m = testing::compile_scene(dir.write("coarse.yaml", rotor_scene("2.5e-4 s", rpm)));
    couple::BedReport report;
    couple::Simulation sim(m, "", couple::prepare_bed(*m.bed, report));
    std::string what;
    try {
      sim.advance(0.06);
    } catch (const NumericalError& e) {
      what = e.what();
    }
    std::printf("2000 r/min at 2.5e-4 s: %s\n", what.c_str());
    ASSERT_NE(what, "") << "the run went through";
    EXPECT_NE(what.find("of the radius of particle"), std::string::npos) << what;
    EXPECT_NE(what.find("dt = 0.00025 s"), std::string::npos) << what;
    EXPECT_NE(what.find("reduce dt below"), std::string::npos) << what;
  }
  // 2.5e-6 s: 0.1 mm per step (its torque converged to 0.4 %, docs/trade-off.md). Bound: no
  // sphere faster than twice the rim (a sphere struck by a moving wall leaves at most at 2 V
  // plus its own speed), and no NaN.
  {
    model::Model m = testing::compile_scene(dir.write("fine.yaml", rotor_scene("2.5e-6 s", rpm)));
    couple::BedReport report;
    couple::Simulation sim(m, "", couple::prepare_bed(*m.bed, report));
    double fastest = 0.0, energy = 0.0;
    sim.on_row = [&](const std::vector<double>&) {
      const dem::State& s = sim.bed();
      for (std::size_t i = 0; i < s.n; ++i)
        fastest =
            std::max(fastest, std::sqrt(s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]));
      energy = std::max(energy, s.kinetic_energy());
    };
    ASSERT_NO_THROW(sim.advance(0.06));
    std::printf(
        "2000 r/min at 2.5e-6 s: fastest sphere %.1f m/s (rim %.1f m/s), largest bed "
        "kinetic energy %.3g J, %zu particles left\n",
        fastest, rim, energy, sim.bed().n);
    EXPECT_TRUE(std::isfinite(energy));
    EXPECT_GT(energy, 1.0) << "the rim did reach the soil";  // J (12.9 J measured)
    EXPECT_LT(fastest, 2.0 * rim + 1.0);
  }
}

// Two M1 soil spheres head on at 10 m/s (5 m/s each), dt 2.5e-4 s (SPEC M1), the default
// overlap bound 0.25: the contact lasts a few steps and stays within the bound.
TEST(Extremes, SoftSoilHitAtTenMetresPerSecond) {
  dem::ModelSpec spec;
  spec.materials = {{"soil", 2300.0, 1.0e6, 0.38}};
  spec.pairs = {{0, 0, {0.37, 0.44, 0.12}}};
  spec.gravity = Vec3::Zero();
  spec.dt = 2.5e-4;
  spec.domain = {Vec3::Constant(-1.0), Vec3::Constant(1.0)};
  spec.max_speed = 100.0;
  const dem::Model model(spec);
  dem::State s;
  s.add_sphere(Vec3(-0.0101, 0, 0), 0.01, 2300.0, 0, Vec3(5.0, 0, 0));
  s.add_sphere(Vec3(0.0101, 0, 0), 0.01, 2300.0, 0, Vec3(-5.0, 0, 0));
  const double ke0 = s.kinetic_energy();
  double deepest = 0.0;
  for (int k = 0; k < 200; ++k) {
    ASSERT_NO_THROW(dem::step(model, s));
    deepest = std::max(deepest, s.max_overlap_fraction);
  }
  const double e = (s.vx[1] - s.vx[0]) / 10.0;
  std::printf(
      "10 m/s at 2.5e-4 s: deepest overlap %.3f of the radii sum (bound 0.25), e = %.3f, "
      "kinetic energy %.3g of the start\n",
      deepest, e, s.kinetic_energy() / ke0);
  EXPECT_LT(deepest, 0.25);
  EXPECT_LT(s.kinetic_energy(), ke0);  // it only dissipates
  EXPECT_NEAR(e, 0.37, 0.37 * 0.15);
}

// 10 mm and 1 mm spheres in one bed (a layer of the M1 soil, 1 mm soil spheres streamed onto
// it): 2.5e-4 s, fine for 10 mm (T_R 1.6 ms), is refused for 1 mm (T_R 0.16 ms); dt auto
// takes the small ones' step, and the run creates no energy: what moves after 0.1 s is less
// than the potential energy the small spheres fell through.
// A soil a hundredth as stiff as SPEC M1's (G = 1e4 Pa) cannot carry a 0.2 m bed of
// itself: settling stops at the pair overlap bound, and the message blames the weight and
// the modulus, not the step (scenes/studies/tine_shear_modulus.yaml met it; the generic
// message told the user to reduce dt, which does not help). SPEC's G settles.
TEST(Extremes, SoilTooSoftToCarryItsWeightIsRefusedForThatReason) {
  TempDir dir;
  const std::string path =
      dir.write("soft.yaml", fmt::format(R"(tilth: 1
time: {{end: 0.01 s}}
bed:
  dt: 2.5e-4 s
{m1}  bin: {{size: [0.3 m, 0.3 m, 0.4 m], material: steel}}
  fill: {{material: soil, radius: 10 mm, height: 0.26 m, settle: {{max_time: 0.6 s}}}}
  max_overlap: 0.5
)",
                                         fmt::arg("m1", testing::kM1SoilAndSteel)));
  auto scene = [&](const std::string& g) {
    return testing::compile_scene(path, {{"bed.materials.soil.shear_modulus", g}});
  };
  model::Model soft = scene("1e4 Pa");
  couple::BedReport report;
  try {
    couple::prepare_bed(*soft.bed, report);
    ADD_FAILURE() << "a bed of G = 1e4 Pa soil settled";
  } catch (const NumericalError& e) {
    const std::string what = e.what();
    std::printf("%s\n", what.c_str());
    EXPECT_NE(what.find("likely cause: the bed's own weight"), std::string::npos) << what;
    EXPECT_NE(what.find("raise their shear modulus"), std::string::npos) << what;
    EXPECT_EQ(what.find("reduce dt"), std::string::npos) << what;
  }
  model::Model firm = scene("1e6 Pa");
  EXPECT_NO_THROW(couple::prepare_bed(*firm.bed, report));
}

TEST(Extremes, LargestAndSmallestSizeInOneBed) {
  TempDir dir;
  auto scene = [&](const std::string& dt) {
    return dir.write("sizes.yaml",
                     fmt::format(R"(tilth: 1
time: {{end: 0.1 s}}
bed:
  dt: {dt}
{m1}  bin: {{size: [0.1 m, 0.1 m, 0.1 m], material: steel}}
  fill: {{material: soil, radius: 10 mm, height: 0.03 m, settle: {{max_time: 0.05 s}}}}
  sources:
    fine: {{material: soil, radius: 1 mm, region: {{lo: [0.02 m, 0.02 m, 0.06 m], hi: [0.08 m, 0.08 m, 0.07 m]}}, rate: 2000 Hz, duration: 0.005 s}}
)",
                                 fmt::arg("dt", dt), fmt::arg("m1", testing::kM1SoilAndSteel)));
  };
  std::string what;
  try {
    testing::compile_scene(scene("2.5e-4 s"));
  } catch (const InputError& e) {
    what = e.what();
  }
  std::printf("10 mm and 1 mm at 2.5e-4 s: %s\n", what.c_str());
  EXPECT_NE(what.find("above the stable limit"), std::string::npos) << what;
  model::Model m = testing::compile_scene(scene("auto"));
  EXPECT_NEAR(m.bed->dem->dt(), 0.2 * 1.6052e-4, 1e-7);  // the 1 mm spheres' 0.2 T_R
  couple::BedReport report;
  couple::Simulation sim(m, "", couple::prepare_bed(*m.bed, report));
  ASSERT_NO_THROW(sim.advance(0.1));
  const dem::State& s = sim.bed();
  double fine_mass = 0.0;
  std::size_t fine = 0;
  for (std::size_t i = 0; i < s.n; ++i)
    if (s.radius[i] < 0.002) fine_mass += s.mass[i], ++fine;
  const double fell = fine_mass * 9.81 * 0.07;  // J, at most what they could fall through
  std::printf(
      "dt auto %.3g s: %zu fine spheres, kinetic energy after 0.1 s %.3g J (bound %.3g "
      "J)\n",
      m.bed->dem->dt(), fine, s.kinetic_energy(), fell);
  EXPECT_EQ(fine, 10u);  // 2000 Hz x 5 ms
  EXPECT_TRUE(std::isfinite(s.kinetic_energy()));
  EXPECT_LT(s.kinetic_energy(), fell);
}

// An M1 straw clump (5 spheres of 10 mm in a 100 mm line) spinning about a cross axis.
double spin_clump(double omega, std::string& what) {
  dem::ModelSpec spec;
  spec.materials = {{"straw", 640.0, 5.0e6, 0.33}};
  spec.pairs = {{0, 0, {0.22, 0.64, 0.37}}};
  spec.gravity = Vec3::Zero();
  spec.dt = 1e-6;
  spec.domain = {Vec3::Constant(-10.0), Vec3::Constant(10.0)};
  spec.max_speed = 100.0;  // m/s: the 1e3 rad/s tips move at 40 m/s
  spec.templates.push_back(dem::make_line_template("straw", 5, 0.01, 0.1, 640.0, 0));
  const dem::Model model(spec);
  dem::State s;
  dem::add_clump(model, s, 0, Vec3::Zero(), Quat::Identity(), Vec3::Zero(), Vec3(0, 0, omega));
  const double ke0 = s.kinetic_energy();
  try {
    dem::advance(model, s, 2000);
  } catch (const NumericalError& e) {
    what = e.what();
  }
  return s.kinetic_energy() / ke0;
}

TEST(Extremes, ClumpSpunAtTenToTheFiveRadiansPerSecond) {
  std::string what;
  spin_clump(1e5, what);
  std::printf("straw at 1e5 rad/s: %s\n", what.c_str());
  EXPECT_NE(what.find("moves far too fast"), std::string::npos) << what;
  std::string none;
  const double kept = spin_clump(1e3, none);
  std::printf("straw at 1e3 rad/s: kinetic energy changed by %.3g of itself over 2000 steps\n",
              kept - 1.0);
  EXPECT_EQ(none, "");
  EXPECT_NEAR(kept, 1.0, 1e-9);
}

}  // namespace
}  // namespace tilth
