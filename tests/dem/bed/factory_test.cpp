// Particle sources (dem/bed/factory.h): a stream makes rate x time within one particle with
// its size distribution; a nozzle's droplets leave inside its cone or fan; a crank-angle
// window opens and closes the valve at the right angles (SPEC M1 bottom valves); adding
// particles keeps the contact history of the others.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/error.h"
#include "dem/bed/factory.h"
#include "dem/clumps/clump_motion.h"
#include "dem/step.h"

namespace tilth::dem {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Granules (SPEC M2 fertiliser) and droplets, gravity on, a large empty domain.
ModelSpec source_spec(double dt) {
  ModelSpec s;
  s.materials = {{"granule", 1500.0, 1.0e7, 0.3}, {"liquid", 1000.0, 1.0e4, 0.5}};
  s.pairs = {{0, 0, {0.5, 0.5, 0.0}}, {0, 1, {0.01, 0.01, 0.01}}, {1, 1, {0.01, 0.01, 0.01}}};
  s.dt = dt;
  s.domain = {Vec3(-5, -5, -50), Vec3(5, 5, 5)};
  return s;
}

// A rate of 0 switches a stream off (a scene parameter can); a negative rate, or both a
// count and a mass rate, are refused.
TEST(Factory, StreamAtRateZeroMakesNothingAndBadRatesAreRefused) {
  const Model model(source_spec(1e-4));
  StreamSpec fs;
  fs.material = 0;
  fs.size = {1.85e-3, 0.0};
  fs.region = {Vec3(0, 0, 0), Vec3(0.3, 0.1, 0.1)};
  Stream off(model, fs);
  State s;
  for (int k = 0; k < 100; ++k) {
    EXPECT_EQ(off.emit(s), 0u);
    step(model, s);
  }
  EXPECT_EQ(s.n, 0u);
  EXPECT_EQ(off.tally().made, 0u);
  EXPECT_EQ(off.tally().blocked, 0u) << "off is not blocked";
  StreamSpec negative = fs;
  negative.mass_rate = -0.1;
  EXPECT_THROW(Stream(model, negative), InputError);
  StreamSpec both = fs;
  both.rate = 10.0;
  both.mass_rate = 0.1;
  EXPECT_THROW(Stream(model, both), InputError);
}

// SPEC M2: 3.7 mm granules (sd 0.05 mm), 418 per second, 2.8 m/s, here for 1 s.
TEST(Factory, StreamMakesRateTimesDurationWithinOneParticle) {
  const Model model(source_spec(1e-4));
  StreamSpec fs;
  fs.material = 0;
  fs.size = {1.85e-3, 0.025e-3};
  fs.region = {Vec3(0, 0, 0), Vec3(0.3, 0.1, 0.1)};
  fs.rate = 418.0;
  fs.start = 0.1;
  fs.duration = 1.0;
  fs.velocity = Vec3(0, 0, -2.8);
  Stream stream(model, fs);
  State s;
  double worst = 0.0;
  while (s.time < 1.3) {
    stream.emit(s);
    const double owed = 418.0 * std::clamp(s.time - 0.1, 0.0, 1.0);
    worst = std::max(worst, std::abs(static_cast<double>(stream.tally().made) - owed));
    ASSERT_LE(stream.tally().made, owed + 1e-9) << "made ahead of the rate at " << s.time;
    step(model, s);
  }
  std::printf("stream: %llu made (418 owed), worst lag %.3f particles, %llu blocked steps\n",
              static_cast<unsigned long long>(stream.tally().made), worst,
              static_cast<unsigned long long>(stream.tally().blocked));
  EXPECT_EQ(stream.tally().made, 418u);
  EXPECT_LT(worst, 1.0);
  EXPECT_EQ(stream.tally().blocked, 0u);
  // The radii follow the distribution: mean within 4 standard errors, sd within 15 %.
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i < s.n; ++i) {
    sum += s.radius[i];
    sum2 += s.radius[i] * s.radius[i];
  }
  const double n = static_cast<double>(s.n), mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 1.85e-3, 4.0 * 0.025e-3 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.025e-3, 0.15 * 0.025e-3);
  for (std::size_t i = 0; i < s.n; ++i) EXPECT_NEAR(s.radius[i], 1.85e-3, 3.0 * 0.025e-3 + 1e-15);
}

// SPEC M4: chopped stalk made by a factory box as rigid clumps (the 7 mm x 126 mm stalk as
// 18 touching spheres), by mass: 0.2 kg/s for 0.5 s, falling out of the box.
TEST(Factory, ClumpStreamMakesItsMassInRandomOrientations) {
  ModelSpec spec = source_spec(1e-4);
  spec.gravity = Vec3(0, 0, -9.81);
  spec.templates.push_back(make_line_template("stalk", 18, 3.5e-3, 0.126, 800.0, 0));
  const Model model(spec);
  const double m = model.templates()[0].mass;
  StreamSpec fs;
  fs.templ = 0;
  fs.region = {Vec3(0, 0, 0), Vec3(0.3, 0.3, 0.3)};
  fs.mass_rate = 0.2;
  fs.duration = 0.5;
  fs.velocity = Vec3(0, 0, -2.2);
  Stream stream(model, fs);
  State s;
  double worst = 0.0;
  while (s.time < 0.7) {
    stream.emit(s);
    const double owed = 0.2 * std::clamp(s.time, 0.0, 0.5);
    worst = std::max(worst, std::abs(stream.tally().mass - owed) / m);
    ASSERT_LE(stream.tally().mass, owed + 1e-12) << "made ahead at " << s.time;
    step(model, s);
  }
  const std::size_t made = stream.tally().made;
  EXPECT_EQ(made, static_cast<std::size_t>(std::floor(0.1 / m + 1e-9)));
  EXPECT_LT(worst, 1.0);
  EXPECT_EQ(s.clumps.size(), made);
  EXPECT_EQ(s.n, 18 * made);
  EXPECT_NEAR(stream.tally().mass, static_cast<double>(made) * m, 1e-12);
  // Uniform orientations: |cos| of the long axis to z has mean 1/2 (sd 1/sqrt(12)).
  double mean_cos = 0.0;
  for (std::size_t c = 0; c < made; ++c)
    mean_cos += std::abs((s.clumps.q[c] * Vec3::UnitX()).z()) / static_cast<double>(made);
  EXPECT_NEAR(mean_cos, 0.5, 4.0 / std::sqrt(12.0 * static_cast<double>(made)));
  // Nothing was made touching anything: the falling clumps never overlapped much.
  EXPECT_LT(s.max_overlap_fraction, 0.05);
  std::printf(
      "clump stream: %zu stalks (%.4f kg of 0.1 owed), worst lag %.3f stalks, mean "
      "|cos| %.3f, %llu blocked steps\n",
      made, stream.tally().mass, worst, mean_cos,
      static_cast<unsigned long long>(stream.tally().blocked));
}

TEST(Factory, StreamByMassKeepsItsAccountWithinOneParticle) {
  const Model model(source_spec(1e-4));
  StreamSpec fs;
  fs.size = {2e-3, 0.2e-3};
  fs.region = {Vec3(0, 0, 0), Vec3(0.3, 0.3, 0.1)};
  fs.mass_rate = 0.05;  // kg/s
  fs.velocity = Vec3(0, 0, -1);
  Stream stream(model, fs);
  State s;
  for (int k = 0; k < 5000; ++k) {
    stream.emit(s);
    const double owed = 0.05 * s.time,
                 heaviest = 1500.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(fs.size.largest(), 3);
    ASSERT_LE(stream.tally().mass, owed * (1.0 + 1e-12));
    ASSERT_GE(stream.tally().mass, owed - heaviest) << "t = " << s.time;
    step(model, s);
  }
  EXPECT_GT(stream.tally().made, 100u);
}

// SPEC M1: flat-fan nozzles of 65 deg; a cone of 65 deg for the cone rule. Gravity off so
// the velocity of a droplet stays the one it left with.
TEST(Factory, NozzleDropletsLeaveInsideTheirConeOrFan) {
  ModelSpec spec = source_spec(1e-4);
  spec.gravity = Vec3::Zero();
  spec.max_speed = 100.0;  // the default bound (no gravity) is 10 m/s
  const Model model(spec);
  for (SprayPattern pattern : {SprayPattern::kCone, SprayPattern::kFlatFan}) {
    NozzleSpec ns;
    ns.material = 1;
    ns.size = {0.5e-3, 0.0};
    ns.mass_rate = 5.0e-4;  // kg/s: about one droplet per 10 steps
    ns.speed = 20.0;
    ns.pattern = pattern;
    ns.angle = 65.0 * kDeg;
    Nozzle nozzle(model, ns);
    NozzlePose pose;
    pose.position = Vec3(0, 0, 1);
    pose.axis = Vec3(0, 1, -1).normalized();
    pose.fan_axis = Vec3::UnitX();
    State s;
    for (int k = 0; k < 20000; ++k) {
      nozzle.emit(s, pose, model.dt());
      step(model, s);
    }
    const Vec3 w = pose.axis.cross(pose.fan_axis).normalized();  // normal of the fan plane
    std::size_t inner = 0;
    double widest = 0.0, off_plane = 0.0;
    for (std::size_t i = 0; i < s.n; ++i) {
      const Vec3 v(s.vx[i], s.vy[i], s.vz[i]);
      const double a = std::acos(std::clamp(v.normalized().dot(pose.axis), -1.0, 1.0));
      widest = std::max(widest, a);
      inner += a < 0.5 * 32.5 * kDeg ? 1 : 0;
      off_plane = std::max(off_plane, std::abs(v.normalized().dot(w)));
    }
    const double owed = 5.0e-4 * 2.0, one = 1000.0 * 4.0 / 3.0 * std::numbers::pi * 1.25e-10;
    std::printf(
        "%s: %zu droplets, widest %.3f deg (half angle 32.5), inner half-angle share "
        "%.3f, off the fan plane %.2g; mass %.6g kg of %.6g owed\n",
        pattern == SprayPattern::kCone ? "cone" : "fan", s.n, widest / kDeg,
        static_cast<double>(inner) / static_cast<double>(s.n), off_plane, nozzle.tally().mass,
        owed);
    EXPECT_LE(widest, 32.5 * kDeg + 1e-9);
    EXPECT_GT(widest, 30.0 * kDeg);  // and it does fill the angle
    EXPECT_LE(nozzle.tally().mass, owed * (1.0 + 1e-9));
    EXPECT_GT(nozzle.tally().mass, owed - one * (1.0 + 1e-9));
    const double share = static_cast<double>(inner) / static_cast<double>(s.n);
    const double sigma = std::sqrt(0.25 / static_cast<double>(s.n));
    if (pattern == SprayPattern::kFlatFan) {
      EXPECT_LT(off_plane, 1e-12);
      EXPECT_NEAR(share, 0.5, 4.0 * sigma);  // uniform in angle
    } else {
      // Uniform over the solid angle: share = (1 - cos 16.25) / (1 - cos 32.5).
      const double want = (1.0 - std::cos(16.25 * kDeg)) / (1.0 - std::cos(32.5 * kDeg));
      EXPECT_NEAR(share, want, 4.0 * sigma);
    }
  }
}

// SPEC M1's 2000-count encoder: the count is floor(angle / turn * 2000) modulo 2000, so a
// valve of counts [0, 667) closes at 667 counts = 120.06 deg, not at 120 deg, and the three
// windows 0-667-1334-2000 open exactly one valve at every angle, forwards and backwards.
TEST(Factory, EncoderCountsTheCrankAngleAsA2000CountEncoder) {
  EXPECT_EQ(encoder_count(0.0, 2000), 0);
  EXPECT_EQ(encoder_count(120.0 * kDeg, 2000), 666);   // 666.67 counts
  EXPECT_EQ(encoder_count(120.06 * kDeg, 2000), 667);  // 667.0 counts
  EXPECT_EQ(encoder_count(-1e-9, 2000), 1999);         // just before zero, turning back
  EXPECT_EQ(encoder_count(720.0 * kDeg + 1e-12, 2000), 0);
  EXPECT_EQ(encoder_count(2.0 * std::numbers::pi * (1.0 - 1e-17), 2000), 0);  // round-off
  EXPECT_TRUE(count_window_open(666, 2000, 0, 667));
  EXPECT_FALSE(count_window_open(667, 2000, 0, 667));
  EXPECT_TRUE(count_window_open(1999, 2000, 1334, 2000));
  EXPECT_TRUE(count_window_open(5, 2000, 1900, 100));  // across the zero
  EXPECT_FALSE(count_window_open(100, 2000, 1900, 100));
  for (double a = -720.0; a < 720.0; a += 0.013) {
    const int c = encoder_count(a * kDeg, 2000);
    ASSERT_GE(c, 0);
    ASSERT_LT(c, 2000);
    const int open = count_window_open(c, 2000, 0, 667) + count_window_open(c, 2000, 667, 1334) +
                     count_window_open(c, 2000, 1334, 2000);
    ASSERT_EQ(open, 1) << "crank at " << a << " deg, count " << c;
  }
}

// SPEC M1 bottom valves: three valves, each open for 120 deg of the crank in turn; at
// 180 r/min the open pair switches every 1/9 s. A nozzle that makes one droplet per step
// while open shows exactly when it was open.
TEST(Factory, CrankAngleWindowsOpenAndCloseTheValvesAtTheRightAngles) {
  for (double a = -720.0; a < 720.0; a += 0.37) {
    int open = 0;
    for (int v = 0; v < 3; ++v)
      open += angle_window_open(a * kDeg, v * 120.0 * kDeg, (v + 1) * 120.0 * kDeg);
    ASSERT_EQ(open, 1) << "crank at " << a << " deg";
  }
  EXPECT_TRUE(angle_window_open(10 * kDeg, 300 * kDeg, 60 * kDeg));  // wrapping window
  EXPECT_FALSE(angle_window_open(100 * kDeg, 300 * kDeg, 60 * kDeg));

  ModelSpec spec = source_spec(1e-4);
  spec.gravity = Vec3::Zero();
  spec.max_speed = 100.0;  // the default bound (no gravity) is 10 m/s
  const Model model(spec);
  NozzleSpec ns;
  ns.material = 1;
  ns.size = {0.4e-3, 0.0};
  const double drop = 1000.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(0.4e-3, 3);
  ns.mass_rate = drop / model.dt() * (1.0 + 1e-9);  // one droplet per open step
  ns.speed = 20.0;                                  // 2 mm per step: the orifice is clear
  ns.angle = 10.0 * kDeg;
  Nozzle valve2(model, ns);
  const double omega = 180.0 * 2.0 * std::numbers::pi / 60.0;  // rad/s
  State s;
  double opened = -1.0, closed = -1.0;
  for (int k = 0; k < 4000; ++k) {
    NozzlePose pose;
    pose.axis = -Vec3::UnitZ();
    const double crank = omega * s.time;
    pose.open = angle_window_open(crank, 120.0 * kDeg, 240.0 * kDeg);
    const std::size_t made = valve2.emit(s, pose, model.dt());
    ASSERT_EQ(made, pose.open ? 1u : 0u) << "t = " << s.time;
    if (pose.open && opened < 0.0) opened = s.time;
    if (!pose.open && opened >= 0.0 && closed < 0.0) closed = s.time;
    step(model, s);
  }
  std::printf("valve 2 opened at %.4f s (crank %.2f deg), closed at %.4f s (%.2f deg)\n", opened,
              omega * opened / kDeg, closed, omega * closed / kDeg);
  // 120 deg at 1080 deg/s = 1/9 s; 240 deg = 2/9 s; within one step.
  EXPECT_NEAR(opened, 1.0 / 9.0, model.dt());
  EXPECT_NEAR(closed, 2.0 / 9.0, model.dt());
}

// A particle added far away must not reset the tangential springs of the others (the
// next rebuild keeps their history): a sphere held by static and rolling friction on a
// tilted floor stays where it would without the addition (to 1e-6 of its 12 um spring: the
// extra rebuild stores the spring as float; measured 2e-14 m). Run 2 drops the list instead, as
// adding used to: the lost spring lets the sphere slip by about its length, which the bound must
// catch.
TEST(Factory, AddingAParticleKeepsTheContactHistoryOfTheOthers) {
  auto run = [](int add) {
    ModelSpec spec = source_spec(1e-5);
    spec.materials[0].shear_modulus = 1.0e6;
    spec.pairs[0].params.friction = 0.8;
    spec.pairs[0].params.rolling_friction = 0.5;  // above tan(18 deg): it does not roll
    spec.gravity = Vec3(3.0, 0.0, -9.0);          // a 18 deg slope: friction holds it
    spec.planes.push_back({"floor", Vec3::Zero(), Vec3::UnitZ(), 0});
    const Model model(spec);
    State s;
    s.add_sphere(Vec3(0, 0, 0.00999), 0.01, 1500.0, 0);
    advance(model, s, 3000);
    if (add) s.add_sphere(Vec3(1, 1, 1), 0.01, 1500.0, 0);
    if (add == 2) s.nl.valid = false;
    advance(model, s, 3000);
    return Vec3(s.x[0], s.vx[0], s.nl.wsx.empty() ? 0.0 : s.nl.wsx[0]);
  };
  const Vec3 a = run(0), b = run(1), c = run(2);
  std::printf("x %.9g vs %.9g m (history lost: %.9g m), spring %.6g vs %.6g m\n", a.x(), b.x(),
              c.x(), a.z(), b.z());
  const double spring = std::abs(a.z());
  EXPECT_GT(spring, 1e-6);  // the spring is loaded
  EXPECT_NEAR(a.x(), b.x(), 1e-6 * spring);
  EXPECT_NEAR(a.z(), b.z(), 1e-6 * spring);
  EXPECT_GT(std::abs(c.x() - a.x()), 0.5 * spring);
}

}  // namespace
}  // namespace tilth::dem
